// CPU/GPU parity (issue 4): every shared technique on every built-in mesh, rendered by the CPU
// reference renderer and by OpenGL (llvmpipe here, a real GPU elsewhere) from the same shared
// source, must agree. Tolerances and why:
// - coverage: both rasterize the same triangles at the same pixel centres, but GL's edge rules
//   (top-left) and its fixed-point snapping differ from our inclusive float edge test on the
//   outline, so pixels exactly on an edge may go either way: at most 0.5 % of covered pixels;
// - uv within 0.05 texel on >= 99 % of pixels covered by both: the same float arithmetic in a
//   different order (GPU FMA, varyings interpolated by the rasterizer) moves uv by ~1e-6; the
//   1 % allows for pixels where a search's stopping sample flips on such a rounding (a ray
//   grazing a layer), which moves the hit by a layer;
// - colour PSNR >= 40 dB (display-encoded): same shading code; texture filtering differs only
//   in the GPU's reduced-precision bilinear weights (8 bits on llvmpipe, GL allows that).
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/frame_io.hpp"
#include "core/image_io.hpp"
#include "core/procedural_materials.hpp"
#include "core/scene.hpp"
#include "core/shader_sources.hpp"
#include "core/technique_parameters.hpp"
#include "cpu/cpu_renderer.hpp"
#include "gpu/gl_program.hpp"
#include "gpu/gpu_renderer.hpp"
#include "support/small_baked_data.hpp"
#include "support/temp_dir.hpp"

