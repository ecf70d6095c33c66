// Every built-in shape exported as OBJ (core/mesh_export.hpp) and imported again
// (core/mesh_import.hpp): positions, normals and uvs come back exactly, and the estimated
// tangent frames, texel scales and curvatures draw the same picture as the analytic ones:
// pom on bricks at 30°, the imported shape's frame against the built-in's (not against truth).
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "core/mesh_export.hpp"
#include "core/mesh_import.hpp"
#include "cpu/cpu_renderer.hpp"
#include "eval/metrics.hpp"
#include "support/temp_dir.hpp"

namespace parallax {
namespace {

TEST(MeshRoundTrip, EveryShapeExportedAndImportedDrawsTheSamePicture) {
    const testing::TempDir dir;
    for (const std::string& name : mesh_names()) {
        const Mesh shape = make_mesh(name, {.segments = 32});
        const std::filesystem::path file = dir / (name + ".obj");
        std::ofstream(file) << mesh_to_obj(shape);
        const Mesh imported = import_mesh(file);
        // OBJ keeps only the vertices a face uses; the built-ins use every one they have.
        ASSERT_EQ(imported.triangles.size(), shape.triangles.size()) << name;
        for (std::size_t t = 0; t < shape.triangles.size(); ++t) {
            for (int k = 0; k < 3; ++k) {
                const Vertex& a = shape.vertices[shape.triangles[t][k]];
                const Vertex& b = imported.vertices[imported.triangles[t][k]];
                ASSERT_EQ(a.position, b.position) << name;
                ASSERT_EQ(a.uv, b.uv) << name;
                ASSERT_LE(glm::length(a.normal - b.normal), 1e-6f) << name;
            }
        }

        SceneDescription d;
        d.material.builtin = "bricks";
        d.material.builtin_size = 64;
        d.mesh = name;
        d.mesh_segments = 32;
        d.width = 160;
        d.height = 90;
        d.camera.pitch_deg = 30.0f;
        // The flat shell reads the tangent frame and texel scale; the curved one (silhouettes)
        // the curvature too.
        for (const int silhouettes : {0, 1}) {
            d.silhouettes = silhouettes;
            d.mesh = name;
            const Frame built_in = render_cpu(build_scene(d));
            d.mesh = file.string();
            const Frame from_file = render_cpu(build_scene(d));
            const FrameMetrics m = compare_frames(from_file, built_in, {64, 64});
            std::printf(
                "%-9s silhouettes=%d imported vs built-in: uv mean %.4f texels, p95 %.4f, "
                "coverage %.4f\n",
                name.c_str(), silhouettes, m.uv_mean, m.uv_p95, m.coverage_mismatch);
            // The estimates differ from the formulas by a chord's angle (tangents at seams) and
            // a one-ring fit (curvature, a few %): measured 0.003 texel at most on average.
            EXPECT_LE(m.uv_mean, 0.02) << name;
            EXPECT_LE(m.uv_p95, 0.05) << name;
            EXPECT_LE(m.coverage_mismatch, 0.002) << name;
        }
    }
}

}  // namespace
}  // namespace parallax
