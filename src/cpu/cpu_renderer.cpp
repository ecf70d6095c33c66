#include "cpu/cpu_renderer.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <optional>

#include "bake/vdm_textures.hpp"
#include "core/error.hpp"
#include "cpu/coarse_surface.hpp"

namespace parallax {
namespace {

// Fragment stage of one covered pixel: the technique, then shading at the seen texel. Empty
// where the technique discards the fragment (a vdm silhouette); the technique's fetches are
// added to `fetches` either way, so a pixel's count includes what its discarded fragments cost.
std::optional<CoveredPixel> shade_pixel(const Scene& scene, shader::sampler2D material,
                                        const shader::TechniqueParams& technique_params,
                                        const shader::ShadingInputs& shading,
                                        const shader::TechniqueExtras& frame_extras,
                                        const SurfaceFragment& f, int& fetches) {
    using namespace shader;
    TechniqueParams params = technique_params;
    params.lod = f.lod;
    params.height_lod = f.height_lod;
    TechniqueExtras extras = frame_extras;
    extras.shape_ts = f.shape_ts;
    const Technique technique = scene.description.technique;
    const TraceResult hit = trace(technique, material, f.uv, f.view_ts, params, extras);
    fetches += hit.fetches;
    if (!hit.hit) {
        return std::nullopt;
    }

    // The seen point lies (1 - D) s below the coarse surface along the view ray (s in world
    // units here), i.e. that over cos(view angle) further from the eye.
    const float below = (1.0f - hit.height) * params.depth_scale * f.uv_scale /
                        std::max(f.view_ts.z, MIN_VIEW_COSINE);
    const vec3 seen = f.world_position - f.to_eye * below;
    const Light& light = scene.description.light;

    ShadingInputs s = shading;
    s.view_ts = f.view_ts;
    s.light_ts = to_tangent_space(f, direction_to_light(light, seen));
    s.light_radiance = radiance_at(light, seen);
    bool shadowed = false;
    if (technique == Technique::vdm && scene.description.shadows) {
        const VdmSamplers& vdm = *extras.vdm;
        shadowed = vdm_in_shadow(vdm.weights, vdm.functions, vdm.silhouette, hit.uv, hit.height,
                                 s.light_ts, f.shape_ts, params, vdm.params, fetches);
        s.light_visibility = shadowed ? 0.0f : 1.0f;
    }
    int shading_fetches = 0;
    const vec3 color = shade_blinn_phong(material, hit.uv, params.lod, s, shading_fetches);
    return CoveredPixel{color, hit.uv, f.eye_distance + below, fetches, shadowed, shading_fetches};
}

}  // namespace

shader::ShadingInputs frame_shading_inputs(const Scene& scene) {
    const SceneDescription& d = scene.description;
    shader::ShadingInputs s;
    s.ambient = glm::vec3(d.shading.ambient);
    s.specular = d.shading.specular;
    s.shininess = d.shading.shininess;
    s.depth_scale = d.depth_scale;
    s.bump = technique_info(d.technique).bump_normal;
    s.light_visibility = 1.0f;
    return s;
}

void render_cpu(const Scene& scene, Frame& frame) {
    const auto start = std::chrono::steady_clock::now();
    prepare_frame(frame, scene);
    const shader::sampler2D material{&scene.texture};
    const shader::TechniqueParams params = technique_params(scene.description);
    const shader::ShadingInputs shading = frame_shading_inputs(scene);
    shader::TechniqueExtras extras;
    shader::VdmSamplers vdm;
    if (scene.description.technique == Technique::vdm) {
        if (!scene.vdm) {
            throw Error("technique 'vdm' needs its table: the scene has none");
        }
        vdm = scene.vdm->samplers();
        extras.vdm = &vdm;
    }
    const int width = scene.description.width;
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
                // A discarded fragment shows the one behind it, as the GPU's depth test does;
                // each step moves to a farther triangle of the tile's bin, so this ends.
                int fetches = 0;
                std::optional<CoveredPixel> p =
                    shade_pixel(scene, material, params, shading, extras, f, fetches);
                SurfaceFragment behind;
                while (!p && tile.fragment_behind(x, y, f, behind)) {
                    f = behind;
                    p = shade_pixel(scene, material, params, shading, extras, f, fetches);
                }
                if (!p) {
                    write_background(frame, i);
                    continue;
                }
                write_covered(frame, i, *p);
                tile_shading_fetches += p->shading_fetches;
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
