// Bad and extreme inputs for every technique, through parallax::shader::trace and
// shade_blinn_phong: grazing, edge-on and back-facing views, zero to huge depth scales, layer and
// iteration requests out of range, degenerate height fields and level-of-detail values. Every call
// must return (all loops are bounded by shaders/common/limits.glsl), with finite numbers, a uv
// inside the shell, a height in [0, 1] and no more fetches than the limits allow.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/shared_code.hpp"
#include "core/texture.hpp"

namespace parallax::shader {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSize = 64;
const float kNaN = std::numeric_limits<float>::quiet_NaN();

// 4-channel material: colour from the texel position, height from `height(x, y)` in channel 3.
template <class F>
Texture2D material(F height, Wrap wrap = Wrap::repeat) {
    ImageF image(kSize, kSize, 4);
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            image.at(x, y, 0) = float(x) / kSize;
            image.at(x, y, 1) = float(y) / kSize;
            image.at(x, y, 2) = 0.5f;
            image.at(x, y, 3) = height(x, y);
        }
    }
    return make_texture(image, wrap);
}

struct Field {
    std::string name;
    Texture2D texture;
};

std::vector<Field> fields() {
    std::mt19937 rng(12345);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    ImageF noise(kSize, kSize, 1);
    for (float& h : noise.samples) {
        h = unit(rng);
    }
    std::vector<Field> f;
    f.push_back({"constant 0", material([](int, int) { return 0.0f; })});
    f.push_back({"constant 1", material([](int, int) { return 1.0f; })});
    f.push_back({"noise", material([&](int x, int y) { return noise.at(x, y); })});
    // Vertical steps: blocks of 8 texels alternating between the bottom and the top of the shell,
    // plus a one-texel wall, clamp to edge so the outermost blocks extend forever.
    f.push_back({"steps", material(
                              [](int x, int y) {
                                  if (x == 40) {
                                      return 1.0f;
                                  }
                                  return ((x / 8 + y / 16) % 2) ? 1.0f : 0.0f;
                              },
                              Wrap::clamp_to_edge)});
    return f;
}

vec3 view_from_angles(double elevation_deg, double azimuth_deg) {
    const double e = elevation_deg * kPi / 180, a = azimuth_deg * kPi / 180;
    return vec3(float(std::cos(e) * std::cos(a)), float(std::cos(e) * std::sin(a)),
                float(std::sin(e)));
}

// Straight down to edge-on and below: z < 0 is a back-facing interpolated normal.
std::vector<vec3> views() {
    std::vector<vec3> v;
    for (double e : {90.0, 30.0, 5.0, 1.0, 0.5, 0.0, -0.5, -30.0, -90.0}) {
        for (double a : {0.0, 45.0, 200.0}) {
            v.push_back(view_from_angles(e, a));
        }
    }
    v.push_back(vec3(1, 0, 0));   // exactly edge-on, z = 0
    v.push_back(vec3(0, 0, -1));  // exactly from behind
    return v;
}

struct Layers {
    int min, max;
};

// The horizontal reach of the shell: |F| = s |v.xy| / v.z for the view as the techniques bend it
// (safe_view: v.z raised to MIN_VIEW_COSINE, renormalised). No technique may go further.
double shell_reach(vec3 view, float s) {
    const dvec3 v =
        normalize(dvec3(view.x, view.y, std::max(double(view.z), double(MIN_VIEW_COSINE))));
    return double(s) * length(dvec2(v.x, v.y)) / v.z;
}

// The most fetches a technique may spend for these parameters, from limits.glsl: steep and pom
// march at most hi <= MAX_LAYERS layers (hi is the clamped max_layers request) plus the first
// sample; relief and secant add one fetch per refinement step, clamped to [0,
// MAX_REFINEMENT_STEPS]; parallax-slope spends 1 + 5 per iteration, iterations clamped to [1,
// MAX_SLOPE_ITERATIONS].
int fetch_bound(Technique t, const TechniqueParams& p) {
    switch (t) {
        case Technique::none:
        case Technique::bump:
            return 0;
        case Technique::parallax:
        case Technique::parallax_limited:
            return 1;
        case Technique::parallax_slope:
            return 1 + 5 * std::clamp(p.iterations, 1, MAX_SLOPE_ITERATIONS);
        case Technique::steep:
        case Technique::pom: {
            const int lo = std::clamp(p.min_layers, 1, MAX_LAYERS);
            return 1 + std::clamp(p.max_layers, lo, MAX_LAYERS);
        }
        case Technique::relief:
        case Technique::secant: {
            const int lo = std::clamp(p.min_layers, 1, MAX_LAYERS);
            return 1 + std::clamp(p.max_layers, lo, MAX_LAYERS) +
                   std::clamp(p.refinement_steps, 0, MAX_REFINEMENT_STEPS);
        }
        case Technique::vdm:           // reads a table: tests/techniques/vdm_test.cpp
        case Technique::sphere_trace:  // reads a volume: tests/techniques/sphere_trace_test.cpp
        case Technique::maxmip:        // reads a pyramid: tests/techniques/maxmip_test.cpp
        case Technique::cone:          // reads a cone map: tests/techniques/cone_test.cpp
        case Technique::relaxed_cone:  // reads one: tests/techniques/cone_test.cpp
        case Technique::truth:         // not shared code
            break;                     // never traced here
    }
    return 0;
}

