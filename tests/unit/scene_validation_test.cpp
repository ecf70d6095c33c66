// validate() and the scene-file reader (core/scene_validation.hpp, core/scene.hpp): the ranges,
// the names in the errors, the checked integers, the memory estimate, and the sidecar's guard
// against `null`.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/frame_io.hpp"
#include "core/scene.hpp"
#include "support/temp_dir.hpp"

namespace parallax {
namespace {

using nlohmann::json;

// The message of validate's Error, or "" when the scene is valid.
std::string error_of(const SceneDescription& s, const SceneOrigin& origin = {}) {
    try {
        validate(s, origin);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

SceneDescription from_json(const std::string& text, SceneOrigin* origin = nullptr) {
    return scene_from_json(json::parse(text), SceneDescription{}, "scene file 's.json'", origin);
}

TEST(SceneValidation, DefaultsAreValid) {
    EXPECT_EQ(error_of(SceneDescription{}), "");
}

TEST(SceneValidation, CameraRanges) {
    const auto with = [](auto change) {
        SceneDescription s;
        change(s.camera);
        return error_of(s);
    };
    EXPECT_EQ(with([](OrbitCamera& c) { c.distance = kMinCameraDistance; }), "");
    EXPECT_EQ(with([](OrbitCamera& c) { c.distance = kMaxCameraDistance; }), "");
    EXPECT_EQ(with([](OrbitCamera& c) { c.pitch_deg = -90.0f; }), "");
    for (const float d : {0.0f, -1.0f, 1e30f, 1e-30f, std::numeric_limits<float>::infinity()}) {
        EXPECT_NE(with([&](OrbitCamera& c) { c.distance = d; }).find("--camera"), std::string::npos)
            << d;
    }
    for (const float f : {0.0f, 180.0f, -5.0f, std::nanf("")}) {
        EXPECT_NE(with([&](OrbitCamera& c) { c.fov_y_deg = f; }).find("--fov"), std::string::npos)
            << f;
    }
    EXPECT_NE(with([](OrbitCamera& c) { c.pitch_deg = 720.0f; }).find("[-90, 90]"),
              std::string::npos);
}

// A value read from the file is named by its key and the file; a flag that overrides it is not.
TEST(SceneValidation, ErrorsNameTheKeyReadFromTheFile) {
    SceneOrigin origin;
    const SceneDescription s = from_json(R"({"camera":{"distance":0}})", &origin);
    EXPECT_EQ(error_of(s, origin),
              "scene file 's.json': key 'camera.distance': expected distance (world units) in "
              "[0.1, 90], got 0");
    origin.file_keys.erase("camera.distance");
    EXPECT_EQ(error_of(s, origin).rfind("--camera: ", 0), 0u) << error_of(s, origin);
}

TEST(SceneValidation, JsonIntegersAreChecked) {
    EXPECT_EQ(from_json(R"({"min_layers":12})").min_layers, 12);
    EXPECT_EQ(from_json(R"({"min_layers":12.0})").min_layers, 12);  // integral: accepted
    EXPECT_EQ(from_json(R"({"min_layers":-2147483648})").min_layers, -2147483647 - 1);
    for (const char* bad :
         {R"({"min_layers":1e20})", R"({"min_layers":3000000000})", R"({"min_layers":-3000000000})",
          R"({"min_layers":320.5})", R"({"min_layers":"8"})", R"({"min_layers":true})",
          R"({"size":[1e20,16]})"}) {
        EXPECT_THROW(from_json(bad), Error) << bad;
    }
}

TEST(SceneValidation, JsonFloatsBeyondFloatRangeAreRefused) {
    EXPECT_THROW(from_json(R"({"uv_tiling":1e39})"), Error);
    EXPECT_THROW(from_json(R"({"camera":{"target":[0,1e300,0]}})"), Error);
}

TEST(SceneValidation, LightChecks) {
    SceneDescription s;
    s.light.vector = glm::vec3(0.0f);
    EXPECT_NE(error_of(s).find("nonzero direction"), std::string::npos);
    s.light.kind = Light::Kind::point;  // a point light at the origin is fine
    EXPECT_EQ(error_of(s), "");
    s.light.color = glm::vec3(-1.0f, 0.0f, 0.0f);
    EXPECT_NE(error_of(s).find("--light"), std::string::npos);
    s.light.color = glm::vec3(std::numeric_limits<float>::infinity());
    EXPECT_NE(error_of(s).find("--light"), std::string::npos);
    // A tiny directional vector in a file is normalized as --light dir: normalizes it.
    const SceneDescription tiny = from_json(R"({"light":{"vector":[1e-30,0,0]}})");
    EXPECT_FLOAT_EQ(tiny.light.vector.x, 1.0f);
    EXPECT_EQ(error_of(tiny), "");
}

TEST(SceneValidation, HeightWithoutAlbedoAndTiling) {
    SceneDescription s;
    s.material.height = "h.png";
    EXPECT_NE(error_of(s).find("--height-map"), std::string::npos);
    s = SceneDescription{};
    s.uv_tiling = glm::vec2(1e-30f);
    EXPECT_NE(error_of(s).find("--uv-tiling"), std::string::npos);
}

// gallery and bench render several techniques from one description: shadows only where the
// technique has a method (the CLI refuses shadows that none of them has).
TEST(SceneValidation, WithTechniqueKeepsShadowsOnlyWhereTheyHaveAMethod) {
    SceneDescription s;
    s.shadows = true;
    EXPECT_FALSE(with_technique(s, Technique::parallax).shadows);
    EXPECT_TRUE(with_technique(s, Technique::pom).shadows);
    EXPECT_TRUE(with_technique(s, Technique::truth).shadows);
    EXPECT_TRUE(with_technique(s, Technique::vdm).shadows);
}

TEST(SceneValidation, MemoryEstimate) {
    EXPECT_EQ(frame_memory_bytes(1000, 1000), 1000u * 1000u * kFrameBytesPerPixel);
    const std::uint64_t budget = 1u << 30;
    EXPECT_NO_THROW(check_frame_memory(1280, 720, budget, "--size"));
    try {
        check_frame_memory(16384, 16384, budget, "--size");
        ADD_FAILURE() << "16384x16384 fits in 1 GiB?";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_EQ(m.rfind("--size: 16384x16384 needs about 25.8 GB", 0), 0u) << m;
    }
    EXPECT_GT(frame_memory_budget(), 0u);
}

// The last guard: a frame whose matrices are not finite is never written as `null`.
TEST(SceneValidation, SidecarRefusesNonFiniteNumbers) {
    Scene scene;
    Frame frame;
    frame.projection[0][0] = std::numeric_limits<float>::infinity();
    testing::TempDir dir;
    const FrameOutputs names{"o.png", "o.exr", "o.json"};
    try {
        save_frame_sidecar(dir / "o.json", scene, frame, names);
        ADD_FAILURE() << "wrote a sidecar with an infinite number";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("camera.projection_matrix[0][0]"), std::string::npos)
            << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "o.json"));
}

}  // namespace
}  // namespace parallax