namespace parallax {
namespace {

GpuRenderer& gpu() {
    static GpuRenderer renderer;
    return renderer;
}

struct Parity {
    double coverage_mismatch;  // fraction of pixels covered by CPU
    double uv_within;          // fraction of jointly covered pixels within 0.05 texel
    double psnr;
};

Parity parity(const Frame& cpu, const Frame& gpu_frame, glm::vec2 texels) {
    std::int64_t covered = 0, mismatch = 0, both = 0, close = 0;
    double squared = 0.0;
    const ImageF a = color_for_display(cpu);
    const ImageF b = color_for_display(gpu_frame);
    for (std::size_t i = 0; i < cpu.mask.size(); ++i) {
        covered += cpu.mask[i] > 0.5f;
        const bool in_a = cpu.mask[i] > 0.5f;
        const bool in_b = gpu_frame.mask[i] > 0.5f;
        mismatch += in_a != in_b;
        if (in_a && in_b) {
            ++both;
            const glm::vec2 d(cpu.u[i] - gpu_frame.u[i], cpu.v[i] - gpu_frame.v[i]);
            const glm::vec2 wrapped = d - glm::round(d);  // the texture repeats
            close += glm::length(wrapped * texels) <= 0.05f;
        }
    }
    for (std::size_t i = 0; i < a.samples.size(); ++i) {
        const double e = double(a.samples[i]) - double(b.samples[i]);
        squared += e * e;
    }
    const double mse = squared / double(a.samples.size());
    return {covered ? double(mismatch) / double(covered) : 0.0,
            both ? double(close) / double(both) : 1.0,
            mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : 99.0};
}

// The bounds of the header, for one frame pair.
void expect_parity(const Parity& p, const std::string& where) {
    EXPECT_LE(p.coverage_mismatch, 0.005) << where;
    EXPECT_GE(p.uv_within, 0.99) << where;
    EXPECT_GE(p.psnr, 40.0) << where;
}

// The view every parity test renders: a 128² built-in material, 160x90, the camera `pitch`
// degrees above the plane.
SceneDescription parity_view(const std::string& mesh, const std::string& material, float pitch) {
    SceneDescription d;
    d.mesh = mesh;
    d.material.builtin = material;
    d.material.builtin_size = 128;
    d.width = 160;
    d.height = 90;
    d.camera.pitch_deg = pitch;
    return d;
}

TEST(GpuParity, EveryTechniqueOnEveryMesh) {
    std::printf("GPU: %s\n", gpu().renderer().c_str());
    std::int64_t shadowed_pixels = 0;  // vdm --shadows, all meshes
    for (const std::string& mesh : mesh_names()) {
        SceneDescription d = parity_view(mesh, "bricks", 25.0f);
        Scene scene = build_scene(d);
        // vdm with a small table (64² texels, 2 groups of components): parity, not accuracy,
        // is tested.
        scene.baked[std::size_t(DataKind::vdm)] =
            testing::small_vdm(scene.texture, scene.material.hash, d.depth_scale, 8, 64);
        scene.baked[std::size_t(DataKind::distance)] = testing::small_distance(
            scene.texture, scene.material.hash, d.depth_scale, DistanceBakeOptions{}.slices);
        testing::attach_max_pyramid(scene);
        testing::attach_cone_map(scene);
        testing::attach_relaxed_cone_map(scene);
        const glm::vec2 texels(scene.texture.levels[0].width, scene.texture.levels[0].height);
        std::vector<std::pair<Technique, bool>> runs;  // technique, shadows
        for (const TechniqueInfo& t : shader_techniques()) {
            runs.emplace_back(t.id, false);
        }
        for (const TechniqueInfo& t : shader_techniques()) {
            if (t.shadow != nullptr) {
                runs.emplace_back(t.id, true);  // its own shadow method as well (vdm's table test)
            }
        }
        for (const auto& [technique, shadows] : runs) {
            scene.description.technique = technique;
            scene.description.shadows = shadows;
            // A low light for the shadow run, so that every mesh has shadows to compare.
            scene.description.light.vector =
                shadows ? glm::normalize(glm::vec3(-0.5f, 0.12f, 0.6f)) : d.light.vector;
            const Frame cpu = render_cpu(scene);
            const Frame g = gpu().render(scene);
            const Parity p = parity(cpu, g, texels);
            const std::string where =
                mesh + "/" + technique_info(technique).name + (shadows ? " --shadows" : "");
            std::printf("%-24s coverage mismatch %.4f  uv within 0.05 texel %.4f  PSNR %.1f dB\n",
                        where.c_str(), p.coverage_mismatch, p.uv_within, p.psnr);
            if (shadows) {
                // The shadow test really runs on both sides, and they agree.
                const auto count = [](const Frame& f) {
                    return std::count_if(f.shadow.begin(), f.shadow.end(),
                                         [](float x) { return x > 0.5f; });
                };
                std::printf("%-24s shadowed pixels: cpu %ld, gpu %ld\n", where.c_str(),
                            long(count(cpu)), long(count(g)));
                shadowed_pixels += count(cpu);
                EXPECT_NEAR(double(count(g)), double(count(cpu)), 0.005 * double(count(cpu)) + 2)
                    << where;
            }
            expect_parity(p, where);
        }
    }
    EXPECT_GT(shadowed_pixels, 100) << "the shadow runs must have shadows to compare";
}

// The curved shell (docs/techniques/silhouettes.md) on both sides, on the curved meshes, at a low
// camera where the silhouette's band is wide: the same bounds. The band must really be cut, so
// the CPU frame covers fewer pixels than the flat shell's.
TEST(GpuParity, CurvedShellSilhouettes) {
    for (const std::string mesh : {"sphere", "cylinder", "torus"}) {
        SceneDescription d = parity_view(mesh, "bricks", 10.0f);
        d.depth_scale = 0.1f;
        Scene scene = build_scene(d);
        testing::attach_small_distance(scene);  // sphere-trace's
        testing::attach_max_pyramid(scene);     // maxmip's, cone's and relaxed-cone's
        testing::attach_cone_map(scene);
        testing::attach_relaxed_cone_map(scene);
        const glm::vec2 texels(scene.texture.levels[0].width, scene.texture.levels[0].height);
        for (const TechniqueInfo& t : shader_techniques()) {
            if (!reads(technique_parameter("silhouettes"), t.id)) {
                continue;
            }
            scene.description.technique = t.id;
            scene.description.silhouettes = 0;
            const std::int64_t flat_covered = render_cpu(scene).stats.covered_pixels;
            scene.description.silhouettes = 1;
            const Frame cpu = render_cpu(scene);
            const Frame g = gpu().render(scene);
            const Parity p = parity(cpu, g, texels);
            const std::string where = mesh + "/" + t.name + " --silhouettes 1";
            std::printf(
                "%-32s covered %lld of the flat shell's %lld; coverage mismatch %.4f  uv "
                "within 0.05 texel %.4f  PSNR %.1f dB\n",
                where.c_str(), static_cast<long long>(cpu.stats.covered_pixels),
                static_cast<long long>(flat_covered), p.coverage_mismatch, p.uv_within, p.psnr);
            EXPECT_LT(cpu.stats.covered_pixels, flat_covered) << where;
            expect_parity(p, where);
        }
    }
}

// A disk light's soft shadows (common/soft_shadow.glsl) on both sides: the shadow AOV holds the
// share of the light hidden, and the two frames' shares agree (mean |difference| over the pixels
// both cover, the shadow mismatch, below 0.005) within the same bounds as above; a technique
// that keeps its hard method under the disk (maxmip) draws no penumbra on either side.
TEST(GpuParity, SoftShadowsUnderADiskLight) {
    for (const std::string mesh : {"plane", "sphere"}) {
        SceneDescription d = parity_view(mesh, "spikes", 30.0f);
        d.shadows = true;
        d.light.vector = glm::normalize(glm::vec3(-1.0f, 0.4f, 0.3f));
        d.light.angular_radius_deg = 5.0f;
        Scene scene = build_scene(d);
        testing::attach_max_pyramid(scene);
        const glm::vec2 texels(scene.texture.levels[0].width, scene.texture.levels[0].height);
        for (const Technique t : {Technique::pom, Technique::maxmip}) {
            scene.description.technique = t;
            const Frame cpu = render_cpu(scene);
            const Frame g = gpu().render(scene);
            const std::string where = mesh + "/" + technique_info(t).name + " --light-radius 5";
            double difference = 0.0;
            std::int64_t both = 0, penumbra = 0;
            for (std::size_t i = 0; i < cpu.mask.size(); ++i) {
                if (cpu.mask[i] > 0.5f && g.mask[i] > 0.5f) {
                    difference += std::abs(cpu.shadow[i] - g.shadow[i]);
                    ++both;
                    penumbra += cpu.shadow[i] > 0.01f && cpu.shadow[i] < 0.99f;
                }
            }
            std::printf("%-32s penumbra pixels %lld, mean shadow difference %.5f\n", where.c_str(),
                        static_cast<long long>(penumbra),
                        difference / double(std::max<std::int64_t>(both, 1)));
            // pom's own method is the light march, whose soft form runs under a disk; maxmip
            // keeps its exact hard walk (TechniqueParams::soft_shadows), on both sides.
            if (t == Technique::maxmip) {
                EXPECT_EQ(penumbra, 0) << where;
            } else {
                EXPECT_GT(penumbra, 100) << where;
            }
            EXPECT_LT(difference / double(std::max<std::int64_t>(both, 1)), 0.005) << where;
            expect_parity(parity(cpu, g, texels), where);
        }
    }
}

// The horizon map's shadows (common/horizon_shadow.glsl) on both sides, with every technique in
// shared code, hard under a direction and soft under a 5° disk: the shadowed pixels and the
// shares agree as the techniques' own methods' do above (the map's texels are the same floats
// on both sides; its bilinear weights are the GPU's).
TEST(GpuParity, HorizonShadowsWithEveryTechnique) {
    for (const std::string mesh : {"plane", "sphere"}) {
        SceneDescription d = parity_view(mesh, "spikes", 30.0f);
        d.shadows = true;
        d.shadow_method = ShadowMethod::horizon;
        d.light.vector = glm::normalize(glm::vec3(-1.0f, 0.4f, 0.3f));
        Scene scene = build_scene(d);
        testing::attach_every_small_baked_data(scene);
        const glm::vec2 texels(scene.texture.levels[0].width, scene.texture.levels[0].height);
        for (const TechniqueInfo& t : shader_techniques()) {
            for (const float radius : {0.0f, 5.0f}) {
                scene.description.technique = t.id;
                scene.description.light.angular_radius_deg = radius;
                const Frame cpu = render_cpu(scene);
                const Frame g = gpu().render(scene);
                const std::string where = mesh + "/" + t.name + " --shadows horizon" +
                                          (radius > 0.0f ? " --light-radius 5" : "");
                double difference = 0.0;
                std::int64_t both = 0, shadowed = 0;
                for (std::size_t i = 0; i < cpu.mask.size(); ++i) {
                    if (cpu.mask[i] > 0.5f && g.mask[i] > 0.5f) {
                        difference += std::abs(cpu.shadow[i] - g.shadow[i]);
                        ++both;
                        shadowed += cpu.shadow[i] > 0.5f;
                    }
                }
                const double mean = difference / double(std::max<std::int64_t>(both, 1));
                std::printf("%-48s shadowed pixels %lld, mean shadow difference %.5f\n",
                            where.c_str(), static_cast<long long>(shadowed), mean);
                EXPECT_GT(shadowed, 100) << where;
                EXPECT_LT(mean, 0.005) << where;
                expect_parity(parity(cpu, g, texels), where);
            }
        }
    }
}

// Every height LOD policy picks the same level on both sides (pixel_height_lod, called by the
// CPU's fragment setup and by render.frag), within the bounds above, for every technique with
// height fetches: layered (the step divided by the layers, TECHNIQUE_LAYERED on the GPU) and
// not. A policy the GPU did not receive (a forgotten uniform reads 0, level0) would show: at
// this grazing view the policies' frames differ from each other.
// The pixel depth offset (gl_FragDepth against the CPU's walk over a pixel's fragments) where
// two shapes meet: a sphere sunk into the plane and two crossing cubes, every technique, and pom
// with the coarse depth too. Besides the header's bounds the two sides see the same shape (the
// part AOV) at all but 0.5 % of the pixels: where the two displaced surfaces meet, their seen
// depths differ by float rounding only at the line itself.
TEST(GpuParity, PixelDepthOffsetWhereShapesMeet) {
    for (const std::string mesh : {"plane+sphere@0:0:0:0.5", "cube+cube@0.5:0.5:0.5:0.8"}) {
        Scene scene = build_scene(parity_view(mesh, "bricks", 30.0f));
        testing::attach_every_small_baked_data(scene);
        const glm::vec2 texels(scene.texture.levels[0].width, scene.texture.levels[0].height);
        std::vector<std::pair<Technique, bool>> runs;  // technique, pixel depth offset
        for (const TechniqueInfo& t : shader_techniques()) {
            runs.emplace_back(t.id, true);
        }
        runs.emplace_back(Technique::pom, false);
        for (const auto& [technique, depth_offset] : runs) {
            scene.description.technique = technique;
            scene.description.pixel_depth_offset = depth_offset;
            const Frame cpu = render_cpu(scene);
            const Frame g = gpu().render(scene);
            std::int64_t both = 0, other_part = 0, second_part = 0;
            for (std::size_t i = 0; i < cpu.mask.size(); ++i) {
                if (cpu.mask[i] > 0.5f && g.mask[i] > 0.5f) {
                    ++both;
                    other_part += cpu.part[i] != g.part[i];
                    second_part += cpu.part[i] == 1.0f;
                }
            }
            const std::string where =
                mesh + "/" + technique_info(technique).name + (depth_offset ? "" : " coarse depth");
            const Parity p = parity(cpu, g, texels);
            std::printf(
                "%-40s coverage mismatch %.4f  uv within 0.05 texel %.4f  PSNR %.1f dB  "
                "other shape %.4f\n",
                where.c_str(), p.coverage_mismatch, p.uv_within, p.psnr,
                double(other_part) / double(both));
            expect_parity(p, where);
            EXPECT_LE(double(other_part), 0.005 * double(both)) << where;
            EXPECT_GT(second_part, 200) << where << ": both shapes must be in view";
        }
    }
}

// A tiling that differs per axis (--uv-tiling 1,2: core/uv_tiling.hpp): the trace's uv-space
// view and light, the shading's normal and the curved shell's shape operator on both sides,
// with every technique's own shadows and the horizon map's. The same bounds.
TEST(GpuParity, TilingThatDiffersPerAxis) {
    for (const std::string mesh : {"plane", "sphere"}) {
        SceneDescription d = parity_view(mesh, "bricks", 25.0f);
        d.uv_tiling = glm::vec2(1.0f, 2.0f);
        d.light.vector = glm::normalize(glm::vec3(-0.5f, 0.25f, 0.6f));
        Scene scene = build_scene(d);
        testing::attach_every_small_baked_data(scene);
        const glm::vec2 texels(scene.texture.levels[0].width, scene.texture.levels[0].height);
        for (const TechniqueInfo& t : shader_techniques()) {
            scene.description.technique = t.id;
            scene.description.shadows = t.shadow_method != nullptr;
            scene.description.shadow_method = ShadowMethod::own;
            const std::string where = mesh + "/" + t.name + " --uv-tiling 1,2";
            expect_parity(parity(render_cpu(scene), gpu().render(scene), texels), where);
        }
        scene.description.technique = Technique::pom;
        scene.description.shadows = true;
        scene.description.shadow_method = ShadowMethod::horizon;
        expect_parity(parity(render_cpu(scene), gpu().render(scene), texels),
                      mesh + "/pom --shadows horizon --uv-tiling 1,2");
    }
}

// A normal map (core/normal_map.hpp) on both sides: bricks as an EXR with a wavy 48x48 map (not
// the material's size, so its level is the footprint's plus log2 of the ratio), in OpenGL's and
// DirectX's green convention. The same bounds.
TEST(GpuParity, NormalMap) {
    testing::TempDir dir;
    const Material bricks = builtin_material("bricks", 128);
    std::vector<ExrChannel> channels = {{"R", {}}, {"G", {}}, {"B", {}}, {"A", {}}};
    for (std::size_t i = 0; i < bricks.rgba.samples.size(); ++i) {
        channels[i % 4].values.push_back(bricks.rgba.samples[i]);
    }
    save_exr(dir / "bricks.exr", 128, 128, channels);
    ImageF wavy(48, 48, 3);
    for (int y = 0; y < 48; ++y) {
        for (int x = 0; x < 48; ++x) {
            const glm::vec3 n = glm::normalize(glm::vec3(0.6f * std::sin(0.5f * float(x)),
                                                         0.6f * std::cos(0.3f * float(y)), 1.0f));
            for (int c = 0; c < 3; ++c) {
                wavy.at(x, y, c) = (n[c] + 1.0f) / 2.0f;
            }
        }
    }
    save_png(dir / "wavy.png", wavy, 16);
    for (const std::string mesh : {"plane", "sphere"}) {
        for (const bool y_down : {false, true}) {
            SceneDescription d = parity_view(mesh, "bricks", 25.0f);
            d.material.albedo = (dir / "bricks.exr").string();
            d.material.normal_map = (dir / "wavy.png").string();
            d.material.normal_map_y_down = y_down;
            Scene scene = build_scene(d);
            testing::attach_every_small_baked_data(scene);
            const glm::vec2 texels(128.0f);
            for (const Technique t : {Technique::bump, Technique::pom, Technique::cone}) {
                scene.description.technique = t;
                expect_parity(parity(render_cpu(scene), gpu().render(scene), texels),
                              mesh + "/" + technique_info(t).name + " --normal-map" +
                                  (y_down ? " --normal-map-y down" : ""));
            }
        }
    }
}

TEST(GpuParity, EveryHeightLodPolicy) {
    for (const std::string mesh : {"plane", "sphere"}) {
        SceneDescription d = parity_view(mesh, "spikes", 15.0f);
        d.min_layers = d.max_layers = 8;  // steps of ~3 texels: `step` reads level ~1.6
        Scene scene = build_scene(d);
        testing::attach_small_distance(scene);  // sphere-trace's
        const glm::vec2 texels(scene.texture.levels[0].width, scene.texture.levels[0].height);
        for (const TechniqueInfo& t : shader_techniques()) {
            if (t.height_search == HeightSearch::none) {
                continue;
            }
            scene.description.technique = t.id;
            std::vector<float> level0_u;
            for (const HeightLodInfo& h : all_height_lods()) {
                scene.description.height_lod = h.id;
                const Frame cpu = render_cpu(scene);
                const Frame g = gpu().render(scene);
                const Parity p = parity(cpu, g, texels);
                const std::string where = mesh + "/" + t.name + " --height-lod " + h.name;
                std::printf(
                    "%-40s coverage mismatch %.4f  uv within 0.05 texel %.4f  PSNR %.1f dB\n",
                    where.c_str(), p.coverage_mismatch, p.uv_within, p.psnr);
                expect_parity(p, where);
                if (h.id == HeightLod::level0) {
                    level0_u = cpu.u;
                } else {
                    EXPECT_NE(cpu.u, level0_u) << where << " draws the same frame as level0";
                }
            }
        }
    }
}

TEST(GpuProgram, CompileErrorsNameTheFileAndLine) {
    gpu();  // a current context
    const std::string pom = technique_defines(Technique::pom);
    const AssembledGlsl vertex = assemble_glsl(pom, {"glsl/render.vert"});
    // An unknown technique function: the fragment pipeline's call of it (declared by its
    // prototype there) fails to link, naming the function.
    try {
        const std::string unknown = technique_defines(Technique::pom, "trace_no_such_one");
        compile_program(assemble_glsl(unknown, {"glsl/render.vert"}),
                        assemble_glsl(unknown, {"glsl/render.frag"}));
        FAIL() << "a call of an undefined function compiled";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("trace_no_such_one"), std::string::npos) << e.what();
    }
    // A typo at the start of a shared file is reported at that file's line 1.
    AssembledGlsl broken = assemble_glsl(pom, {"glsl/render.frag"});
    const auto file = std::find_if(broken.files.begin(), broken.files.end(),
                                   [](const auto& f) { return f.second == "common/height.glsl"; });
    ASSERT_NE(file, broken.files.end());
    std::size_t at = 0;
    for (int line = 1; line < file->first; ++line) {
        at = broken.source.find('\n', at) + 1;
    }
    broken.source.insert(at, "this is not glsl; ");
    try {
        compile_program(vertex, broken);
        FAIL() << "a broken shared file compiled";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("common/height.glsl:1"), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace parallax
