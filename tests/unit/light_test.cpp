#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "core/error.hpp"
#include "core/light.hpp"
#include "core/scene.hpp"

namespace parallax {
namespace {

// The text as messages quote it. Built by append: g++ 12 warns falsely (-Wrestrict) on
// "'" + std::string(...).
std::string quoted(std::string_view text) {
    std::string q = "'";
    q.append(text).append("'");
    return q;
}

constexpr float kTol = 1e-6f;  // float rounding of a normalization

void expect_near(glm::vec3 a, glm::vec3 b, float tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Light, DefaultIsAUnitDirectionFromUpperFrontLeft) {
    const Light light;
    EXPECT_EQ(light.kind, Light::Kind::directional);
    EXPECT_NEAR(glm::length(light.vector), 1.0f, kTol);
    EXPECT_LT(light.vector.x, 0.0f);
    EXPECT_GT(light.vector.y, 0.0f);
    EXPECT_GT(light.vector.z, 0.0f);
}

TEST(Light, DirectionalIsTheSameEverywhere) {
    Light light;
    light.vector = {0, 1, 0};
    light.color = {1, 0.5f, 0.25f};
    light.intensity = 2.0f;
    for (const glm::vec3& p : {glm::vec3(0), glm::vec3(5, -3, 2)}) {
        expect_near(direction_to_light(light, p), {0, 1, 0}, kTol);
        expect_near(radiance_at(light, p), {2, 1, 0.5f}, kTol);
    }
}

TEST(Light, PointFallsOffWithInverseSquare) {
    Light light;
    light.kind = Light::Kind::point;
    light.vector = {0, 2, 0};
    light.intensity = 8.0f;
    expect_near(direction_to_light(light, {0, 0, 0}), {0, 1, 0}, kTol);
    expect_near(direction_to_light(light, {3, 2, 0}), {-1, 0, 0}, kTol);
    expect_near(radiance_at(light, {0, 0, 0}), glm::vec3(8.0f / 4.0f), kTol);
    expect_near(radiance_at(light, {0, 6, 0}), glm::vec3(8.0f / 16.0f), kTol);
}

// At the light's own position both results stay finite (MIN_LIGHT_DISTANCE).
TEST(Light, PointAtTheLightStaysFinite) {
    Light light;
    light.kind = Light::Kind::point;
    light.vector = {1, 1, 1};
    const glm::vec3 d = direction_to_light(light, light.vector);
    EXPECT_NEAR(glm::length(d), 1.0f, kTol);
    EXPECT_TRUE(std::isfinite(radiance_at(light, light.vector).x));
}

TEST(ParseLight, Directional) {
    const Light light = parse_light("dir:0,2,0");
    EXPECT_EQ(light.kind, Light::Kind::directional);
    expect_near(light.vector, {0, 1, 0}, kTol);
    EXPECT_EQ(light.intensity, 1.0f);
    EXPECT_EQ(parse_light("dir:1,1,0,3.5").intensity, 3.5f);
    // Tiny components are still a direction.
    expect_near(parse_light("dir:0,0,1e-30").vector, {0, 0, 1}, kTol);
}

TEST(ParseLight, Point) {
    const Light light = parse_light("point:1,2,3");
    EXPECT_EQ(light.kind, Light::Kind::point);
    EXPECT_EQ(light.vector, glm::vec3(1, 2, 3));
    EXPECT_EQ(parse_light("point:1,2,3,5").intensity, 5.0f);
    EXPECT_EQ(parse_light("point:0,0,0,0").intensity, 0.0f);  // a light can be off
}

TEST(ParseLight, RejectsWithFlag) {
    for (const char* bad :
         {"dir:0,0,0", "dir:1,2", "dir:1,2,3,4,5", "dir:1,2,3,-1", "spot:1,2,3", "1,2,3",
          "dir:", "point:a,b,c", "point:1,2,nan", "dir:1,2,3x", "DIR:1,2,3", "", "dir:1,,3"}) {
        try {
            parse_light(bad);
            FAIL() << "accepted '" << bad << "'";
        } catch (const Error& e) {
            const std::string message = e.what();
            EXPECT_EQ(message.rfind("--light: ", 0), 0u) << message;
            EXPECT_NE(message.find(quoted(bad)), std::string::npos) << message;
        }
    }
}

// A disk light's angular radius (docs/truth.md, "Area light") travels with the scene: its JSON,
// a frame's sidecar, carries it back exactly; a light without the key is a point direction.
TEST(Light, TheDisksAngularRadiusRoundTripsThroughTheSceneJson) {
    SceneDescription s;
    s.light.angular_radius_deg = 2.5f;
    const SceneDescription back = scene_from_json(scene_to_json(s), SceneDescription{}, "test");
    EXPECT_EQ(back.light.angular_radius_deg, 2.5f);
    const SceneDescription plain = scene_from_json(
        nlohmann::json::parse(R"({"light":{"vector":[0,1,0]}})"), SceneDescription{}, "test");
    EXPECT_EQ(plain.light.angular_radius_deg, 0.0f);
}

}  // namespace
}  // namespace parallax
