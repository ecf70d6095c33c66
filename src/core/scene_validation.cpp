#include "core/scene_validation.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/mesh_parts.hpp"
#include "core/parse.hpp"
#include "core/scene.hpp"
#include "core/technique_parameters.hpp"

namespace parallax {

std::string SceneOrigin::name(const std::string& flag, const std::string& key) const {
    return file_keys.contains(key) ? file + ": key '" + key + "'" : flag;
}

std::uint64_t frame_memory_bytes(int width, int height) {
    return std::uint64_t(std::max(width, 0)) * std::uint64_t(std::max(height, 0)) *
           kFrameBytesPerPixel;
}

namespace {

std::optional<std::uint64_t> parse_u64(const std::string& text) {
    std::uint64_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
        return std::nullopt;
    }
    return value;
}

// cgroup v2's limit of this process's group ("max" or absent: none).
std::optional<std::uint64_t> cgroup_memory_limit() {
    std::ifstream in("/sys/fs/cgroup/memory.max");
    std::string text;
    return in >> text ? parse_u64(text) : std::nullopt;
}

std::string gigabytes(std::uint64_t bytes) {
    return fmt::format("{:.1f} GB", double(bytes) / 1e9);
}

}  // namespace

std::uint64_t frame_memory_budget() {
    if (const char* mb = std::getenv("PARALLAX_MEMORY_BUDGET_MB")) {
        const std::optional<std::uint64_t> value = parse_u64(mb);
        if (!value) {
            throw Error(fmt::format(
                "PARALLAX_MEMORY_BUDGET_MB: expected a whole number of MiB, got '{}'", mb));
        }
        return *value << 20;
    }
    std::uint64_t memory =
        std::uint64_t(sysconf(_SC_PHYS_PAGES)) * std::uint64_t(sysconf(_SC_PAGE_SIZE));
    if (const std::optional<std::uint64_t> limit = cgroup_memory_limit()) {
        memory = std::min(memory, *limit);
    }
    return memory / 2;
}

void check_frame_memory(int width, int height, std::uint64_t budget, const std::string& flag) {
    const std::uint64_t bytes = frame_memory_bytes(width, height);
    if (bytes > budget) {
        throw Error(fmt::format(
            "{}: {}x{} needs about {} ({} bytes per pixel), more than the {} this machine "
            "allows a frame (half its memory; PARALLAX_MEMORY_BUDGET_MB sets it)",
            flag, width, height, gigabytes(bytes), kFrameBytesPerPixel, gigabytes(budget)));
    }
}

namespace {

// One check with the names of its value: the flag and the scene-file key.
class Checker {
  public:
    explicit Checker(const SceneOrigin& origin) : origin_(origin) {}

    // `what` says what was expected, e.g. "distance in [0.1, 90] world units".
    void require(bool ok, const char* flag, const char* key, const std::string& what,
                 const std::string& got) const {
        if (!ok) {
            throw Error(origin_.name(flag, key) + ": expected " + what + ", got " + got);
        }
    }
    void in_range(float x, float lo, float hi, const char* flag, const char* key,
                  const std::string& what) const {
        require(std::isfinite(x) && x >= lo && x <= hi, flag, key,
                fmt::format("{} in [{}, {}]", what, lo, hi), fmt::format("{}", x));
    }
    void in_range(int x, int lo, int hi, const char* flag, const char* key,
                  const std::string& what) const {
        require(x >= lo && x <= hi, flag, key, fmt::format("{} in [{}, {}]", what, lo, hi),
                std::to_string(x));
    }
    std::string name(const char* flag, const char* key) const { return origin_.name(flag, key); }