// Collects failures instead of asserting each of ~10^5 cases, so a broken invariant prints a
// readable sample rather than flooding the log.
class Failures {
  public:
    void add(const std::string& what) {
        if (++count_ <= 20) {
            sample_ += what + "\n";
        }
    }
    void expect_none(const char* what) const {
        EXPECT_EQ(count_, 0) << what << ", first failures:\n" << sample_;
    }

  private:
    long count_ = 0;
    std::string sample_;
};

std::string describe(Technique t, const std::string& field, vec3 v, const TechniqueParams& p,
                     const TraceResult& r) {
    std::ostringstream s;
    s << technique_info(t).name << " on " << field << ": v (" << v.x << "," << v.y << "," << v.z
      << ") s " << p.depth_scale << " lod " << p.height_lod << " layers " << p.min_layers << ".."
      << p.max_layers << " iterations " << p.iterations << " refinements " << p.refinement_steps
      << " -> uv (" << r.uv.x << "," << r.uv.y << ") height " << r.height << " fetches "
      << r.fetches;
    return s.str();
}

bool finite(vec3 c) {
    return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z);
}

// Every request combination a technique reads: depth scales 0 to 10 and lods from -5 to NaN for
// all; layer requests (0, 1, 256, 100000, negative, min > max) for steep and pom; iteration
// requests (0, -5, 1, 1000) for parallax-slope; refinement requests (0, -5, 1, 16, 1000) for
// relief and secant, which also march in layers.
std::vector<TechniqueParams> requests(Technique t) {
    const bool refined = t == Technique::relief || t == Technique::secant;
    const bool layered = t == Technique::steep || t == Technique::pom || refined;
    const bool iterated = t == Technique::parallax_slope;
    std::vector<Layers> layers{{8, 32}};
    if (layered) {
        layers = {{0, 0},  {1, 1},       {256, 256},   {100000, 100000}, {-3, -3},
                  {8, 32}, {-3, 100000}, {100000, -3}, {0, 256}};
    }
    std::vector<int> iterations{4};
    if (iterated) {
        iterations = {0, -5, 1, 1000};
    }
    std::vector<int> refinements{5};
    if (refined) {
        refinements = {0, -5, 1, 16, 1000};
    }
    std::vector<TechniqueParams> all;
    for (float s : {0.0f, 1e-6f, 0.05f, 1.0f, 10.0f}) {
        for (float lod : {-5.0f, 0.0f, 3.0f, 100.0f, kNaN}) {
            for (const Layers& l : layers) {
                for (int n : iterations) {
                    for (int r : refinements) {
                        TechniqueParams p{};
                        p.depth_scale = s;
                        p.lod = lod;
                        p.height_lod = lod;
                        p.min_layers = l.min;
                        p.max_layers = l.max;
                        p.iterations = n;
                        p.refinement_steps = r;
                        all.push_back(p);
                    }
                }
            }
        }
    }
    return all;
}

