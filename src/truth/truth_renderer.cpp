#include "truth/truth_renderer.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "cpu/coarse_surface.hpp"
#include "cpu/cpu_renderer.hpp"
#include "truth/exact_hit.hpp"
#include "truth/truth_scene_impl.hpp"

namespace parallax {
namespace {

// Shadow rays per point towards a disk light (disk_shadow_directions).
constexpr int kDiskShadowRays = 64;

// Primary rays from the eye through pixel centres (x + 0.5, y + 0.5), row 0 at the top: the
// rasterizer's screen mapping (src/cpu/screen_triangle.cpp) undone through
// inverse(projection * view), in double so the directions carry no visible rounding.
class PixelRays {
  public:
    explicit PixelRays(const Scene& scene) {
        const SceneDescription& d = scene.description;
        const OrbitCamera& camera = d.camera;
        width_ = d.width;
        height_ = d.height;
        inverse_ = glm::inverse(glm::dmat4(camera.projection(float(d.width) / float(d.height))) *
                                glm::dmat4(camera.view()));
        eye_ = camera.eye();
        forward_ = glm::normalize(camera.target - eye_);
        near_ = camera.near_plane;
    }

    glm::vec3 eye() const { return eye_; }

    // Through `point`, in pixels from the frame's top-left corner: (x + 0.5, y + 0.5) is the
    // centre of pixel (x, y).
    glm::vec3 direction(glm::dvec2 point) const {
        const glm::dvec2 ndc(point.x / width_ * 2.0 - 1.0, 1.0 - point.y / height_ * 2.0);
        const glm::dvec4 near_point = inverse_ * glm::dvec4(ndc, -1.0, 1.0);
        const glm::dvec4 far_point = inverse_ * glm::dvec4(ndc, 1.0, 1.0);
        return glm::vec3(glm::normalize(glm::dvec3(far_point) / far_point.w -
                                        glm::dvec3(near_point) / near_point.w));
    }

    // Where the ray crosses the near plane, so truth clips where the rasterizer clips.
    float near_distance(glm::vec3 direction) const { return near_ / glm::dot(direction, forward_); }