  private:
    const SceneOrigin& origin_;
};

std::string vec3_text(glm::vec3 v) {
    return fmt::format("[{}, {}, {}]", v.x, v.y, v.z);
}

bool all_in(glm::vec3 v, float lo, float hi) {
    for (int i = 0; i < 3; ++i) {
        if (!(std::isfinite(v[i]) && v[i] >= lo && v[i] <= hi)) {
            return false;
        }
    }
    return true;
}

void check_image(const SceneDescription& s, const Checker& c) {
    c.require(
        s.width >= 1 && s.height >= 1 && s.width <= kMaxImageSide && s.height <= kMaxImageSide,
        "--size", "size", fmt::format("width and height in [1, {}]", kMaxImageSide),
        fmt::format("{}x{}", s.width, s.height));
    check_frame_memory(s.width, s.height, frame_memory_budget(), c.name("--size", "size"));
}

void check_material(const SceneDescription& s, const Checker& c) {
    const MaterialSource& m = s.material;
    c.in_range(m.builtin_size, 8, 8192, "--material-size", "material.builtin_size", "an integer");
    if (m.albedo.empty()) {
        c.require(is_builtin_material(m.builtin), "--material", "material.builtin",
                  "a built-in material or an albedo file", "'" + m.builtin + "'");
        // A height map is the A channel's replacement: without an albedo file it would be
        // silently ignored (a built-in material brings its own height).
        c.require(m.height.empty(), "--height-map", "material.height",
                  "no height map with a built-in material (it needs an albedo file)",
                  "'" + m.height + "'");
        c.require(m.normal_map.empty(), "--normal-map", "material.normal_map",
                  "no normal map with a built-in material (it needs an albedo file)",
                  "'" + m.normal_map + "'");
        // How a file's height data is read: a built-in material's heights are D already.
        const HeightReading files;
        c.require(m.reading.channel.empty(), "--height-channel", "material.height_channel",
                  "no height channel with a built-in material (it reads a file's)",
                  "'" + m.reading.channel + "'");
        c.require(m.reading.midlevel == files.midlevel, "--height-midlevel",
                  "material.height_midlevel",
                  "the default 1 with a built-in material (it remaps a file's heights)",
                  fmt::format("{}", m.reading.midlevel));
        c.require(m.reading.scale == files.scale, "--height-scale", "material.height_scale",
                  "the default 1 with a built-in material (it remaps a file's heights)",
                  fmt::format("{}", m.reading.scale));
    }
    c.require(!m.normal_map_y_down || !m.normal_map.empty(), "--normal-map-y",
              "material.normal_map_y", "a normal map to read (--normal-map FILE)", "down");
    c.in_range(m.reading.midlevel, -kMaxHeightMidlevel, kMaxHeightMidlevel, "--height-midlevel",
               "material.height_midlevel", "the value on the coarse surface");
    c.in_range(m.reading.scale, kMinHeightScale, kMaxHeightScale, "--height-scale",
               "material.height_scale", "a scale");
}

void check_camera(const OrbitCamera& camera, const Checker& c) {
    c.require(std::isfinite(camera.yaw_deg), "--camera", "camera.yaw", "a finite yaw in degrees",
              fmt::format("{}", camera.yaw_deg));
    c.in_range(camera.pitch_deg, -90.0f, 90.0f, "--camera", "camera.pitch", "pitch (degrees)");
    c.in_range(camera.distance, kMinCameraDistance, kMaxCameraDistance, "--camera",
               "camera.distance", "distance (world units)");
    c.in_range(camera.fov_y_deg, kMinFov, kMaxFov, "--fov", "camera.fov_y",
               "a field of view (degrees)");
    c.require(all_in(camera.target, -kMaxCoordinate, kMaxCoordinate), "camera.target",
              "camera.target",
              fmt::format("coordinates in [{0}, {1}]", -kMaxCoordinate, kMaxCoordinate),
              vec3_text(camera.target));
}

void check_light(const Light& light, const Checker& c) {
    c.require(all_in(light.vector, -kMaxCoordinate, kMaxCoordinate), "--light", "light.vector",
              fmt::format("coordinates in [{}, {}]", -kMaxCoordinate, kMaxCoordinate),
              vec3_text(light.vector));
    // The shaders normalize a direction: the zero vector would be inversesqrt(0).
    c.require(light.kind == Light::Kind::point || glm::length(light.vector) >= 1.0e-6f, "--light",
              "light.vector", "a nonzero direction", vec3_text(light.vector));
    c.require(all_in(light.color, 0.0f, kMaxLightColor), "--light", "light.color",
              fmt::format("linear RGB in [0, {}]", kMaxLightColor), vec3_text(light.color));
    c.in_range(light.intensity, 0.0f, kMaxLightIntensity, "--light", "light.intensity",
               "an intensity");
    c.in_range(light.angular_radius_deg, 0.0f, kMaxLightAngularRadius, "--light-radius",
               "light.angular_radius", "an angular radius (degrees)");
    c.require(light.kind == Light::Kind::directional || light.angular_radius_deg == 0.0f,
              "--light-radius", "light.angular_radius",
              "0 for a point light (only a directional light has a disk yet)",
              fmt::format("{}", light.angular_radius_deg));
}

// In table order, so a parameter's `at_least` is checked before the one that depends on it.
void check_technique(const SceneDescription& s, const Checker& c) {
    for (const TechniqueParameter& p : technique_parameters()) {
        const double min = p.at_least ? parameter_value(technique_parameter(p.at_least), s) : p.min;
        // In the member's own type, so the message prints the value as the user gave it.
        std::visit(
            [&](auto member) {
                using T = std::remove_cvref_t<decltype(s.*member)>;
                c.in_range(s.*member, T(min), T(p.max), p.flag, p.key, p.expected);
            },
            p.field.scene);
    }
}

void check_mesh_and_shading(const SceneDescription& s, const Checker& c) {
    try {
        parse_mesh_parts(s.mesh);
    } catch (const Error& e) {
        throw Error(c.name("--mesh", "mesh") + ": " + e.what());
    }
    c.in_range(s.mesh_segments, kMinSegments, kMaxSegments, "--segments", "mesh_segments",
               "an integer");
    c.in_range(s.uv_tiling.x, kMinUvTiling, kMaxUvTiling, "--uv-tiling", "uv_tiling", "u's repeat");
    c.in_range(s.uv_tiling.y, kMinUvTiling, kMaxUvTiling, "--uv-tiling", "uv_tiling", "v's repeat");
    c.in_range(s.shading.ambient, 0.0f, 10.0f, "shading.ambient", "shading.ambient",
               "an ambient factor");
    c.in_range(s.shading.specular, 0.0f, 10.0f, "shading.specular", "shading.specular",
               "a specular factor");
    c.in_range(s.shading.shininess, 1.0f, 10000.0f, "shading.shininess", "shading.shininess",
               "a Blinn-Phong exponent");
}

}  // namespace

void validate(const SceneDescription& s, const SceneOrigin& origin) {
    const Checker c(origin);
    check_image(s, c);
    check_material(s, c);
    check_mesh_and_shading(s, c);
    check_camera(s.camera, c);
    check_light(s.light, c);
    check_technique(s, c);
}

}  // namespace parallax
