// The whole renderer under stress: every built-in material x mesh x technique, at view
// elevations from straight down to 0.5 degrees above the surface, with depth scale 0 and a
// large one, and the curved shell (--silhouettes 1) for the techniques that read it. No AOV may
// hold NaN or Inf, colours stay finite, and fetches stay within the bound the shared loop limits
// imply.
#include <cmath>

#include <gtest/gtest.h>

#include "core/procedural_materials.hpp"
#include "core/scene.hpp"
#include "core/technique_parameters.hpp"
#include "cpu/cpu_renderer.hpp"
#include "support/small_baked_data.hpp"

namespace parallax {
namespace {

bool all_finite(const std::vector<float>& values) {
    return std::all_of(values.begin(), values.end(), [](float x) { return std::isfinite(x); });
}

// Two shapes whose displaced surfaces meet: the pixel depth offset's scenes.
constexpr const char* kSunkSphere = "plane+sphere@0:0:0:0.5";
constexpr const char* kCrossedCubes = "cube+cube@0.5:0.5:0.5:0.8";

TEST(RobustnessSweep, EveryMaterialMeshTechniqueAndGrazingView) {
    // The most any technique may fetch per pixel: pom/steep take MAX_LAYERS + 1;
    // parallax-slope 1 + 5 per iteration; maxmip's walk reads at most MAX_MAXMIP_STEPS nodes,
    // cone's trace MAX_CONE_STEPS cones and as many cells, relaxed-cone's as many and one
    // halving of at most MAX_RELAXED_HALVINGS reads.
    const int bound = std::max(shader::MAX_LAYERS + 1, 1 + 5 * shader::MAX_SLOPE_ITERATIONS);
    const TechniqueParameter& silhouettes = technique_parameter("silhouettes");
    int frames = 0;
    int expected_frames = 0;
    for (const std::string& material : builtin_material_names()) {
        std::vector<std::string> meshes = mesh_names();
        meshes.insert(meshes.end(), {kSunkSphere, kCrossedCubes});
        for (const std::string& mesh : meshes) {
            SceneDescription d;
            d.material.builtin = material;
            d.material.builtin_size = 64;
            d.mesh = mesh;
            d.mesh_segments = 16;
            d.width = 40;
            d.height = 24;
            d.min_layers = 4;
            d.max_layers = shader::MAX_LAYERS;
            d.iterations = shader::MAX_SLOPE_ITERATIONS;
            Scene scene = build_scene(d);
            // The tables are for depth 0.05 at every depth here: wrong pictures from vdm at the
            // other depths, but what this test checks (finite, bounded) must hold for any table.
            testing::attach_every_small_baked_data(scene);
            for (const TechniqueInfo& t : shader_techniques()) {
                const int shells = reads(silhouettes, t.id) ? 2 : 1;
                expected_frames += shells * 5 * 3;
                for (int shell = 0; shell < shells; ++shell) {
                    for (const float pitch : {90.0f, 30.0f, 5.0f, 0.5f, -0.5f}) {
                        for (const float depth : {0.0f, 0.05f, 2.0f}) {
                            scene.description.technique = t.id;
                            scene.description.silhouettes = shell;
                            scene.description.camera.pitch_deg = pitch;
                            scene.description.depth_scale = depth;
                            const Frame f = render_cpu(scene);
                            const std::string where = material + "/" + mesh + "/" + t.name +
                                                      " pitch " + std::to_string(pitch) +
                                                      " depth " + std::to_string(depth) +
                                                      " silhouettes " + std::to_string(shell);
                            ASSERT_TRUE(all_finite(f.color.samples)) << where;
                            ASSERT_TRUE(all_finite(f.u) && all_finite(f.v)) << where;
                            ASSERT_TRUE(all_finite(f.depth) && all_finite(f.mask)) << where;
                            ASSERT_TRUE(all_finite(f.fetches)) << where;
                            const int fragment_bound =
                                t.id == Technique::maxmip ? shader::MAX_MAXMIP_STEPS
                                : t.id == Technique::cone ? 2 * shader::MAX_CONE_STEPS
                                : t.id == Technique::relaxed_cone
                                    ? 2 * shader::MAX_CONE_STEPS + shader::MAX_RELAXED_HALVINGS
                                    : bound;
                            // A pixel's fetches include every fragment it shaded: behind a
                            // curved shell's miss, or (pixel depth offset) in front of the
                            // nearest seen point, the renderer runs the fragment behind. Only
                            // front faces are shaded, and a line enters the torus at most
                            // twice, the two-shape meshes twice, the other meshes once.
                            const int layers =
                                mesh == "torus" || mesh.find('+') != mesh.npos ? 2 : 1;
                            ASSERT_LE(f.stats.max_fetches, layers * fragment_bound) << where;
                            ++frames;
                        }
                    }
                }
            }
        }
    }
    // materials x (meshes + the two two-shape ones) x (techniques + the curved shell's 8 readers:
    // the searches from steep to relaxed-cone) x pitches x depths.
    EXPECT_EQ(frames, expected_frames);
    EXPECT_EQ(expected_frames, int(builtin_material_names().size() * (mesh_names().size() + 2) *
                                   (shader_techniques().size() + 8)) *
                                   5 * 3);
}

}  // namespace
}  // namespace parallax