  private:
    int width_ = 1;
    int height_ = 1;
    glm::dmat4 inverse_{1.0};
    glm::vec3 eye_{0.0f};
    glm::vec3 forward_{0.0f, 0.0f, -1.0f};
    float near_ = 0.0f;
};

// The micro-triangle's corners, world units.
void micro_triangle(const MicroMesh& mesh, std::uint32_t primitive, glm::vec3 corner[3]) {
    for (int k = 0; k < 3; ++k) {
        const float* p =
            &mesh.positions[3 * std::size_t(mesh.indices[3 * std::size_t(primitive) + k])];
        corner[k] = glm::vec3(p[0], p[1], p[2]);
    }
}

// The shadow ray's origin for `point` on micro-triangle `corner`, seen from `to_eye`, and how
// far off the surface it lies (a ray to a point light stops that much short of it).
struct ShadowRayStart {
    glm::vec3 origin;
    float epsilon;
};

ShadowRayStart shadow_ray_start(glm::vec3 point, const glm::vec3 corner[3], glm::vec3 to_eye) {
    // The origin leaves the surface on the eye's side of the micro-triangle, by 64 ulps of its
    // largest vertex coordinate: several times the rounding of `point` (a few ulps, from the
    // barycentric blend), so the ray cannot hit its own triangle, and far too little to move a
    // shadow edge (7.6e-6 world units on a unit-sized mesh, 0.004 texel of a 512 texture on
    // the plane). Scale-aware: it grows with the coordinates, as their rounding does.
    glm::vec3 normal = glm::cross(corner[1] - corner[0], corner[2] - corner[0]);
    const float length = glm::length(normal);
    normal = length > 0.0f ? normal / length : to_eye;
    if (glm::dot(normal, to_eye) < 0.0f) {
        normal = -normal;
    }
    float magnitude = 0.0f;
    for (int k = 0; k < 3; ++k) {
        magnitude = std::max(
            {magnitude, std::fabs(corner[k].x), std::fabs(corner[k].y), std::fabs(corner[k].z)});
    }
    const float epsilon = std::ldexp(magnitude, -17);
    return {point + normal * epsilon, epsilon};
}

// Whether anything of the micro-mesh lies along `direction` from `origin` (as far as `tfar`).
bool occluded(RTCScene scene, glm::vec3 origin, glm::vec3 direction, float tfar) {
    RTCRay ray;
    ray.org_x = origin.x;
    ray.org_y = origin.y;
    ray.org_z = origin.z;
    ray.dir_x = direction.x;
    ray.dir_y = direction.y;
    ray.dir_z = direction.z;
    ray.tnear = 0.0f;
    ray.tfar = tfar;
    ray.time = 0.0f;
    ray.mask = ~0u;
    ray.id = 0;
    ray.flags = 0;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    rtcOccluded1(scene, &context, &ray);
    return ray.tfar < 0.0f;  // Embree sets tfar to -inf on an occlusion
}

// The directions of a disk light's shadow rays, the same at every point (a directional light's
// direction does not depend on the point): none for a point light or a direction without a disk.
// kDiskShadowRays of them towards points spread evenly over the disk (angular radius α), in
// opposite pairs about its centre: pair k at angle α sqrt((k + 0.5) / (K / 2)) from it, turned by
// k + ½ golden angles about it (Vogel's spiral: equal areas of the disk per pair, the same
// pattern at every pixel so that a frame has no noise). An edge across the disk then hides its
// segment's share of them to within 0.05 (0.011 on average over every position and direction of
// the edge, measured), and an edge through the centre exactly half.
std::vector<glm::vec3> disk_shadow_directions(const Light& light) {
    if (light.kind == Light::Kind::point || light.angular_radius_deg <= 0.0f) {
        return {};
    }
    const glm::vec3 centre = direction_to_light(light, glm::vec3(0.0f));
    const glm::vec3 side =
        glm::normalize(glm::abs(centre.x) < 0.9f ? glm::cross(centre, glm::vec3(1.0f, 0.0f, 0.0f))
                                                 : glm::cross(centre, glm::vec3(0.0f, 1.0f, 0.0f)));
    const glm::vec3 up = glm::cross(centre, side);
    const double radius = glm::radians(double(light.angular_radius_deg));
    const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
    constexpr int kPairs = kDiskShadowRays / 2;
    std::vector<glm::vec3> directions;
    directions.reserve(kDiskShadowRays);
    for (int k = 0; k < kPairs; ++k) {
        const double angle = radius * std::sqrt((k + 0.5) / kPairs);
        const double turn = golden_angle * (k + 0.5);  // no pair along the frame's axes
        const glm::dvec3 across =
            std::sin(angle) * (std::cos(turn) * glm::dvec3(side) + std::sin(turn) * glm::dvec3(up));
        for (const double sign : {1.0, -1.0}) {
            directions.emplace_back(std::cos(angle) * glm::dvec3(centre) + sign * across);
        }
    }
    return directions;
}

// The fraction of the light that the micro-mesh hides from `point` (on micro-triangle `corner`,
// seen from `to_eye`): 0 or 1 from one shadow ray for a point light or direction; for a disk the
// share of its shadow rays (`disk`, disk_shadow_directions) that are occluded.
float hidden_fraction(RTCScene scene, const Light& light, const std::vector<glm::vec3>& disk,
                      glm::vec3 point, const glm::vec3 corner[3], glm::vec3 to_eye) {
    const ShadowRayStart start = shadow_ray_start(point, corner, to_eye);
    const glm::vec3 centre = direction_to_light(light, start.origin);
    if (light.kind == Light::Kind::point) {
        const float tfar = std::max(glm::length(light.vector - start.origin) - start.epsilon, 0.0f);
        return occluded(scene, start.origin, centre, tfar) ? 1.0f : 0.0f;
    }
    constexpr float kInfinity = std::numeric_limits<float>::infinity();
    if (disk.empty()) {
        return occluded(scene, start.origin, centre, kInfinity) ? 1.0f : 0.0f;
    }
    int hidden = 0;
    for (const glm::vec3& direction : disk) {
        hidden += occluded(scene, start.origin, direction, kInfinity);
    }
    return float(hidden) / float(disk.size());
}

// The point of the displaced surface that the ray from `eye` along `direction` hits on
// micro-triangle `primitive` at Embree's barycentrics (u, v) and distance t: on a face, the
// exact hit next to it where Newton's method finds one (exact_hit.hpp), else the micro-hit.
struct SurfaceHit {
    MicroMesh::BasePoint base;  // where on the base mesh
    glm::vec3 point;            // world space
    // A face's micro-hit with no surface near it (Newton's method found none): how far the
    // micro-hit lies outside the surface along its normal, as a fraction of the shell's depth.
    // Positive where the chord runs above the surface and the ray, between the two, may pass
    // over (a wall's top whose cell the chord spans). NaN where the hit is refined, a wall, or
    // where the shell has no depth.
    double unrefined_above = std::numeric_limits<double>::quiet_NaN();

