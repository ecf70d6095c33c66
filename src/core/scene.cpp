#include "core/scene.hpp"

#include <cmath>
#include <fstream>
#include <optional>

#include "core/error.hpp"

namespace parallax {

using nlohmann::json;

json scene_to_json(const SceneDescription& s) {
    json material = {{"builtin", s.material.builtin},
                     {"builtin_size", s.material.builtin_size},
                     {"albedo", s.material.albedo},
                     {"height", s.material.height},
                     {"height_is_depth", s.material.height_is_depth}};
    json light = {{"type", s.light.kind == Light::Kind::point ? "point" : "directional"},
                  {"vector", {s.light.vector.x, s.light.vector.y, s.light.vector.z}},
                  {"color", {s.light.color.r, s.light.color.g, s.light.color.b}},
                  {"intensity", s.light.intensity}};
    return {{"material", material},
            {"mesh", s.mesh},
            {"mesh_segments", s.mesh_segments},
            {"uv_tiling", s.uv_tiling},
            {"camera",
             {{"yaw", s.camera.yaw_deg},
              {"pitch", s.camera.pitch_deg},
              {"distance", s.camera.distance},
              {"fov_y", s.camera.fov_y_deg},
              {"target", {s.camera.target.x, s.camera.target.y, s.camera.target.z}}}},
            {"light", light},
            {"technique", technique_info(s.technique).name},
            {"depth_scale", s.depth_scale},
            {"min_layers", s.min_layers},
            {"max_layers", s.max_layers},
            {"iterations", s.iterations},
            {"height_lod", height_lod_info(s.height_lod).name},
            {"shadows", s.shadows},
            {"size", {s.width, s.height}},
            {"shading",
             {{"ambient", s.shading.ambient},
              {"specular", s.shading.specular},
              {"shininess", s.shading.shininess}}}};
}

namespace {

// Reads json[key] into `out` when present; a value of the wrong type names the file and key.
template <class T>
void read(const json& j, const char* key, T& out, const std::string& where) {
    if (!j.contains(key)) {
        return;
    }
    try {
        out = j.at(key).get<T>();
    } catch (const json::exception&) {
        throw Error(where + ": key '" + key + "' has the wrong type (" + j.at(key).dump() + ")");
    }
}

void read_vec3(const json& j, const char* key, glm::vec3& out, const std::string& where) {
    if (j.contains(key)) {
        std::vector<float> v;
        read(j, key, v, where);
        if (v.size() != 3) {
            throw Error(where + ": key '" + key + "' must be an array of 3 numbers");
        }
        out = glm::vec3(v[0], v[1], v[2]);
    }
}

const json& object_at(const json& j, const char* key, const std::string& where) {
    if (!j.at(key).is_object()) {
        throw Error(where + ": key '" + key + "' must be an object");
    }
    return j.at(key);
}

}  // namespace

SceneDescription scene_from_json(const json& j, const SceneDescription& base,
                                 const std::string& source) {
    if (!j.is_object()) {
        throw Error(source + ": expected a JSON object describing a scene");
    }
    SceneDescription s = base;
    if (j.contains("material")) {
        const json& m = object_at(j, "material", source);
        const std::string where = source + " (material)";
        read(m, "builtin", s.material.builtin, where);
        read(m, "builtin_size", s.material.builtin_size, where);
        read(m, "albedo", s.material.albedo, where);
        read(m, "height", s.material.height, where);
        read(m, "height_is_depth", s.material.height_is_depth, where);
    }
    read(j, "mesh", s.mesh, source);
    read(j, "mesh_segments", s.mesh_segments, source);
    read(j, "uv_tiling", s.uv_tiling, source);
    if (j.contains("camera")) {
        const json& c = object_at(j, "camera", source);
        const std::string where = source + " (camera)";
        read(c, "yaw", s.camera.yaw_deg, where);
        read(c, "pitch", s.camera.pitch_deg, where);
        read(c, "distance", s.camera.distance, where);
        read(c, "fov_y", s.camera.fov_y_deg, where);
        read_vec3(c, "target", s.camera.target, where);
    }
    if (j.contains("light")) {
        const json& l = object_at(j, "light", source);
        const std::string where = source + " (light)";
        std::string type = s.light.kind == Light::Kind::point ? "point" : "directional";
        read(l, "type", type, where);
        if (type != "point" && type != "directional") {
            throw Error(where + ": 'type' must be \"directional\" or \"point\", not \"" + type +
                        "\"");
        }
        s.light.kind = type == "point" ? Light::Kind::point : Light::Kind::directional;
        read_vec3(l, "vector", s.light.vector, where);
        read_vec3(l, "color", s.light.color, where);
        read(l, "intensity", s.light.intensity, where);
    }
    if (j.contains("technique")) {
        std::string name;
        read(j, "technique", name, source);
        s.technique = technique_from_name(name);
    }
    read(j, "depth_scale", s.depth_scale, source);
    read(j, "min_layers", s.min_layers, source);
    read(j, "max_layers", s.max_layers, source);
    read(j, "iterations", s.iterations, source);
    if (j.contains("height_lod")) {
        std::string name;
        read(j, "height_lod", name, source);
        s.height_lod = height_lod_from_name(name, source + ": key 'height_lod'");
    }
    read(j, "shadows", s.shadows, source);
    if (j.contains("size")) {
        std::vector<int> size;
        read(j, "size", size, source);
        if (size.size() != 2) {
            throw Error(source + ": key 'size' must be [width, height]");
        }
        s.width = size[0];
        s.height = size[1];
    }
    if (j.contains("shading")) {
        const json& sh = object_at(j, "shading", source);
        const std::string where = source + " (shading)";
        read(sh, "ambient", s.shading.ambient, where);
        read(sh, "specular", s.shading.specular, where);
        read(sh, "shininess", s.shading.shininess, where);
    }
    return s;
}

SceneDescription load_scene_file(const std::filesystem::path& path, const SceneDescription& base) {
    std::ifstream in(path);
    if (!in) {
        throw Error("cannot open scene file '" + path.string() + "'");
    }
    json j;
    try {
        in >> j;
    } catch (const json::exception& e) {
        throw Error("scene file '" + path.string() + "' is not valid JSON (" + e.what() + ")");
    }
    // A frame's sidecar holds its scene under "scene": accept it too, to reproduce the frame.
    return scene_from_json(j.contains("scene") ? j.at("scene") : j, base,
                           "scene file '" + path.string() + "'");
}

namespace {

void check(bool ok, const std::string& message) {
    if (!ok) {
        throw Error(message);
    }
}

bool finite(float x) {
    return std::isfinite(x);
}

}  // namespace

void validate(const SceneDescription& s) {
    check(s.width >= 1 && s.height >= 1 && s.width <= 16384 && s.height <= 16384,
          "--size: width and height must be in [1, 16384], got " + std::to_string(s.width) + "x" +
              std::to_string(s.height));
    check(finite(s.depth_scale) && s.depth_scale >= 0.0f && s.depth_scale <= 10.0f,
          "--depth-scale: expected a number in [0, 10] (uv units), got " +
              std::to_string(s.depth_scale));
    check(s.min_layers >= 1 && s.min_layers <= shader::MAX_LAYERS,
          "--min-layers: expected an integer in [1, " + std::to_string(shader::MAX_LAYERS) +
              "], got " + std::to_string(s.min_layers));
    check(s.max_layers >= s.min_layers && s.max_layers <= shader::MAX_LAYERS,
          "--max-layers: expected an integer in [--min-layers, " +
              std::to_string(shader::MAX_LAYERS) + "], got " + std::to_string(s.max_layers));
    check(s.iterations >= 1 && s.iterations <= shader::MAX_SLOPE_ITERATIONS,
          "--iterations: expected an integer in [1, " +
              std::to_string(shader::MAX_SLOPE_ITERATIONS) + "], got " +
              std::to_string(s.iterations));
    check(finite(s.uv_tiling) && s.uv_tiling > 0.0f && s.uv_tiling <= 1000.0f,
          "--uv-tiling: expected a number in (0, 1000], got " + std::to_string(s.uv_tiling));
    check(s.material.builtin_size >= 8 && s.material.builtin_size <= 8192,
          "--material-size: expected an integer in [8, 8192], got " +
              std::to_string(s.material.builtin_size));
    check(finite(s.shading.ambient) && finite(s.shading.specular) && finite(s.shading.shininess) &&
              s.shading.ambient >= 0.0f && s.shading.specular >= 0.0f &&
              s.shading.shininess >= 1.0f,
          "shading: ambient and specular must be >= 0 and shininess >= 1");
    check(finite(s.light.intensity) && s.light.intensity >= 0.0f &&
              finite(s.light.vector.x + s.light.vector.y + s.light.vector.z),
          "--light: the light needs a finite vector and an intensity >= 0");
}

Scene build_scene(const SceneDescription& description) {
    validate(description);
    Scene scene;
    scene.description = description;
    const MaterialSource& m = description.material;
    if (m.albedo.empty()) {
        scene.material = builtin_material(m.builtin, m.builtin_size);
    } else {
        std::optional<std::filesystem::path> height;
        if (!m.height.empty()) {
            height = m.height;
        }
        scene.material = load_material(m.albedo, height, m.height_is_depth);
    }
    scene.texture =
        make_texture(scene.material.rgba, Wrap::repeat, Filter::linear, MipFilter::linear);
    MeshOptions options;
    options.segments = description.mesh_segments;
    scene.mesh = make_mesh(description.mesh, options);
    scene.uv_transform = glm::mat3(description.uv_tiling);
    scene.uv_transform[2][2] = 1.0f;
    return scene;
}

shader::TechniqueParams technique_params(const SceneDescription& s) {
    shader::TechniqueParams p;
    p.depth_scale = s.depth_scale;
    p.lod = 0.0f;
    p.height_lod = 0.0f;
    p.height_lod_policy = height_lod_info(s.height_lod).glsl_constant;
    p.min_layers = s.min_layers;
    p.max_layers = s.max_layers;
    p.iterations = s.iterations;
    return p;
}

}  // namespace parallax
