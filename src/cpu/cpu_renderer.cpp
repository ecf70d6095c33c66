#include "cpu/cpu_renderer.hpp"

#include <atomic>
#include <chrono>
#include <cmath>

#include "cpu/coarse_surface.hpp"

namespace parallax {
namespace {

// What the fragment pipeline reads of the rasterizer's fragment.
shader::SurfacePoint surface_point(const SurfaceFragment& f) {
    shader::SurfacePoint p;
    p.position = f.world_position;
    p.tangent = f.tangent;
    p.bitangent = f.bitangent;
    p.normal = f.normal;
    p.to_eye = f.to_eye;
    p.eye_distance = f.eye_distance;
    p.uv = f.uv;
    p.uv_scale = f.uv_scale;
    p.shape_ts = f.shape_ts;
    p.duv_dx = f.duv_dx;
    p.duv_dy = f.duv_dy;
    return p;
}

// The frame's constants of the fragment pipeline.
struct FrameInputs {
    shader::sampler2D material;
    shader::sampler2D normal_map;
    shader::BakedData baked;
    shader::TechniqueParams params;
    shader::ShadingInputs shading;
    shader::LightParams light;
    bool shadows;
};

}  // namespace

void render_cpu(const Scene& scene, Frame& frame) {
    const auto start = std::chrono::steady_clock::now();
    require_baked_data(scene);
    prepare_frame(frame, scene);
    const FrameInputs in{{&scene.texture},
                         {&scene.normal_map.texture},
                         baked_samplers(scene.baked),
                         technique_params(scene.description),
                         frame_shading_inputs(scene),
                         light_params(scene.description.light),
                         runs_shared_shadows(scene)};
    const int width = scene.description.width;
    const bool depth_offset = scene.description.pixel_depth_offset;
    std::atomic<std::int64_t> shading_fetches{0};

    CoarseSurface(scene).for_each_tile([&](const CoarseSurface::Tile& tile) {
        std::int64_t tile_shading_fetches = 0;
        SurfaceFragment f;
        for (int y = tile.rect.y0; y < tile.rect.y1; ++y) {
            for (int x = tile.rect.x0; x < tile.rect.x1; ++x) {
                const std::size_t i = std::size_t(y) * width + x;
                if (!tile.fragment(x, y, f)) {
                    write_background(frame, i);
                    continue;
                }
                // The fragments at the pixel, nearest coarse surface first, as the GPU's depth
                // test sees them: a discarded one shows what lies behind it; with the pixel
                // depth offset the nearest seen point wins, and since a seen point lies no
                // nearer than its coarse surface, the walk ends at the first coarse surface
                // behind the best seen point. Each step moves to a farther triangle of the
                // tile's bin, so this ends. The pixel's fetches include every shaded fragment's.
                const auto shade = [&](const SurfaceFragment& fragment) {
                    return shader::shade_fragment(in.material, in.normal_map, in.baked,
                                                  surface_point(fragment), in.params, in.shading,
                                                  in.light, in.shadows);
                };
                shader::FragmentResult r = shade(f);
                int part = f.part;
                int fetches = r.fetches;
                SurfaceFragment behind;
                while ((!r.covered || depth_offset) && tile.fragment_behind(x, y, f, behind) &&
                       !(r.covered && behind.eye_distance >= r.depth)) {
                    f = behind;
                    const shader::FragmentResult next = shade(f);
                    fetches += next.fetches;
                    if (next.covered && (!r.covered || next.depth < r.depth)) {
                        r = next;
                        part = f.part;
                    }
                }
                if (!r.covered) {
                    write_background(frame, i);
                    continue;
                }
                write_covered(frame, i,
                              {r.color, r.uv, r.depth, fetches, r.shadow, r.shading_fetches, part});
                tile_shading_fetches += r.shading_fetches;
            }
        }
        shading_fetches += tile_shading_fetches;
    });
    finish_stats(frame, shading_fetches);
    frame.stats.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Frame render_cpu(const Scene& scene) {
    Frame frame;
    render_cpu(scene, frame);
    return frame;
}

}  // namespace parallax