    // A chord hit the ray may pass over: far enough above the surface that float rounding of
    // the micro-vertices (1e-7 world units at unit coordinates, 2e-6 of a 0.05 shell) cannot
    // put it there, so a chord that is the surface (a flat cell) never counts.
    bool may_pass_over() const { return unrefined_above > kPassOverDepth; }
    // Where such a ray leaves the micro-mesh again: not clearly below the surface (near a
    // cell's edge the chord meets the surface, and the gap closes).
    bool lets_out() const { return unrefined_above > -kPassOverDepth; }

    static constexpr double kPassOverDepth = 1e-4;
};

SurfaceHit surface_hit(const TruthScene::Impl& truth, const Scene& scene, glm::vec3 eye,
                       glm::vec3 direction, std::uint32_t primitive, float u, float v, float t) {
    const MicroMesh& m = truth.mesh;
    SurfaceHit hit{m.base_point(primitive, u, v), eye + direction * t};
    if (std::int64_t(primitive) >= m.face_triangle_count()) {
        return hit;  // a crease wall: flat by definition
    }
    const glm::uvec3& corners = m.base_triangles[hit.base.triangle];
    const Varyings& a = m.base_vertices[corners[0]];
    const Varyings& b = m.base_vertices[corners[1]];
    const Varyings& c = m.base_vertices[corners[2]];
    const double depth_scale = scene.description.depth_scale;
    const std::optional<SurfacePoint> exact =
        exact_surface_hit(a, b, c, scene.texture, depth_scale, glm::dvec3(eye),
                          glm::dvec3(direction), {glm::dvec3(hit.base.weights), double(t)});
    if (exact) {
        hit.base.weights = glm::vec3(exact->weights);
        hit.point = glm::vec3(glm::dvec3(eye) + glm::dvec3(direction) * exact->t);
        return hit;
    }
    hit.unrefined_above = shell_fraction_above_surface(
        a, b, c, scene.texture, depth_scale, glm::dvec3(hit.base.weights), glm::dvec3(hit.point));
    return hit;
}

// Shading of a hit on micro-triangle `primitive` at Embree's barycentrics (u, v) and distance
// t along `direction`: the base frame and uv at the exact surface point, the same shading as
// every technique, with the shadow ray's answer. The shadow ray starts from the micro-hit, off
// its micro-triangle, so it cannot hit that triangle again (the exact point may lie a chord's
// sag below it). Without `trace_shadow` no shadow ray is traced and the point counts as lit
// (for rays that only add to the colour of a frame without shadows in it).
CoveredPixel shade_hit(const Scene& scene, const TruthScene::Impl& truth, RTCScene rtc_scene,
                       shader::sampler2D material, const shader::ShadingInputs& shading,
                       const std::vector<glm::vec3>& disk, glm::vec3 eye, std::uint32_t primitive,
                       float u, float v, const SurfaceHit& hit, float lod, bool trace_shadow) {
    const Varyings base = truth.mesh.base_varyings(hit.base);
    const glm::vec3 point = hit.point;
    glm::vec3 corner[3];
    micro_triangle(truth.mesh, primitive, corner);
    const glm::vec3 micro_point = corner[0] * (1.0f - u - v) + corner[1] * u + corner[2] * v;

    // The base tangent frame, re-orthonormalised as the rasterizer's fragment setup does.
    SurfaceFragment frame;
    frame.normal = glm::normalize(base.normal);
    frame.tangent =
        glm::normalize(base.tangent - frame.normal * glm::dot(frame.normal, base.tangent));
    frame.bitangent =
        (base.bitangent_sign < 0.0f ? -1.0f : 1.0f) * glm::cross(frame.normal, frame.tangent);

    const glm::vec3 to_eye = eye - point;
    const float eye_distance = glm::length(to_eye);
    const Light& light = scene.description.light;
    const float hidden = trace_shadow ? hidden_fraction(rtc_scene, light, disk, micro_point, corner,
                                                        to_eye / eye_distance)
                                      : 0.0f;

    shader::ShadingInputs s = shading;
    s.view_ts = to_tangent_space(frame, to_eye / eye_distance);
    s.light_ts = to_tangent_space(frame, direction_to_light(light, point));
    s.light_radiance = radiance_at(light, point);
    s.light_visibility = scene.description.shadows ? 1.0f - hidden : 1.0f;
    int shading_fetches = 0;
    const shader::sampler2D normal_map{&scene.normal_map.texture};
    const glm::vec3 color =
        shader::shade_blinn_phong(material, normal_map, base.uv, lod, s, shading_fetches);
    // Truth finds its hit without the texture: no technique fetches. The base triangle's part
    // (micro_mesh.hpp: base_triangles are the mesh's triangles).
    const int part = scene.mesh.vertices[truth.mesh.base_triangles[hit.base.triangle][0]].part;
    return {color, base.uv, eye_distance, 0, hidden, shading_fetches, part};
}

// Everything a frame's rays share.
struct TruthPass {
    const Scene& scene;
    const TruthScene::Impl& truth;
    RTCScene rtc_scene;
    shader::sampler2D material;
    shader::ShadingInputs shading;
    PixelRays rays;
    std::vector<glm::vec3> disk;  // the light's disk_shadow_directions
};

// A primary ray's micro-mesh hit and the surface point it stands for.
struct PrimaryHit {
    RTCRayHit ray;
    SurfaceHit surface;
};

// Chords a primary ray may pass over (SurfaceHit::may_pass_over) before the hit it keeps: each
// costs two more Embree rays (its exit and what lies beyond), and a grazing ray may skim four
// walls' tops. Past that the last micro-hit stands, as every micro-hit did before rays passed
// over chords.
constexpr int kMaxPassesOver = 4;

// Whether a ray along `direction` crosses micro-triangle `primitive` from the micro-mesh's
// inside to its outside: micro-triangles are wound counter-clockwise seen from outside, like
// the base mesh.
bool leaves_through(const MicroMesh& m, std::uint32_t primitive, glm::vec3 direction) {
    glm::vec3 c[3];
    micro_triangle(m, primitive, c);
    return glm::dot(glm::cross(c[1] - c[0], c[2] - c[0]), direction) > 0.0f;
}

// The primary ray through `point` (pixels, as PixelRays::direction), on past the chords it
// passes over; false on a miss. A chord hit passes over only if the ray's next crossing leaves
// the micro-mesh with no surface near it, not below the surface there: the ray ran between
// chord and surface. Otherwise (it goes on into the solid, where the surface it meets has no
// micro-mesh of its own, or its way out is a wall, or meets the surface) the micro-hit stands.
bool trace_primary(const TruthPass& pass, glm::dvec2 point, PrimaryHit& hit) {
    const glm::vec3 eye = pass.rays.eye();
    const glm::vec3 direction = pass.rays.direction(point);
    const auto cast = [&](float tnear, RTCRayHit& ray) {
        ray = make_ray_hit(eye, direction, tnear);
        return intersect(pass.rtc_scene, ray);
    };
    // The next crossing after `ray`'s hit: from 2^-20 of its distance on (8 ulps, beyond the
    // rounding of Embree's t), and past that triangle again should it still be met. Small,
    // because a ray skimming a fold between two micro-triangles leaves a few 1e-6 of its
    // distance after it entered (measured: 3.6e-6 at 1280x720, 512²; 2^-17 skipped the exit).
    const auto next_crossing = [&](const RTCRayHit& ray, RTCRayHit& next) {
        float tnear = ray.ray.tfar;
        for (int tries = 0; tries < 2; ++tries) {
            tnear *= 1.0f + std::ldexp(1.0f, -20);
            if (!cast(tnear, next)) {
                return false;
            }
            if (next.hit.primID != ray.hit.primID) {
                break;
            }
            tnear = next.ray.tfar;
        }
        return true;
    };
    const auto resolve = [&](const RTCRayHit& ray) {
        const RTCHit& h = ray.hit;
        return surface_hit(pass.truth, pass.scene, eye, direction, h.primID, h.u, h.v,
                           ray.ray.tfar);
    };
    if (!cast(pass.rays.near_distance(direction), hit.ray)) {
        return false;
    }
    hit.surface = resolve(hit.ray);
    for (int passed = 0; passed < kMaxPassesOver && hit.surface.may_pass_over(); ++passed) {
        RTCRayHit exit;
        if (!next_crossing(hit.ray, exit) ||
            !leaves_through(pass.truth.mesh, exit.hit.primID, direction) ||
            !resolve(exit).lets_out()) {
            return true;
        }
        if (!next_crossing(exit, hit.ray)) {
            return false;  // over the last wall and out of the shell
        }
        hit.surface = resolve(hit.ray);
    }
    return true;
}

CoveredPixel shade(const TruthPass& pass, const PrimaryHit& hit, float lod, bool trace_shadow) {
    return shade_hit(pass.scene, pass.truth, pass.rtc_scene, pass.material, pass.shading, pass.disk,
                     pass.rays.eye(), hit.ray.hit.primID, hit.ray.hit.u, hit.ray.hit.v, hit.surface,
                     lod, trace_shadow);
}

// The antialiased colour of pixel (x, y), linear: the mean over spp x spp rays, one through the
// centre of each cell of an spp x spp grid over the pixel (a fixed pattern: no noise, so the
// same view gives the same frame), each hit shaded at level 0 (the rays sample the footprint
// themselves; a blurred texture would be filtered twice), each miss the background colour.
// Shadow rays only when the colour has shadows in it.
glm::vec3 antialiased_color(const TruthPass& pass, int x, int y, int spp,
                            std::int64_t& shading_fetches) {
    glm::vec3 sum(0.0f);
    for (int j = 0; j < spp; ++j) {
        for (int i = 0; i < spp; ++i) {
            const glm::dvec2 point(x + (i + 0.5) / spp, y + (j + 0.5) / spp);
            PrimaryHit ray;
            if (!trace_primary(pass, point, ray)) {
                sum += glm::vec3(kBackground[0], kBackground[1], kBackground[2]);
                continue;
            }
            const CoveredPixel p = shade(pass, ray, 0.0f, pass.scene.description.shadows);
            sum += p.color;
            shading_fetches += p.shading_fetches;
        }
    }
    return sum / float(spp * spp);
}

}  // namespace

void render_truth(const Scene& scene, const TruthScene& truth, Frame& frame,
                  const TruthRenderOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const TruthScene::Impl& t = truth.impl();
    const std::string differences =
        fingerprint_differences(t.fingerprint, truth_fingerprint(scene, t.options));
    if (!differences.empty()) {
        throw Error("render_truth: the truth scene was built from another surface: " + differences);
    }
    const int spp = options.spp;
    if (spp < 1 || spp > kMaxTruthSpp) {
        throw Error(fmt::format("render_truth: spp must be an integer in [1, {}], got {}",
                                kMaxTruthSpp, spp));
    }
    prepare_frame(frame, scene);
    const TruthPass pass{scene,
                         t,
                         t.bvh.scene(),
                         shader::sampler2D{&scene.texture},
                         frame_shading_inputs(scene),
                         PixelRays(scene),
                         disk_shadow_directions(scene.description.light)};
    const int width = scene.description.width;
    std::atomic<std::int64_t> shading_fetches{0};

    CoarseSurface(scene).for_each_tile([&](const CoarseSurface::Tile& tile) {
        std::int64_t tile_shading_fetches = 0;
        SurfaceFragment f;
        for (int y = tile.rect.y0; y < tile.rect.y1; ++y) {
            for (int x = tile.rect.x0; x < tile.rect.x1; ++x) {
                const std::size_t i = std::size_t(y) * width + x;
                // The AOVs (and with spp 1 the colour) from the pixel-centre ray.
                PrimaryHit ray;
                if (!trace_primary(pass, glm::dvec2(x + 0.5, y + 0.5), ray)) {
                    write_background(frame, i);
                } else {
                    // With one ray, truth filters as the technique does: at the coarse
                    // fragment's footprint LOD where the coarse mesh covers the pixel (level 0
                    // on the thin outline where only truth does).
                    const float lod = spp == 1 && tile.fragment(x, y, f) ? f.lod : 0.0f;
                    const CoveredPixel p = shade(pass, ray, lod, true);
                    write_covered(frame, i, p);
                    tile_shading_fetches += spp == 1 ? p.shading_fetches : 0;
                }
                if (spp > 1) {
                    const glm::vec3 c = antialiased_color(pass, x, y, spp, tile_shading_fetches);
                    std::copy(&c[0], &c[0] + 3, &frame.color.samples[i * 3]);
                }
            }
        }
        shading_fetches += tile_shading_fetches;
    });
    finish_stats(frame, shading_fetches);
    frame.stats.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Frame render_truth(const Scene& scene, const TruthScene& truth, const TruthRenderOptions& options) {
    Frame frame;
    render_truth(scene, truth, frame, options);
    return frame;
}

}  // namespace parallax
