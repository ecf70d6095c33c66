// Your own meshes (core/mesh_import.hpp, core/mesh_frames.hpp) against a sphere whose every value
// is known: positions, normals, the tangent along +u, the texel scale sqrt(|dP/du| |dP/dv|) =
// pi sqrt(2 sin(theta)) and both principal curvatures 1 (k = 1/r, convex positive). The OBJ with
// normals, the OBJ without (estimated: angle-weighted face normals), and the glTF with its own
// tangents under a node's scale and offset must all give them; a mirrored uv gives the sign -1;
// bad files are one-line errors naming the file.
#include <cmath>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/mesh.hpp"
#include "core/mesh_import.hpp"
#include "core/mesh_parts.hpp"
#include "support/mesh_files.hpp"
#include "support/temp_dir.hpp"

namespace parallax {
namespace {

constexpr double kPi = std::numbers::pi;

// Checks every vertex away from the poles (|y| < 0.9 before placing: the fans there bias the
// fits) against the sphere of `radius` at `centre`. Tolerances: normals given exactly to 1e-5,
// estimated from 48 x 24 faces to 0.01; the texel scale from flat triangles to 1 %; curvature
// from a one-ring fit to 3 % (the chords' sag).
void expect_sphere(const Mesh& mesh, float radius, glm::vec3 centre, float normal_tolerance,
                   const std::string& where) {
    int checked = 0;
    for (const Vertex& v : mesh.vertices) {
        const glm::vec3 p = (v.position - centre) / radius;
        ASSERT_NEAR(glm::length(p), 1.0f, 1e-5f) << where;
        ASSERT_TRUE(std::isfinite(v.k1) && std::isfinite(v.k2) && std::isfinite(v.uv_scale))
            << where;
        if (std::fabs(p.y) > 0.9f) {
            continue;
        }
        ++checked;
        EXPECT_LE(glm::length(v.normal - p), normal_tolerance) << where;
        const double phi = std::atan2(double(p.x), double(p.z));
        const glm::vec3 along_u(float(std::cos(phi)), 0.0f, float(-std::sin(phi)));
        // A seam's copies see their own side's faces only, as in MikkTSpace: their tangent is a
        // chord's, half a column (3.75°) off.
        const bool seam = v.uv.x == 0.0f || v.uv.x == 1.0f;
        EXPECT_GE(glm::dot(v.tangent, along_u), seam ? 0.997f : 0.999f) << where;
        EXPECT_EQ(v.bitangent_sign, 1.0f) << where;
        const double sin_theta = std::sqrt(1.0 - double(p.y) * p.y);
        EXPECT_NEAR(v.uv_scale / radius, kPi * std::sqrt(2.0 * sin_theta), 0.01 * 4.44) << where;
        EXPECT_NEAR(v.k1 * radius, 1.0f, 0.03f) << where;
        EXPECT_NEAR(v.k2 * radius, 1.0f, 0.03f) << where;
    }
    EXPECT_GT(checked, 500) << where;
}

TEST(MeshImport, AnObjSphereWithNormalsHasTheSpheresFrames) {
    const testing::TempDir dir;
    testing::write_obj_sphere(dir / "sphere.obj", 48, 24, true);
    const Mesh mesh = import_mesh(dir / "sphere.obj");
    // One corner of each pole row is in no triangle (the fans there), so OBJ has no vertex for it.
    EXPECT_EQ(mesh.vertices.size(), 49u * 25u - 2u);
    EXPECT_EQ(mesh.triangles.size(), testing::sphere_triangles(48, 24).size());
    expect_sphere(mesh, 1.0f, glm::vec3(0.0f), 1e-5f, "obj");
}

TEST(MeshImport, AnObjSphereWithoutNormalsGetsThemFromItsFaces) {
    const testing::TempDir dir;
    testing::write_obj_sphere(dir / "sphere.obj", 48, 24, false);
    expect_sphere(import_mesh(dir / "sphere.obj"), 1.0f, glm::vec3(0.0f), 0.01f, "obj, no vn");
}

TEST(MeshImport, AGltfSphereKeepsItsTangentsThroughItsNodesTransform) {
    const testing::TempDir dir;
    const glm::vec3 offset(0.0f, 1.0f, -0.5f);
    testing::write_gltf_sphere(dir / "sphere.gltf", 48, 24, 0.5f, offset);
    const Mesh mesh = import_mesh(dir / "sphere.gltf");
    EXPECT_EQ(mesh.vertices.size(), 49u * 25u);
    expect_sphere(mesh, 0.5f, offset, 1e-5f, "gltf");
    // glTF's texcoord (u, 1 - v) comes back as (u, v): v = 0 at the south pole.
    for (const Vertex& v : mesh.vertices) {
        EXPECT_NEAR(v.uv.y, std::acos(-(v.position.y - offset.y) / 0.5f) / float(kPi), 1e-4f);
    }
}

TEST(MeshImport, ABinaryGlbReadsAsItsGltf) {
    const testing::TempDir dir;
    testing::write_glb_sphere(dir / "sphere.glb", 48, 24);
    expect_sphere(import_mesh(dir / "sphere.glb"), 1.0f, glm::vec3(0.0f), 1e-5f, "glb");
}

TEST(MeshImport, AMirroredUvGivesTheBitangentSignMinusOne) {
    const testing::TempDir dir;
    // A unit square in the xy-plane facing +z, v running down -y: B = -(N x T).
    std::ofstream(dir / "quad.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                       "vt 0 0\nvt 1 0\nvt 1 -1\nvt 0 -1\n"
                                       "f 1/1 2/2 3/3 4/4\n";
    const Mesh mesh = import_mesh(dir / "quad.obj");
    ASSERT_EQ(mesh.triangles.size(), 2u);  // the quad, triangulated
    for (const Vertex& v : mesh.vertices) {
        EXPECT_LE(glm::length(v.normal - glm::vec3(0, 0, 1)), 1e-6f);
        EXPECT_LE(glm::length(v.tangent - glm::vec3(1, 0, 0)), 1e-6f);
        EXPECT_EQ(v.bitangent_sign, -1.0f);
        EXPECT_NEAR(v.uv_scale, 1.0f, 1e-6f);
        EXPECT_EQ(v.k1, 0.0f);
        EXPECT_EQ(v.k2, 0.0f);
    }
}

TEST(MeshImport, AFileIsAShapeOfAMeshName) {
    const testing::TempDir dir;
    testing::write_obj_sphere(dir / "ball.obj", 16, 8, true);
    const std::string name = "plane+" + (dir / "ball.obj").string() + "@0:0.5:0:0.25";
    const Mesh mesh = make_mesh(name);
    EXPECT_EQ(mesh.name, name);
    int ball = 0;
    for (const Vertex& v : mesh.vertices) {
        if (v.part == 1) {
            ++ball;
            EXPECT_NEAR(glm::length(v.position - glm::vec3(0.0f, 0.5f, 0.0f)), 0.25f, 1e-5f);
        }
    }
    EXPECT_EQ(ball, 17 * 9 - 2);
}

TEST(MeshImport, BadFilesAreOneLineErrorsNamingTheFile) {
    const testing::TempDir dir;
    std::ofstream(dir / "no_uv.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    std::ofstream(dir / "empty.obj") << "# nothing\n";
    std::ofstream(dir / "broken.gltf") << "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [";
    std::ofstream(dir / "lines.obj") << "v 0 0 0\nv 1 0 0\nvt 0 0\nl 1 2\n";
    std::ofstream(dir / "far.obj") << "v 0 0 0\nv 1e6 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n";
    const std::pair<std::string, std::string> cases[] = {
        {"no_uv.obj", "a face has no texture coordinates (vt): a displacement needs uv"},
        {"empty.obj", "has no triangles"},
        {"lines.obj", "has no triangles"},
        {"far.obj", "a vertex lies beyond 10000 world units"},
        {"broken.gltf", ""},
        {"absent.glb", "no such file"},
    };
    for (const auto& [file, part] : cases) {
        const std::filesystem::path path = dir / file;
        try {
            import_mesh(path);
            ADD_FAILURE() << "no error for " << file;
        } catch (const Error& e) {
            const std::string m = e.what();
            EXPECT_EQ(m.rfind("mesh file '" + path.string() + "': ", 0), 0u) << m;
            EXPECT_NE(m.find(part), std::string::npos) << m;
            EXPECT_EQ(m.find('\n'), std::string::npos) << m;
        }
    }
    // A mesh name checks that its files are there before anything is built.
    try {
        parse_mesh_parts("plane+" + (dir / "absent.obj").string());
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no such mesh file"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace parallax
