// The displaced shell of a closed mesh is closed (issue 9, "closed shells at creases"): at the
// cube's edges and corners, the cylinder's rims and the sphere's poles the faces' displaced
// edges part, and walls must close the gap (src/truth/crease_walls.hpp). A closed surface is
// crossed an even number of times by any ray that starts and ends outside it; a ray through
// an open seam crosses it an odd number of times. The rays aim at points on the base mesh's
// edges, where the seams are.
#include <cmath>
#include <limits>
#include <random>

#include <embree3/rtcore.h>
#include <gtest/gtest.h>

#include "support/mesh_files.hpp"
#include "support/temp_dir.hpp"
#include "truth/truth_renderer.hpp"
#include "truth/truth_scene_impl.hpp"

namespace parallax {
namespace {

// How many times the micro-mesh is crossed along the whole line from `origin` along
// `direction` (unit), counting each hit once by restarting one float beyond it (a larger step
// skips the second of two crossings that close together: a grazing ray through a cobble's
// flank, or a wall meeting its face).
int crossings(RTCScene scene, glm::vec3 origin, glm::vec3 direction) {
    int count = 0;
    float tnear = 0.0f;
    for (int guard = 0; guard < 64; ++guard) {
        RTCRayHit ray = make_ray_hit(origin, direction, tnear);
        if (!intersect(scene, ray)) {
            return count;
        }
        ++count;
        tnear = std::nextafter(ray.ray.tfar, std::numeric_limits<float>::infinity());
    }
    return -1;  // more than 64 crossings: not a ray through a small closed mesh
}

// Fraction of rays aimed at the base mesh's edges that cross the displaced shell an odd
// number of times.
double open_fraction(const std::string& mesh, int rays) {
    SceneDescription d;
    d.mesh = mesh;
    d.material.builtin = "cobbles";
    d.material.builtin_size = 64;
    d.depth_scale = 0.1f;  // a deep shell: wide seams if open
    const Scene scene = build_scene(d);
    const TruthScene truth(scene);
    const MicroMesh& m = truth.impl().mesh;
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::normal_distribution<float> normal;
    int odd = 0;
    for (int k = 0; k < rays; ++k) {
        const glm::uvec3& t = m.base_triangles[std::size_t(random() % m.base_triangles.size())];
        const int e = int(random() % 3);
        const glm::vec3 a = m.base_vertices[t[e]].world_position;
        const glm::vec3 b = m.base_vertices[t[(e + 1) % 3]].world_position;
        const glm::vec3 target = a + (b - a) * unit(random);
        const glm::vec3 direction =
            glm::normalize(glm::vec3(normal(random), normal(random), normal(random)));
        const int n = crossings(truth.impl().bvh.scene(), target - direction * 10.0f, direction);
        odd += n < 0 || n % 2 == 1 ? 1 : 0;
    }
    return double(odd) / double(rays);
}

// Zero is exact for a watertight surface (measured: 0 of 4000 rays on each mesh); 1e-3 allows a
// ray through a shared vertex or edge to be counted twice or not at all (Embree's robust mode
// makes that rare). Without the walls: 32 % of the rays on the cube, 24 % on the cylinder and
// 1.2 % on the sphere (its poles) are odd.
TEST(TruthClosed, CreasesAndPolesAreClosed) {
    for (const char* mesh : {"cube", "cylinder", "sphere", "torus"}) {
        EXPECT_LE(open_fraction(mesh, 4000), 1e-3) << mesh;
    }
}

// Imported meshes (core/mesh_import.hpp) are closed too: an OBJ sphere whose uv wraps only half
// around (u from 0 to 0.5), so at its seam the two sides read different heights and their
// displaced edges part (a crease wall closes them), and the glTF sphere under a node's scale.
TEST(TruthClosed, ImportedMeshesAreClosed) {
    const testing::TempDir dir;
    testing::write_obj_sphere(dir / "half.obj", 32, 16, true, 0.5f);
    testing::write_gltf_sphere(dir / "sphere.gltf", 32, 16, 0.8f);
    for (const std::string file : {"half.obj", "sphere.gltf"}) {
        EXPECT_LE(open_fraction((dir / file).string(), 4000), 1e-3) << file;
    }
    // The half-wrapped seam really parts: walls close it (a sphere whose uv wraps whole has
    // walls only at its poles' fans).
    const auto walls = [&](const std::string& file) {
        SceneDescription d;
        d.mesh = (dir / file).string();
        d.material.builtin = "cobbles";
        d.material.builtin_size = 64;
        d.depth_scale = 0.1f;
        return TruthScene(build_scene(d)).impl().mesh.wall_owners.size();
    };
    testing::write_obj_sphere(dir / "whole.obj", 32, 16, true, 1.0f);
    EXPECT_GT(walls("half.obj"), walls("whole.obj") + 100) << "no seam walls";
}

}  // namespace
}  // namespace parallax
