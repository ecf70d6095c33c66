// The built-in meshes against their analytic definitions (docs/meshes.md). Frame tests compare
// the stored per-vertex values with what the triangles themselves imply (finite differences of
// position and normal over uv and over edges), so a wrong sign, swapped axis or broken seam shows
// up without restating the formulas the mesh code uses.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/mesh.hpp"

namespace parallax {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

struct Corners {
    glm::vec3 p[3];
    glm::vec2 uv[3];
    const Vertex* v[3];
};

Corners corners(const Mesh& mesh, const glm::uvec3& t) {
    Corners c;
    for (int k = 0; k < 3; ++k) {
        c.v[k] = &mesh.vertices[t[k]];
        c.p[k] = c.v[k]->position;
        c.uv[k] = c.v[k]->uv;
    }
    return c;
}

// dP/du and dP/dv of the triangle's own linear map from uv to position.
void triangle_derivatives(const Corners& c, glm::vec3& dpdu, glm::vec3& dpdv) {
    const glm::vec3 e1 = c.p[1] - c.p[0];
    const glm::vec3 e2 = c.p[2] - c.p[0];
    const glm::vec2 d1 = c.uv[1] - c.uv[0];
    const glm::vec2 d2 = c.uv[2] - c.uv[0];
    const float det = d1.x * d2.y - d2.x * d1.y;
    dpdu = (e1 * d2.y - e2 * d1.y) / det;
    dpdv = (e2 * d1.x - e1 * d2.x) / det;
}

glm::vec3 face_normal(const Corners& c) {
    return glm::cross(c.p[1] - c.p[0], c.p[2] - c.p[0]);
}

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

double signed_volume(const Mesh& mesh) {
    double volume = 0.0;
    for (const glm::uvec3& t : mesh.triangles) {
        const Corners c = corners(mesh, t);
        volume += glm::dot(c.p[0], glm::cross(c.p[1], c.p[2])) / 6.0;
    }
    return volume;
}

// Normal curvature along tangent direction d predicted from a vertex's principal frame (Euler).
float euler_curvature(const Vertex& v, glm::vec3 d) {
    const glm::vec3 in_plane = glm::normalize(d - v.normal * glm::dot(v.normal, d));
    const float c = glm::dot(in_plane, v.principal_dir1);
    return v.k1 * c * c + v.k2 * (1.0f - c * c);
}

class EveryMesh : public ::testing::TestWithParam<std::string> {
  protected:
    Mesh mesh = make_mesh(GetParam());
};

TEST_P(EveryMesh, HasItsNameAndValidIndices) {
    EXPECT_EQ(mesh.name, GetParam());
    ASSERT_FALSE(mesh.triangles.empty());
    for (const glm::uvec3& t : mesh.triangles) {
        for (int k = 0; k < 3; ++k) {
            ASSERT_LT(t[k], mesh.vertices.size());
        }
    }
}

TEST_P(EveryMesh, NoNonFiniteValues) {
    for (const Vertex& v : mesh.vertices) {
        ASSERT_TRUE(finite(v.position) && finite(v.normal) && finite(v.tangent) &&
                    finite(v.principal_dir1) && finite(glm::vec3(v.uv, v.uv_scale)) &&
                    finite(glm::vec3(v.k1, v.k2, v.bitangent_sign)));
    }
}

// Fits the one default orbit camera: every shape lies about within the unit sphere (the farthest
// points are the plane's corners at sqrt(2) and the cube's at 1.21).
TEST_P(EveryMesh, FitsRoughlyInTheUnitSphere) {
    for (const Vertex& v : mesh.vertices) {
        EXPECT_LE(glm::length(v.position), 1.415f);
    }
}

// 1e-5: the frames are built in double and normalized in float, so only float rounding remains.
TEST_P(EveryMesh, FramesAreUnitAndOrthogonal) {
    for (const Vertex& v : mesh.vertices) {
        EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::length(v.tangent), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(v.tangent, v.normal), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::length(v.principal_dir1), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(v.principal_dir1, v.normal), 0.0f, 1e-5f);
        EXPECT_EQ(std::fabs(v.bitangent_sign), 1.0f);
    }
}

