#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <string_view>

#include "core/camera.hpp"
#include "core/error.hpp"

namespace parallax {
namespace {

// The text as messages quote it. Built by append: g++ 12 warns falsely (-Wrestrict) on
// "'" + std::string(...).
std::string quoted(std::string_view text) {
    std::string q = "'";
    q.append(text).append("'");
    return q;
}

// Positions are computed from float sines and cosines of degrees: 1e-5 relative is rounding.
constexpr float kTol = 1e-5f;

void expect_near(glm::vec3 a, glm::vec3 b, float tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

glm::vec3 transform(const glm::mat4& m, glm::vec3 p) {
    return glm::vec3(m * glm::vec4(p, 1.0f));
}

OrbitCamera camera(float yaw, float pitch, float distance) {
    OrbitCamera c;
    c.yaw_deg = yaw;
    c.pitch_deg = pitch;
    c.distance = distance;
    return c;
}

TEST(OrbitCamera, EyeForKnownAngles) {
    expect_near(camera(0, 0, 3).eye(), {0, 0, 3}, kTol);   // yaw 0: on +z
    expect_near(camera(90, 0, 3).eye(), {3, 0, 0}, kTol);  // counter-clockwise from above
    expect_near(camera(180, 0, 3).eye(), {0, 0, -3}, kTol);
    expect_near(camera(0, 90, 2).eye(), {0, 2, 0}, kTol);  // straight above
    expect_near(camera(0, -90, 2).eye(), {0, -2, 0}, kTol);
    const float s = std::sqrt(0.5f);
    expect_near(camera(0, 45, 2).eye(), {0, 2 * s, 2 * s}, kTol);
    OrbitCamera moved = camera(90, 0, 1);
    moved.target = {1, 2, 3};
    expect_near(moved.eye(), {2, 2, 3}, kTol);
}

TEST(OrbitCamera, ViewPutsTargetAheadAtDistance) {
    for (const float pitch : {-90.0f, -45.0f, 0.0f, 0.5f, 35.0f, 89.9f, 90.0f}) {
        for (const float yaw : {0.0f, 30.0f, 135.0f, -200.0f}) {
            OrbitCamera c = camera(yaw, pitch, 3.2f);
            c.target = {0.5f, -1.0f, 2.0f};
            const glm::mat4 view = c.view();
            expect_near(transform(view, c.target), {0, 0, -3.2f}, 1e-5f * 4.0f);
            expect_near(transform(view, c.eye()), {0, 0, 0}, 1e-5f * 4.0f);
            for (int col = 0; col < 4; ++col) {
                for (int row = 0; row < 4; ++row) {
                    ASSERT_TRUE(std::isfinite(view[col][row])) << yaw << " " << pitch;
                }
            }
        }
    }
}

// Below the pole, world +y appears upwards on screen (positive eye-space y).
TEST(OrbitCamera, WorldUpIsScreenUp) {
    const glm::mat4 view = OrbitCamera{}.view();
    const glm::vec3 up = glm::vec3(view * glm::vec4(0, 1, 0, 0));
    EXPECT_GT(up.y, 0.0f);
    EXPECT_NEAR(up.x, 0.0f, kTol);  // no roll
}

// Looking straight down must be the limit of looking almost straight down: the picture does not
// flip or spin at the pole (1e-3: the view rotates by 0.01 degree = 1.7e-4 rad between the two).
TEST(OrbitCamera, PoleIsTheLimitOfNearbyPitches) {
    for (const float pole : {90.0f, -90.0f}) {
        const glm::mat4 at = camera(30, pole, 3).view();
        const glm::mat4 near = camera(30, pole - std::copysign(0.01f, pole), 3).view();
        for (int col = 0; col < 3; ++col) {
            for (int row = 0; row < 3; ++row) {
                EXPECT_NEAR(at[col][row], near[col][row], 1e-3f);
            }
        }
    }
}

TEST(OrbitCamera, ProjectionMapsNearAndFarToMinusOneAndOne) {
    OrbitCamera c;
    const glm::mat4 p = c.projection(16.0f / 9.0f);
    const auto ndc_z = [&](float eye_z) {
        const glm::vec4 clip = p * glm::vec4(0, 0, eye_z, 1);
        return clip.z / clip.w;
    };
    EXPECT_NEAR(ndc_z(-c.near_plane), -1.0f, 1e-5f);
    EXPECT_NEAR(ndc_z(-c.far_plane), 1.0f, 1e-5f);
    // The top of the field of view at depth 1 lands on NDC y = 1.
    const float top = std::tan(glm::radians(c.fov_y_deg) / 2.0f);
    const glm::vec4 clip = p * glm::vec4(0, top, -1, 1);
    EXPECT_NEAR(clip.y / clip.w, 1.0f, 1e-5f);
}

TEST(ParseOrbitCamera, Accepts) {
    const OrbitCamera c = parse_orbit_camera("30,35,3.2");
    EXPECT_EQ(c.yaw_deg, 30.0f);
    EXPECT_EQ(c.pitch_deg, 35.0f);
    EXPECT_EQ(c.distance, 3.2f);
    EXPECT_EQ(c.fov_y_deg, OrbitCamera{}.fov_y_deg);
    EXPECT_EQ(parse_orbit_camera("-45,-90,0.5").pitch_deg, -90.0f);
    EXPECT_EQ(parse_orbit_camera("400,90,1e1").distance, 10.0f);
}

TEST(ParseOrbitCamera, RejectsWithFlagAndForm) {
    for (const char* bad :
         {"30,35", "30,35,3,4", "a,b,c", "30,abc,3", "30,35,-1", "30,35,0", "nan,0,1", "0,inf,1",
          "30,90.5,3", "30,-91,3", "", "30,35,3.2x", "30,,3", " 30,35,3"}) {
        try {
            parse_orbit_camera(bad);
            FAIL() << "accepted '" << bad << "'";
        } catch (const Error& e) {
            const std::string message = e.what();
            EXPECT_EQ(message.rfind("--camera: ", 0), 0u) << message;
            EXPECT_NE(message.find("yaw,pitch,distance"), std::string::npos) << message;
            EXPECT_NE(message.find(quoted(bad)), std::string::npos) << message;
        }
    }
}

}  // namespace
}  // namespace parallax
