#include "cpu/cpu_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "cpu/rasterizer.hpp"

namespace parallax {
namespace {

// Everything a pixel's shading reads that is the same for the whole frame.
struct FrameConstants {
    const Scene* scene;
    shader::sampler2D material;
    glm::vec2 texture_size;
    glm::vec3 eye;
    shader::TechniqueParams params;
    shader::ShadingInputs shading;
};

// Vertex stage: object-space mesh to screen triangles.
std::vector<ScreenTriangle> transform_mesh(const Scene& scene, const glm::mat4& view_projection,
                                           int width, int height) {
    const Mesh& mesh = scene.mesh;
    const glm::mat3 linear(mesh.model);
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(linear));
    // One uv unit after the uv transform spans this much less world than before it.
    const float uv_factor = std::cbrt(std::fabs(glm::determinant(linear))) /
                            std::sqrt(std::fabs(glm::determinant(glm::mat2(scene.uv_transform))));
    std::vector<ScreenTriangle> triangles;
    triangles.reserve(mesh.triangles.size());
    for (int i = 0; i < int(mesh.triangles.size()); ++i) {
        glm::vec4 clip[3];
        Varyings varyings[3];
        for (int k = 0; k < 3; ++k) {
            const Vertex& v = mesh.vertices[mesh.triangles[i][k]];
            const glm::vec4 world = mesh.model * glm::vec4(v.position, 1.0f);
            clip[k] = view_projection * world;
            varyings[k].world_position = glm::vec3(world);
            varyings[k].normal = normal_matrix * v.normal;
            varyings[k].tangent = linear * v.tangent;
            varyings[k].uv = glm::vec2(scene.uv_transform * glm::vec3(v.uv, 1.0f));
            varyings[k].bitangent_sign = v.bitangent_sign;
            varyings[k].uv_scale = v.uv_scale * uv_factor;
        }
        setup_triangle(clip, varyings, width, height, i, triangles);
    }
    return triangles;
}

struct PixelResult {
    glm::vec3 color;
    glm::vec2 uv;
    float depth;
    int fetches;
    int shading_fetches;
};

// Fragment stage: the tangent frame and footprint at the pixel centre, the technique, shading.
PixelResult shade_pixel(const FrameConstants& c, const ScreenTriangle& t, int x, int y) {
    using namespace shader;
    const glm::vec2 centre(float(x) + 0.5f, float(y) + 0.5f);
    const Varyings f = blend(t.varyings[0], t.varyings[1], t.varyings[2],
                             perspective_weights(t, screen_weights(t, centre)));
    // The footprint: uv at the neighbouring pixel centres on the same triangle's plane, as a GPU
    // quad's dFdx/dFdy see it.
    const auto uv_at = [&](glm::vec2 p) {
        const glm::vec3 w = perspective_weights(t, screen_weights(t, p));
        return t.varyings[0].uv * w.x + t.varyings[1].uv * w.y + t.varyings[2].uv * w.z;
    };
    const vec2 duv_dx = uv_at(centre + glm::vec2(1.0f, 0.0f)) - f.uv;
    const vec2 duv_dy = uv_at(centre + glm::vec2(0.0f, 1.0f)) - f.uv;

    const vec3 n = normalize(f.normal);
    const vec3 tangent = normalize(f.tangent - n * dot(n, f.tangent));
    const vec3 bitangent = (f.bitangent_sign < 0.0f ? -1.0f : 1.0f) * cross(n, tangent);
    const vec3 to_eye = normalize(c.eye - f.world_position);
    const vec3 view_ts(dot(to_eye, tangent), dot(to_eye, bitangent), dot(to_eye, n));

    TechniqueParams params = c.params;
    params.lod = footprint_lod(c.texture_size, duv_dx, duv_dy);
    const TraceResult hit =
        trace(c.scene->description.technique, c.material, f.uv, view_ts, params);

    // The seen point lies (1 - D) s below the coarse surface along the view ray (s in world
    // units here), i.e. that over cos(view angle) further from the eye.
    const float below = (1.0f - hit.height) * params.depth_scale * f.uv_scale /
                        std::max(view_ts.z, MIN_VIEW_COSINE);
    const vec3 seen = f.world_position - to_eye * below;
    const Light& light = c.scene->description.light;
    const vec3 to_light = direction_to_light(light, seen);

    ShadingInputs s = c.shading;
    s.view_ts = view_ts;
    s.light_ts = vec3(dot(to_light, tangent), dot(to_light, bitangent), dot(to_light, n));
    s.light_radiance = radiance_at(light, seen);
    int shading_fetches = 0;
    const vec3 color = shade_blinn_phong(c.material, hit.uv, params.lod, s, shading_fetches);
    return {color, hit.uv, length(c.eye - f.world_position) + below, hit.fetches, shading_fetches};
}

// An uncovered pixel: background colour, zero in every AOV.
void write_background(Frame& frame, std::size_t i) {
    std::copy(kBackground, kBackground + 3, &frame.color.samples[i * 3]);
    frame.u[i] = frame.v[i] = frame.depth[i] = frame.mask[i] = frame.fetches[i] = 0.0f;
}

void compute_stats(Frame& frame, const std::vector<std::int64_t>& shading_fetches) {
    FrameStats& s = frame.stats;
    double fetch_sum = 0.0;
    for (std::size_t i = 0; i < frame.mask.size(); ++i) {
        if (frame.mask[i] > 0.0f) {
            ++s.covered_pixels;
            fetch_sum += frame.fetches[i];
            s.max_fetches = std::max(s.max_fetches, int(frame.fetches[i]));
        }
    }
    if (s.covered_pixels > 0) {
        const double shading_sum =
            double(std::accumulate(shading_fetches.begin(), shading_fetches.end(), std::int64_t{0}));
        s.mean_fetches = fetch_sum / double(s.covered_pixels);
        s.mean_shading_fetches = shading_sum / double(s.covered_pixels);
    }
}

}  // namespace