// The triangle's dP/du is a chord's direction; the vertex tangent is the exact surface tangent.
// They differ by at most about one segment's turning angle (360/64 degrees by default), so 0.9
// (26 degrees) passes any correct mesh while a flipped or swapped axis (dot <= 0) fails.
TEST_P(EveryMesh, TangentFollowsDPDuAcrossEachTriangle) {
    for (const glm::uvec3& t : mesh.triangles) {
        const Corners c = corners(mesh, t);
        glm::vec3 dpdu, dpdv;
        triangle_derivatives(c, dpdu, dpdv);
        for (const Vertex* v : c.v) {
            ASSERT_GT(glm::dot(v->tangent, glm::normalize(dpdu)), 0.9f)
                << "triangle " << t.x << " " << t.y << " " << t.z;
        }
    }
}

// Same bound and reason as for the tangent: B rebuilt as a renderer does (sign * N x T) must
// point along the triangle's dP/dv; a wrong sign gives dot near -1.
TEST_P(EveryMesh, BitangentFollowsDPDvAcrossEachTriangle) {
    for (const glm::uvec3& t : mesh.triangles) {
        const Corners c = corners(mesh, t);
        glm::vec3 dpdu, dpdv;
        triangle_derivatives(c, dpdu, dpdv);
        for (const Vertex* v : c.v) {
            const glm::vec3 b = v->bitangent_sign * glm::cross(v->normal, v->tangent);
            ASSERT_GT(glm::dot(b, glm::normalize(dpdv)), 0.9f)
                << "triangle " << t.x << " " << t.y << " " << t.z;
        }
    }
}

// Counter-clockwise seen from outside: the winding's normal agrees with every vertex normal.
TEST_P(EveryMesh, TrianglesAreCounterClockwiseFromOutside) {
    for (const glm::uvec3& t : mesh.triangles) {
        const Corners c = corners(mesh, t);
        const glm::vec3 n = face_normal(c);
        ASSERT_GT(glm::length(n), 0.0f) << "degenerate triangle";
        for (const Vertex* v : c.v) {
            ASSERT_GT(glm::dot(glm::normalize(n), v->normal), 0.0f)
                << "triangle " << t.x << " " << t.y << " " << t.z;
        }
    }
}

// The triangle's own scale sqrt(|dP/du| |dP/dv|) is one value, the true one varies across it:
// it must lie between the vertices' values, widened by 5% (chord vs arc and the nonlinearity of
// the scale within one segment). On flat faces that is a plain 5% comparison.
TEST_P(EveryMesh, UvScaleMatchesFiniteDifference) {
    for (const glm::uvec3& t : mesh.triangles) {
        const Corners c = corners(mesh, t);
        glm::vec3 dpdu, dpdv;
        triangle_derivatives(c, dpdu, dpdv);
        const float measured = std::sqrt(glm::length(dpdu) * glm::length(dpdv));
        const float lo = std::min({c.v[0]->uv_scale, c.v[1]->uv_scale, c.v[2]->uv_scale});
        const float hi = std::max({c.v[0]->uv_scale, c.v[1]->uv_scale, c.v[2]->uv_scale});
        ASSERT_GE(measured, 0.95f * lo) << "triangle " << t.x << " " << t.y << " " << t.z;
        ASSERT_LE(measured, 1.05f * hi) << "triangle " << t.x << " " << t.y << " " << t.z;
    }
}