TEST(Robustness, EveryTechniqueStaysFiniteBoundedAndInsideTheShell) {
    const std::vector<Field> all_fields = fields();
    const std::vector<vec3> all_views = views();
    const vec2 uv0s[] = {vec2(0.5f, 0.5f), vec2(0.99f, 0.01f)};

    Failures not_finite, outside_shell, out_of_range, too_many_fetches;
    long calls = 0;
    // vdm reads a baked table: tests/techniques/vdm_test.cpp stresses it the same way.
    std::vector<int> most_fetches(shader_techniques().size(), 0);
    for (const TechniqueInfo& info : material_only_techniques()) {
        const Technique t = info.id;
        for (const TechniqueParams& p : requests(t)) {
            for (const Field& field : all_fields) {
                for (vec3 v : all_views) {
                    for (vec2 uv0 : uv0s) {
                        const TraceResult r = trace(t, sampler2D{&field.texture}, uv0, v, p);
                        ++calls;
                        most_fetches[int(t)] = std::max(most_fetches[int(t)], r.fetches);
                        if (!std::isfinite(r.uv.x) || !std::isfinite(r.uv.y) ||
                            !std::isfinite(r.height)) {
                            not_finite.add(describe(t, field.name, v, p, r));
                            continue;
                        }
                        // Float rounding: 1e-5 relative for one offset, plus up to MAX_LAYERS
                        // accumulated steps, each rounding uv by 1.2e-7 relative (4e-5 in all,
                        // with margin).
                        const double reach = shell_reach(v, p.depth_scale);
                        const double slack = reach * 1e-5 + 4e-5 * (1 + length(uv0) + reach);
                        if (length(dvec2(r.uv) - dvec2(uv0)) > reach + slack) {
                            outside_shell.add(describe(t, field.name, v, p, r) + " reach " +
                                              std::to_string(reach));
                        }
                        // Heights are texel values (in [0, 1] here) or heights between two
                        // layers; 1e-6 allows pom's accumulated layer rounding.
                        if (r.height < -1e-6f || r.height > 1.0f + 1e-6f) {
                            out_of_range.add(describe(t, field.name, v, p, r));
                        }
                        if (r.fetches < 0 || r.fetches > fetch_bound(t, p)) {
                            too_many_fetches.add(describe(t, field.name, v, p, r));
                        }
                    }
                }
            }
        }
    }
    not_finite.expect_none("non-finite uv or height");
    outside_shell.expect_none("uv outside the shell");
    out_of_range.expect_none("height outside [0, 1]");
    too_many_fetches.expect_none("fetches above the limits");
    // The limits are reached, so the bounds above are the real ones, not loose ones.
    EXPECT_EQ(most_fetches[int(Technique::steep)], MAX_LAYERS + 1);
    EXPECT_EQ(most_fetches[int(Technique::pom)], MAX_LAYERS + 1);
    EXPECT_EQ(most_fetches[int(Technique::relief)], MAX_LAYERS + 1 + MAX_REFINEMENT_STEPS);
    EXPECT_EQ(most_fetches[int(Technique::secant)], MAX_LAYERS + 1 + MAX_REFINEMENT_STEPS);
    EXPECT_EQ(most_fetches[int(Technique::parallax_slope)], 1 + 5 * MAX_SLOPE_ITERATIONS);
    std::printf("%ld traces\n", calls);
}

TEST(Robustness, ShadingTheResultsGivesFiniteColour) {
    const std::vector<Field> all_fields = fields();
    const float lods[] = {-5.0f, 0.0f, 3.0f, 100.0f, kNaN};
    // Above, edge-on, below, grazing, and (per view) exactly opposite the view, where the
    // half vector light + view is zero.
    const vec3 lights[] = {normalize(vec3(0.3f, 0.2f, 1.0f)), vec3(1, 0, 0), vec3(0, 0, -1),
                           view_from_angles(0.5, 120.0)};
    Failures not_finite;
    Failures negative;
    for (const TechniqueInfo& info : material_only_techniques()) {
        for (const Field& field : all_fields) {
            for (vec3 v : views()) {
                for (float s : {0.0f, 1e-6f, 0.05f, 10.0f}) {
                    for (float lod : lods) {
                        TechniqueParams p;
                        p.depth_scale = s;
                        p.lod = lod;
                        p.height_lod = lod;
                        p.min_layers = 8;
                        p.max_layers = 100000;
                        p.iterations = 1000;
                        p.refinement_steps = 1000;
                        p.silhouettes = 0;
                        const TraceResult r =
                            trace(info.id, sampler2D{&field.texture}, vec2(0.3f, 0.7f), v, p);
                        for (vec3 light : {lights[0], lights[1], lights[2], lights[3], -v}) {
                            ShadingInputs in;
                            in.view_ts = v;
                            in.light_ts = light;
                            in.light_radiance = vec3(3.0f);
                            in.ambient = vec3(0.05f);
                            in.specular = 0.5f;
                            in.shininess = 64.0f;
                            in.depth_scale = s;
                            in.bump = info.bump_normal;
                            in.light_visibility = 1.0f;
                            // The extreme of --uv-tiling's range (1000 by 0.001) for one light.
                            in.uv_aspect = light == -v ? vec2(1000.0f, 0.001f) : vec2(1.0f);
                            in.normal_mapped = false;  // normal_map_test covers the map
                            int fetches = r.fetches;
                            const vec3 c = shade_blinn_phong(sampler2D{&field.texture},
                                                             sampler2D{&field.texture}, r.uv, p.lod,
                                                             in, fetches);
                            if (!finite(c) || fetches != r.fetches + (in.bump ? 5 : 1)) {
                                not_finite.add(describe(info.id, field.name, v, p, r) + " colour " +
                                               std::to_string(c.x) + " fetches " +
                                               std::to_string(fetches));
                            } else if (c.x < 0 || c.y < 0 || c.z < 0) {
                                negative.add(describe(info.id, field.name, v, p, r));
                            }
                        }
                    }
                }
            }
        }
    }
    not_finite.expect_none(
        "non-finite colour or unexpected shading fetch count (1, or 5 with bump)");
    negative.expect_none("negative colour");
}

}  // namespace
}  // namespace parallax::shader
