// How close truth is to the surface it stands for (docs/truth.md, "Accuracy"): on the plane
// against the exact bilinear field (tests/truth/bilinear_caster.hpp, an independent ray caster),
// on the curved meshes against truth at a much higher density, for every built-in material at
// elevations 90° to 5° and several micro-mesh densities. Prints a Markdown table: mean and p99
// uv error (texels, Euclidean) over pixels both hit, coverage mismatches (on the plane not
// counting rays through the shell's open side, which the exact caster does not model), and the
// truth's build time, triangles and memory.
//
//   parallax_truth_accuracy_sweep [--size WxH] [--material-size N] [--densities a,b,...]
//                                 [--meshes a,b,...] [--reference-density V]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/parse.hpp"
#include "truth/bilinear_caster.hpp"
#include "truth/truth_renderer.hpp"

namespace {

using namespace parallax;

struct Options {
    int width = 320;
    int height = 180;
    int material_size = 128;
    std::vector<float> densities{1.0f, 2.0f, 4.0f};
    std::vector<std::string> meshes{"plane", "sphere", "torus"};
    float reference_density = 8.0f;
};

struct Agreement {
    double mean = 0.0;
    double p99 = 0.0;
    int over = 0;  // pixels more than 0.05 texel off
    int mismatched = 0;
};

// uv error in texels (Euclidean, wrap-aware), mean and p99 over the pixels both hit.
template <class Reference>
Agreement agreement(const Frame& f, int size, const Reference& reference) {
    std::vector<double> errors;
    Agreement a;
    for (int y = 0; y < f.height; ++y) {
        for (int x = 0; x < f.width; ++x) {
            const std::size_t i = std::size_t(y) * f.width + x;
            glm::dvec2 uv;
            bool skip = false;
            const bool hit = reference(x, y, i, uv, skip);
            if (skip) {
                continue;
            }
            if (!hit || f.mask[i] == 0.0f) {
                a.mismatched += hit != (f.mask[i] > 0.0f) ? 1 : 0;
                continue;
            }
            const double du = testing::wrapped_texels(f.u[i], uv.x, size);
            const double dv = testing::wrapped_texels(f.v[i], uv.y, size);
            errors.push_back(std::sqrt(du * du + dv * dv));
        }
    }
    for (const double e : errors) {
        a.mean += e / double(errors.size());
        a.over += e > 0.05 ? 1 : 0;
    }
    std::sort(errors.begin(), errors.end());
    a.p99 = errors.empty() ? 0.0 : errors[std::size_t(0.99 * double(errors.size() - 1))];
    return a;
}

std::vector<float> parse_density_list(const char* text) {
    const std::optional<std::vector<float>> values = try_parse_floats(text);
    if (!values || values->empty()) {
        throw Error(fmt::format("--densities: expected comma-separated numbers, got '{}'", text));
    }
    return *values;
}

std::vector<std::string> parse_names(const std::string& text) {
    std::vector<std::string> names;
    std::size_t begin = 0;
    for (;;) {
        const std::size_t comma = text.find(',', begin);
        names.push_back(text.substr(begin, comma - begin));
        if (comma == std::string::npos) {
            return names;
        }
        begin = comma + 1;
    }
}

Options parse(int argc, char** argv) {
    Options o;
    for (int k = 1; k + 1 < argc; k += 2) {
        const std::string flag = argv[k];
        const char* value = argv[k + 1];
        if (flag == "--size") {
            if (std::sscanf(value, "%dx%d", &o.width, &o.height) != 2) {
                throw Error(fmt::format("--size: expected WxH, got '{}'", value));
            }
        } else if (flag == "--material-size") {
            o.material_size = std::atoi(value);
        } else if (flag == "--densities") {
            o.densities = parse_density_list(value);
        } else if (flag == "--meshes") {
            o.meshes = parse_names(value);
        } else if (flag == "--reference-density") {
            o.reference_density = std::strtof(value, nullptr);
        } else {
            throw Error("unknown flag " + flag);
        }
    }
    return o;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void run(const Options& o) {
    std::printf(
        "%dx%d, %d² materials, depth scale 0.05, camera yaw 30°, distance 3.2; "
        "reference: the exact bilinear field on the plane, truth at density %g on the "
        "other meshes\n\n",
        o.width, o.height, o.material_size, double(o.reference_density));
    std::printf(
        "| material | mesh | density | elevation | mean (texels) | p99 (texels) | "
        "px > 0.05 texel | mismatched px | build s | Mtriangles | MB |\n"
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (const std::string& material : builtin_material_names()) {
        for (const std::string& mesh : o.meshes) {
            SceneDescription d;
            d.material.builtin = material;
            d.material.builtin_size = o.material_size;
            d.mesh = mesh;
            d.width = o.width;
            d.height = o.height;
            Scene scene = build_scene(d);
            const bool plane = mesh == "plane";
            std::unique_ptr<TruthScene> reference;
            if (!plane) {
                reference = std::make_unique<TruthScene>(scene, TruthOptions{o.reference_density});
            }
            for (const float density : o.densities) {
                const auto start = std::chrono::steady_clock::now();
                const TruthScene truth(scene, {density});
                const double build = seconds_since(start);
                for (const float elevation : {90.0f, 60.0f, 30.0f, 15.0f, 5.0f}) {
                    scene.description.camera.pitch_deg = elevation;
                    const Frame f = render_truth(scene, truth);
                    Agreement a;
                    if (plane) {
                        const testing::BilinearPlaneCaster exact(scene);
                        a = agreement(f, o.material_size,
                                      [&](int x, int y, std::size_t, glm::dvec2& uv, bool& skip) {
                                          const auto hit = exact.cast(
                                              testing::pixel_ray(scene.description, x, y));
                                          if (hit) {
                                              uv = hit->uv;
                                              skip = hit->through_side;
                                          }
                                          return hit.has_value();
                                      });
                    } else {
                        const Frame r = render_truth(scene, *reference);
                        a = agreement(f, o.material_size,
                                      [&](int, int, std::size_t i, glm::dvec2& uv, bool&) {
                                          uv = glm::dvec2(r.u[i], r.v[i]);
                                          return r.mask[i] > 0.0f;
                                      });
                    }
                    std::printf(
                        "| %s | %s | %g | %g° | %.4f | %.4f | %d | %d | %.2f | %.2f | %.0f |\n",
                        material.c_str(), mesh.c_str(), double(density), double(elevation), a.mean,
                        a.p99, a.over, a.mismatched, build, double(truth.triangle_count()) * 1e-6,
                        double(truth.memory_bytes()) / 1e6);
                    std::fflush(stdout);
                }
            }
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    try {
        run(parse(argc, argv));
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "parallax_truth_accuracy_sweep: %s\n", e.what());
        return 1;
    }
}