// Independent check of the curvature fields and their sign: along an edge a -> b the normal
// curvature is about dot(n_b - n_a, p_b - p_a) / |p_b - p_a|^2 (exactly 1/r on a sphere with
// outward normals, i.e. convex positive), and Euler's formula predicts it from each end's k1, k2
// and principal_dir1. Tolerance 3% of the largest |k| (0.1 on the torus): the estimate averages
// the curvature over one edge, and on the default torus the curvature along u changes by up to
// 0.04 across one; a wrong sign or swapped direction is off by 1/r or more.
TEST_P(EveryMesh, CurvatureMatchesNormalChangeAlongEdges) {
    float largest = 0.0f;
    for (const Vertex& v : mesh.vertices) {
        largest = std::max({largest, std::fabs(v.k1), std::fabs(v.k2)});
    }
    for (const glm::uvec3& t : mesh.triangles) {
        for (int k = 0; k < 3; ++k) {
            const Vertex& a = mesh.vertices[t[k]];
            const Vertex& b = mesh.vertices[t[(k + 1) % 3]];
            const glm::vec3 d = b.position - a.position;
            const float measured = glm::dot(b.normal - a.normal, d) / glm::dot(d, d);
            const float predicted = 0.5f * (euler_curvature(a, d) + euler_curvature(b, -d));
            ASSERT_NEAR(measured, predicted, 1e-4f + 0.03f * largest)
                << "edge " << t[k] << " -> " << t[(k + 1) % 3];
        }
    }
}

