// Several shapes in one mesh (core/mesh_parts.hpp): the name's grammar, its errors, and the
// placed shapes' exact frames — a uniform scale S moves vertices and divides curvature by S, so
// the shape operator per uv unit (curvature times uv_scale) is what the unscaled shape has.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/mesh.hpp"
#include "core/mesh_parts.hpp"

namespace parallax {
namespace {

TEST(MeshParts, ANameIsShapesJoinedByPlusEachOptionallyPlaced) {
    const std::vector<MeshPart> parts = parse_mesh_parts("plane+sphere@0:0.25:-1:0.5+cube@1:2:3");
    ASSERT_EQ(parts.size(), 3u);
    EXPECT_EQ(parts[0].shape, "plane");
    EXPECT_EQ(parts[0].offset, glm::vec3(0.0f));
    EXPECT_EQ(parts[0].scale, 1.0f);
    EXPECT_EQ(parts[1].shape, "sphere");
    EXPECT_EQ(parts[1].offset, glm::vec3(0.0f, 0.25f, -1.0f));
    EXPECT_EQ(parts[1].scale, 0.5f);
    EXPECT_EQ(parts[2].offset, glm::vec3(1.0f, 2.0f, 3.0f));
    EXPECT_EQ(parts[2].scale, 1.0f);
}

TEST(MeshParts, EveryFaultIsAnErrorNamingTheMeshAndThePart) {
    const std::pair<std::string, std::string> cases[] = {
        {"plane+", "unknown shape ''"},
        {"plane+teapot", "unknown shape 'teapot'"},
        {"sphere@1:2", "expected X:Y:Z or X:Y:Z:SCALE"},
        {"sphere@1:2:3:4:5", "expected X:Y:Z or X:Y:Z:SCALE"},
        {"sphere@0,0,0", "expected X:Y:Z or X:Y:Z:SCALE"},  // commas separate compare's list
        {"sphere@0:nan:0", "expected X:Y:Z or X:Y:Z:SCALE"},
        {"sphere@0:0:x", "expected X:Y:Z or X:Y:Z:SCALE"},
        {"sphere@0:0:0:0", "expected a scale in [0.01, 100]"},
        {"sphere@0:0:0:-1", "expected a scale in [0.01, 100]"},
        {"sphere@0:1000:0", "beyond 100 world units"},
        {"plane+plane+plane+plane+plane+plane+plane+plane+plane", "9 shapes; at most 8"},
    };
    for (const auto& [name, part] : cases) {
        try {
            parse_mesh_parts(name);
            ADD_FAILURE() << "no error for '" << name << "'";
        } catch (const Error& e) {
            const std::string m = e.what();
            EXPECT_EQ(m.rfind("mesh '" + name + "': ", 0), 0u) << m;
            EXPECT_NE(m.find(part), std::string::npos) << m;
        }
    }
}

TEST(MeshParts, PlacedShapesKeepExactFramesAndAreMarkedByPart) {
    const Mesh plane = make_mesh("plane");
    const Mesh sphere = make_mesh("sphere", {.segments = 16});
    const Mesh both = make_mesh("plane+sphere@0.5:0.25:0:0.5", {.segments = 16});
    EXPECT_EQ(both.name, "plane+sphere@0.5:0.25:0:0.5");
    ASSERT_EQ(both.vertices.size(), plane.vertices.size() + sphere.vertices.size());
    ASSERT_EQ(both.triangles.size(), plane.triangles.size() + sphere.triangles.size());
    for (std::size_t i = 0; i < plane.vertices.size(); ++i) {
        EXPECT_EQ(both.vertices[i].part, 0);
        EXPECT_EQ(both.vertices[i].position, plane.vertices[i].position);
    }
    const glm::vec3 centre(0.5f, 0.25f, 0.0f);
    for (std::size_t i = 0; i < sphere.vertices.size(); ++i) {
        const Vertex& v = both.vertices[plane.vertices.size() + i];
        const Vertex& unscaled = sphere.vertices[i];
        EXPECT_EQ(v.part, 1);
        EXPECT_NEAR(glm::length(v.position - centre), 0.5f, 1e-6f);  // radius 1 scaled by 0.5
        EXPECT_EQ(v.normal, unscaled.normal);
        EXPECT_EQ(v.uv, unscaled.uv);
        EXPECT_NEAR(v.k1, 2.0f * unscaled.k1, 1e-5f);
        EXPECT_NEAR(v.uv_scale, 0.5f * unscaled.uv_scale, 1e-6f);
        // Curvature times length per uv unit does not change with scale.
        const glm::vec3 d = tangent_shape_operator(v) - tangent_shape_operator(unscaled);
        EXPECT_LE(glm::length(d), 1e-5f) << i;
    }
    // The second part's triangles index its own vertices.
    for (std::size_t t = plane.triangles.size(); t < both.triangles.size(); ++t) {
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(both.vertices[both.triangles[t][k]].part, 1);
        }
    }
}

TEST(MeshParts, OneShapeIsTheShapeItself) {
    for (const std::string& name : mesh_names()) {
        const Mesh mesh = make_mesh(name, {.segments = 8});
        for (const Vertex& v : mesh.vertices) {
            EXPECT_EQ(v.part, 0) << name;
        }
    }
}

}  // namespace
}  // namespace parallax
