// TruthScene's construction: the micro-mesh's resolution and triangle count, its watertightness
// (shared edges produce bit-identical vertices), the displacement formula, the checks on its
// options, and the fingerprint that keeps a truth from being rendered against another surface.
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "truth/truth_scene_impl.hpp"
#include "truth/truth_scenes.hpp"

namespace parallax {
namespace {

using testing::constant_height_scene;

SceneDescription small(const std::string& mesh) {
    SceneDescription d;
    d.mesh = mesh;
    d.width = 48;
    d.height = 32;
    return d;
}

using Position = std::array<float, 3>;

Position position(const MicroMesh& m, std::uint32_t vertex) {
    return {m.positions[3 * vertex], m.positions[3 * vertex + 1], m.positions[3 * vertex + 2]};
}

// Every base triangle's patch of micro-triangles has a boundary: the micro-edges only one of
// its micro-triangles uses. Returns how many patches have each boundary micro-edge, by its two
// end positions (zero-length ones, where rows meet on a base edge, left out).
std::map<std::pair<Position, Position>, int> patch_boundaries(const MicroMesh& m) {
    std::map<std::pair<Position, Position>, int> patches;
    for (std::size_t t = 0; t + 1 < m.first_triangle.size(); ++t) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
        for (std::int64_t k = m.first_triangle[t]; k < m.first_triangle[t + 1]; ++k) {
            for (int e = 0; e < 3; ++e) {
                const std::uint32_t a = m.indices[3 * k + e];
                const std::uint32_t b = m.indices[3 * k + (e + 1) % 3];
                ++uses[std::minmax(a, b)];
            }
        }
        for (const auto& [edge, count] : uses) {
            const Position a = position(m, edge.first);
            const Position b = position(m, edge.second);
            if (count == 1 && a != b) {
                ++patches[std::minmax(a, b)];
            }
        }
    }
    return patches;
}

// The plane's uv edges span 2 uv units = 128 texels of a 64 texture: 128 segments per base
// edge at one vertex per texel, 256 at two. All three edges of each triangle need the same, so
// the tessellation is the regular barycentric grid: n^2 micro-triangles per base triangle.
TEST(TruthScene, ResolutionFollowsTheTexelsUnderEachEdge) {
    EXPECT_EQ(edge_segments({0.0f, 0.0f}, {2.0f, 0.0f}, {64, 64}, 1.0f), 128);  // exact
    EXPECT_EQ(edge_segments({2.0f, 2.0f}, {0.0f, 0.0f}, {64, 64}, 2.0f), 256);
    EXPECT_EQ(edge_segments({0.0f, 0.0f}, {0.001f, 0.0f}, {64, 64}, 1.0f), 1);  // at least 1
    // Off the grid: from texel coordinate 0.3 to 10.7 the points are the grid values between,
    // 0.5, 1, ..., 10.5 at two per texel (21), so 22 segments where an even spacing needed 21.
    EXPECT_EQ(edge_segments({0.3f / 64, 0.0f}, {10.7f / 64, 0.1f / 64}, {64, 64}, 2.0f), 22);
    const Scene scene = constant_height_scene(small("plane"), 1.0f);
    const TruthScene one(scene, TruthOptions{1.0f});
    EXPECT_EQ(one.triangle_count(), 2 * 128 * 128);  // exact: integers
    const TruthScene two(scene);                     // the default density
    EXPECT_EQ(TruthOptions{}.vertices_per_texel, 2.0f);
    EXPECT_EQ(two.triangle_count(), 2 * 256 * 256);
    EXPECT_GT(two.build_seconds(), 0.0);
    // At least the buffers: 12 bytes per vertex and per triangle.
    EXPECT_GT(two.memory_bytes(), 12 * 2 * two.triangle_count());
}

// The cylinder's side triangles are 4 texels wide and 94 tall at 64 texels: 94 rows across
// the 4-texel edge, each of at most 4 segments, so at most 94 x 8 micro-triangles each where a
// square grid would take 94^2 = 8836; its caps' fan triangles (4-texel rims, 41-texel spokes)
// likewise. With a square grid the whole mesh took 2.3M micro-triangles.
TEST(TruthScene, LongThinTrianglesGetRowsNotSquareGrids) {
    SceneDescription d = small("cylinder");
    d.material.builtin_size = 64;
    const TruthScene truth(build_scene(d), TruthOptions{1.0f});
    // 256 base triangles of at most 94 strips of at most 8 triangles each (measured 82384,
    // and 256 crease-wall triangles along the two rims).
    EXPECT_LT(truth.triangle_count(), 256 * 94 * 8);
    // At least one triangle per strip on the 128 side triangles.
    EXPECT_GT(truth.triangle_count(), 128 * 94);
}

// Shared base edges are cut into the same points, computed from one canonical endpoint, so
// the two patches along an edge have the same boundary micro-edges, bit for bit. On the plane
// the diagonal's 32 segments (16-texel material: 2 uv units = 32 texels) are shared by both
// patches and the outer 4 x 32 by one; on the closed torus (uv seams in both directions,
// where the copies of an edge differ by a whole uv period) every one by exactly two.
TEST(TruthScene, SharedEdgesGiveBitIdenticalVertices) {
    const auto bumpy = [](glm::vec2 uv) {
        return 0.5f + 0.4f * std::sin(40.0f * uv.x) * std::cos(33.0f * uv.y);
    };
    const Scene plane = testing::height_field_scene(small("plane"), 16, bumpy);
    const TruthScene plane_truth(plane, TruthOptions{1.0f});
    int shared = 0;
    int single = 0;
    for (const auto& [edge, patches] : patch_boundaries(plane_truth.impl().mesh)) {
        shared += patches == 2;
        single += patches == 1;
    }
    EXPECT_EQ(shared, 32);  // exact counts
    EXPECT_EQ(single, 4 * 32);

    SceneDescription d = small("torus");
    d.mesh_segments = 16;
    const Scene torus = testing::height_field_scene(d, 16, bumpy);
    const TruthScene torus_truth(torus);
    const auto boundaries = patch_boundaries(torus_truth.impl().mesh);
    EXPECT_GT(boundaries.size(), 1000u);
    for (const auto& [edge, patches] : boundaries) {
        ASSERT_EQ(patches, 2);  // exact: one patch on either side
    }
}

// Each micro-vertex lies (1 - D) * depth_scale * uv_scale below the coarse surface along the
// normal: on the sphere (unit radius, uv_scale (pi / 3) sqrt(cos latitude)) at radius
// 1 - (1 - D) s uv_scale, up to the chord's sag between base vertices.
TEST(TruthScene, MicroVerticesAreDisplacedAlongTheNormal) {
    SceneDescription d = small("sphere");
    d.depth_scale = 0.1f;
    const float c = 0.25f;
    const Scene scene = constant_height_scene(d, c);
    const TruthScene truth(scene);
    const MicroMesh& m = truth.impl().mesh;
    double worst = 0.0;
    for (std::int64_t k = 0; k < m.vertex_count(); ++k) {
        const glm::dvec3 p(m.positions[3 * k], m.positions[3 * k + 1], m.positions[3 * k + 2]);
        const double r = glm::length(p);
        if (std::fabs(p.y) > 0.9) {
            continue;  // near the poles interpolated and analytic uv_scale part (sqrt cos)
        }
        const double cos_latitude = std::sqrt(std::max(0.0, 1.0 - p.y * p.y / (r * r)));
        const double uv_scale = M_PI / 3.0 * std::sqrt(cos_latitude);
        worst = std::max(worst, std::fabs(r - (1.0 - (1.0 - c) * d.depth_scale * uv_scale)));
    }
    // 3e-3 world units (measured 2.36e-3): the sag of the 64-segment sphere's flat triangles below
    // the sphere, at most 1 - cos(pi sqrt(2) / 64) = 2.4e-3 mid-diagonal, which interpolated
    // positions keep; against the shell depth of up to 0.079 it leaves the displacement checked.
    EXPECT_LT(worst, 3e-3);
}

TEST(TruthScene, RejectsBadDensities) {
    const Scene scene = constant_height_scene(small("plane"), 1.0f);
    EXPECT_THROW(TruthScene(scene, TruthOptions{0.5f}), Error);
    EXPECT_THROW(TruthScene(scene, TruthOptions{std::nanf("")}), Error);
    // 100 vertices per texel: 12800 segments per edge, 3.3e8 triangles: refused before anything
    // is allocated.
    try {
        TruthScene(scene, TruthOptions{100.0f});
        FAIL() << "expected parallax::Error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("327680000 triangles"), std::string::npos) << e.what();
    }
}

// The fingerprint covers the surface and nothing else: camera, light, image size and
// technique may change; material, depth scale and uv tiling may not.
TEST(TruthScene, RenderRejectsAnotherSurface) {
    const SceneDescription d = small("plane");
    const Scene scene = constant_height_scene(d, 0.5f);
    const TruthScene truth(scene);

    Scene view = scene;
    view.description.camera.yaw_deg = 120.0f;
    view.description.width = 40;
    view.description.technique = Technique::steep;
    view.description.light = parse_light("point:0,2,0");
    const Frame f = render_truth(view, truth);
    EXPECT_GT(f.stats.covered_pixels, 100);  // rendered: about half of the 1280 pixels

    const auto message = [&](const Scene& other) {
        try {
            render_truth(other, truth);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const Scene other_material = constant_height_scene(d, 0.25f);
    EXPECT_NE(message(other_material).find("material hash"), std::string::npos)
        << message(other_material);
    Scene deeper = scene;
    deeper.description.depth_scale = 0.1f;
    EXPECT_NE(message(deeper).find("depth scale 0.05 (truth) vs 0.1"), std::string::npos)
        << message(deeper);
    Scene tiled = scene;
    tiled.description.uv_tiling = glm::vec2(2.0f);
    tiled.uv_transform = glm::mat3(2.0f);
    tiled.uv_transform[2][2] = 1.0f;
    EXPECT_NE(message(tiled).find("uv transform"), std::string::npos) << message(tiled);
}

}  // namespace
}  // namespace parallax