// The same structural guarantees hold at the coarsest tessellation allowed.
TEST_P(EveryMesh, CoarsestTessellationIsStillWellFormed) {
    const Mesh coarse = make_mesh(GetParam(), {.segments = kMinSegments});
    for (const glm::uvec3& t : coarse.triangles) {
        const Corners c = corners(coarse, t);
        const glm::vec3 n = face_normal(c);
        ASSERT_GT(glm::length(n), 0.0f);
        for (const Vertex* v : c.v) {
            ASSERT_TRUE(finite(v->tangent) && finite(v->normal));
            ASSERT_GT(glm::dot(n, v->normal), 0.0f);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Meshes, EveryMesh, ::testing::ValuesIn(mesh_names()),
                         [](const auto& param_info) { return param_info.param; });

TEST(MeshNames, AreTheFiveShapes) {
    EXPECT_EQ(mesh_names(),
              (std::vector<std::string>{"plane", "cube", "sphere", "cylinder", "torus"}));
}

TEST(MakeMesh, UnknownNameListsTheValidOnes) {
    try {
        make_mesh("teapot");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("teapot"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("plane, cube, sphere, cylinder, torus"),
                  std::string::npos)
            << e.what();
    }
}

TEST(MakeMesh, SegmentsOutOfRangeNameTheFlag) {
    for (const int segments : {-1, 0, 2, 4097}) {
        try {
            make_mesh("sphere", {.segments = segments});
            FAIL() << "no error for " << segments;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("--segments"), std::string::npos) << e.what();
        }
    }
    EXPECT_NO_THROW(make_mesh("torus", {.segments = 3}));
}

// Closed meshes are watertight: with vertices identified by position (the seam and pole copies
// and a cube's face corners are bit-identical, not merely close), every edge is shared by
// exactly two triangles, once in each direction, as for a consistently oriented closed surface.
TEST(MeshTopology, ClosedMeshesAreWatertight) {
    using Point = std::array<float, 3>;
    const auto key = [](glm::vec3 p) { return Point{p.x, p.y, p.z}; };
    for (const char* name : {"cube", "sphere", "cylinder", "torus"}) {
        const Mesh mesh = make_mesh(name);
        std::map<std::pair<Point, Point>, int> directed;
        for (const glm::uvec3& t : mesh.triangles) {
            for (int k = 0; k < 3; ++k) {
                ++directed[{key(mesh.vertices[t[k]].position),
                            key(mesh.vertices[t[(k + 1) % 3]].position)}];
            }
        }
        for (const auto& [edge, count] : directed) {
            ASSERT_EQ(count, 1) << name << ": edge used twice in one direction";
            ASSERT_EQ(directed.count({edge.second, edge.first}), 1u) << name << ": open edge";
        }
    }
}

// Closed meshes: the signed volume (positive because outward = counter-clockwise) against the
// analytic solid. A mesh with vertices on the surface is inscribed and loses about
// (2 pi / n)^2 / 6 of its volume per curved direction with n segments (polygon vs circle area).
TEST(MeshVolume, CubeIsExact) {
    EXPECT_NEAR(signed_volume(make_mesh("cube")), 1.4 * 1.4 * 1.4, 1e-5);
}

TEST(MeshVolume, SphereWithinTessellationError) {
    // 64 around, 32 pole to pole: about 0.16% + 0.16%; 1% allowed.
    EXPECT_NEAR(signed_volume(make_mesh("sphere")) / (4.0 / 3.0 * kPi), 1.0, 0.01);
}

TEST(MeshVolume, CylinderWithinTessellationError) {
    // 64 around: 0.16%; 0.5% allowed.
    EXPECT_NEAR(signed_volume(make_mesh("cylinder")) / (kPi * 0.49 * 1.6), 1.0, 0.005);
}

TEST(MeshVolume, TorusWithinTessellationError) {
    // 64 around, 20 around the tube: 0.16% + 1.6%; 3% allowed.
    EXPECT_NEAR(signed_volume(make_mesh("torus")) / (2.0 * kPi * kPi * 0.7 * 0.09), 1.0, 0.03);
}

TEST(MeshVolume, ConvergesWithSegments) {
    // 4x the segments leaves 1/16 of the error: the torus's 1.8% becomes about 0.12%.
    EXPECT_NEAR(
        signed_volume(make_mesh("torus", {.segments = 256})) / (2.0 * kPi * kPi * 0.7 * 0.09), 1.0,
        0.003);
}

// Analytic curvature and scale values at sampled vertices; 1e-5 relative is float rounding.
TEST(MeshCurvature, FlatShapesHaveNone) {
    for (const char* name : {"plane", "cube"}) {
        for (const Vertex& v : make_mesh(name).vertices) {
            EXPECT_EQ(v.k1, 0.0f);
            EXPECT_EQ(v.k2, 0.0f);
        }
    }
}

TEST(MeshCurvature, SphereIsOneOverRadiusEverywhere) {
    for (const Vertex& v : make_mesh("sphere").vertices) {
        EXPECT_NEAR(v.k1, 1.0f, 1e-5f);
        EXPECT_NEAR(v.k2, 1.0f, 1e-5f);
    }
}

TEST(MeshCurvature, CylinderSideBendsAroundOnly) {
    int side = 0;
    for (const Vertex& v : make_mesh("cylinder").vertices) {
        if (std::fabs(v.normal.y) > 0.5f) {  // caps: flat
            EXPECT_EQ(v.k1, 0.0f);
            EXPECT_EQ(v.k2, 0.0f);
            continue;
        }
        ++side;
        EXPECT_NEAR(v.k1, 1.0f / 0.7f, 1e-5f);
        EXPECT_NEAR(v.k2, 0.0f, 1e-6f);
        // k1's direction is around the axis (horizontal), k2's along it.
        EXPECT_NEAR(v.principal_dir1.y, 0.0f, 1e-6f);
        EXPECT_NEAR(std::fabs(glm::cross(v.normal, v.principal_dir1).y), 1.0f, 1e-5f);
    }
    EXPECT_GT(side, 0);
}

TEST(MeshCurvature, TorusIsConvexOutsideAndASaddleInside) {
    const float big_r = 0.7f;
    const float r = 0.3f;
    int outer = 0;
    int inner = 0;
    for (const Vertex& v : make_mesh("torus").vertices) {
        const float from_axis = glm::length(glm::vec2(v.position.x, v.position.z));
        EXPECT_NEAR(v.k2, 1.0f / r, 1e-4f);  // around the tube
        if (std::fabs(v.position.y) > 1e-6f) {
            continue;
        }
        if (from_axis > big_r) {
            ++outer;
            EXPECT_NEAR(v.k1, 1.0f / (big_r + r), 1e-5f);
        } else {
            ++inner;
            EXPECT_NEAR(v.k1, -1.0f / (big_r - r), 1e-5f);
        }
    }
    EXPECT_GT(outer, 0);
    EXPECT_GT(inner, 0);
}

TEST(MeshUvScale, AnalyticValuesAtSampledVertices) {
    for (const Vertex& v : make_mesh("plane").vertices) {
        EXPECT_NEAR(v.uv_scale, 1.0f, 1e-6f);
    }
    for (const Vertex& v : make_mesh("cube").vertices) {
        EXPECT_NEAR(v.uv_scale, 1.4f, 1e-6f);
    }
    for (const Vertex& v : make_mesh("sphere").vertices) {
        if (std::fabs(v.position.y) < 1e-6f) {  // equator: pi / 3 both ways
            EXPECT_NEAR(v.uv_scale, kPi / 3.0f, 1e-5f);
        }
    }
    for (const Vertex& v : make_mesh("cylinder").vertices) {  // square texels, 4 around
        EXPECT_NEAR(v.uv_scale, 2.0f * kPi * 0.7f / 4.0f, 1e-5f);
    }
    for (const Vertex& v : make_mesh("torus").vertices) {
        if (std::fabs(v.position.y) < 1e-6f && glm::length(v.position) > 0.7f) {
            EXPECT_NEAR(v.uv_scale, std::sqrt(2.0f * kPi / 6.0f * kPi * 0.3f), 1e-5f);
        }
    }
}

TEST(MeshLayout, PlaneHasUAlongXAndVAlongMinusZ) {
    const Mesh plane = make_mesh("plane");
    for (const Vertex& v : plane.vertices) {
        EXPECT_EQ(v.normal, glm::vec3(0, 1, 0));
        EXPECT_EQ(v.tangent, glm::vec3(1, 0, 0));
        EXPECT_EQ(v.bitangent_sign * glm::cross(v.normal, v.tangent), glm::vec3(0, 0, -1));
        // Two repeats across: u = x + 1, v = 1 - z.
        EXPECT_NEAR(v.uv.x, v.position.x + 1.0f, 1e-6f);
        EXPECT_NEAR(v.uv.y, 1.0f - v.position.z, 1e-6f);
        EXPECT_EQ(v.position.y, 0.0f);
    }
}

TEST(MeshLayout, SphereUvRangeAndPoleTangents) {
    float u_max = 0.0f;
    float v_max = 0.0f;
    for (const Vertex& v : make_mesh("sphere").vertices) {
        EXPECT_GE(v.uv.x, 0.0f);
        EXPECT_GE(v.uv.y, 0.0f);
        u_max = std::max(u_max, v.uv.x);
        v_max = std::max(v_max, v.uv.y);
        if (std::fabs(v.normal.y) == 1.0f) {  // a pole: T is horizontal, the limit of dP/du
            EXPECT_NEAR(v.tangent.y, 0.0f, 1e-6f);
            EXPECT_EQ(v.uv.y, v.normal.y > 0.0f ? 3.0f : 0.0f);
        }
    }
    EXPECT_EQ(u_max, 6.0f);
    EXPECT_EQ(v_max, 3.0f);
}

TEST(MeshLayout, CubeFacesEachHaveTheirOwnUnitUvSquare) {
    const Mesh cube = make_mesh("cube");
    ASSERT_EQ(cube.vertices.size(), 24u);
    ASSERT_EQ(cube.triangles.size(), 12u);
    for (const Vertex& v : cube.vertices) {
        EXPECT_TRUE(v.uv.x == 0.0f || v.uv.x == 1.0f);
        EXPECT_TRUE(v.uv.y == 0.0f || v.uv.y == 1.0f);
        // The face's normal is the axis on which the vertex sits at +-0.7.
        EXPECT_NEAR(glm::dot(v.position, v.normal), 0.7f, 1e-6f);
    }
}

}  // namespace
}  // namespace parallax