void render_cpu(const Scene& scene, Frame& frame) {
    const auto start = std::chrono::steady_clock::now();
    const SceneDescription& d = scene.description;
    frame.width = d.width;
    frame.height = d.height;
    frame.view = d.camera.view();
    frame.projection = d.camera.projection(float(d.width) / float(d.height));
    frame.stats = FrameStats{};
    // Sized only: every pixel is written below, covered or not, so a reused frame costs no
    // clearing (at 1280x720 the planes are 34 MB, and zeroing them took half a frame's time).
    const std::size_t pixels = std::size_t(d.width) * d.height;
    frame.color.width = d.width;
    frame.color.height = d.height;
    frame.color.channels = 3;
    frame.color.samples.resize(pixels * 3);
    for (std::vector<float>* plane : {&frame.u, &frame.v, &frame.depth, &frame.mask, &frame.fetches}) {
        plane->resize(pixels);
    }
    FrameConstants c;
    c.scene = &scene;
    c.material.texture = &scene.texture;
    c.texture_size = glm::vec2(scene.texture.levels[0].width, scene.texture.levels[0].height);
    c.eye = d.camera.eye();
    c.params = technique_params(d);
    c.shading.ambient = glm::vec3(d.shading.ambient);
    c.shading.specular = d.shading.specular;
    c.shading.shininess = d.shading.shininess;
    c.shading.depth_scale = d.depth_scale;
    c.shading.bump = technique_info(d.technique).bump_normal;

    const std::vector<ScreenTriangle> triangles =
        transform_mesh(scene, frame.projection * frame.view, d.width, d.height);
    const TileBins bins = bin_triangles(triangles, d.width, d.height);
    const int tile_count = bins.tiles_x * bins.tiles_y;
    std::vector<std::int64_t> shading_fetches(tile_count, 0);  // per tile, summed after
    tbb::parallel_for(tbb::blocked_range<int>(0, tile_count),
                      [&](const tbb::blocked_range<int>& r) {
                          std::vector<int> visible;
                          for (int tile = r.begin(); tile != r.end(); ++tile) {
                              const TileRect rect = bins.rect(tile, d.width, d.height);
                              rasterize_tile(triangles, bins.triangles[tile], rect, visible);
                              const int w = rect.x1 - rect.x0;
                              for (int y = rect.y0; y < rect.y1; ++y) {
                                  for (int x = rect.x0; x < rect.x1; ++x) {
                                      const int index = visible[(y - rect.y0) * w + (x - rect.x0)];
                    const std::size_t i = std::size_t(y) * d.width + x;
                    if (index < 0) {
                        write_background(frame, i);
                        continue;
                    }
                    const PixelResult p = shade_pixel(c, triangles[index], x, y);
                    frame.color.samples[i * 3 + 0] = p.color.r;
                    frame.color.samples[i * 3 + 1] = p.color.g;
                    frame.color.samples[i * 3 + 2] = p.color.b;
                    frame.u[i] = p.uv.x;
                    frame.v[i] = p.uv.y;
                    frame.depth[i] = p.depth;
                    frame.mask[i] = 1.0f;
                    frame.fetches[i] = float(p.fetches);
                    shading_fetches[tile] += p.shading_fetches;
                }
            }
        }
    });
    compute_stats(frame, shading_fetches);
    frame.stats.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Frame render_cpu(const Scene& scene) {
    Frame frame;
    render_cpu(scene, frame);
    return frame;
}

}  // namespace parallax
