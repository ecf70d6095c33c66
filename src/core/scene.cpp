#include "core/scene.hpp"

#include <climits>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <optional>

#include "core/error.hpp"
#include "core/technique_parameters.hpp"

namespace parallax {

using nlohmann::json;

const char* shadow_method_name(ShadowMethod m) {
    return m == ShadowMethod::horizon ? "horizon" : "own";
}

ShadowMethod shadow_method_from_name(const std::string& name, const std::string& where) {
    for (const ShadowMethod m : {ShadowMethod::own, ShadowMethod::horizon}) {
        if (name == shadow_method_name(m)) {
            return m;
        }
    }
    throw Error(where + ": expected own or horizon, got '" + name + "'");
}

json material_file_json(const MaterialSource& m) {
    return {{"albedo", m.albedo},
            {"height", m.height},
            {"height_is_depth", m.reading.is_depth},
            {"height_channel", m.reading.channel},
            {"height_midlevel", m.reading.midlevel},
            {"height_scale", m.reading.scale},
            {"normal_map", m.normal_map},
            {"normal_map_y", m.normal_map_y_down ? "down" : "up"}};
}

bool normal_map_y_from_name(const std::string& name, const std::string& where) {
    if (name != "up" && name != "down") {
        throw Error(where + ": expected up (OpenGL's convention) or down (DirectX's), got '" +
                    name + "'");
    }
    return name == "down";
}

std::string material_source_name(const MaterialSource& m) {
    return m.albedo.empty() ? m.builtin : std::filesystem::path(m.albedo).stem().string();
}

json scene_to_json(const SceneDescription& s) {
    json material = material_file_json(s.material);
    material["builtin"] = s.material.builtin;
    material["builtin_size"] = s.material.builtin_size;
    json light = {{"type", s.light.kind == Light::Kind::point ? "point" : "directional"},
                  {"vector", {s.light.vector.x, s.light.vector.y, s.light.vector.z}},
                  {"color", {s.light.color.r, s.light.color.g, s.light.color.b}},
                  {"intensity", s.light.intensity},
                  {"angular_radius", s.light.angular_radius_deg}};
    json scene = {
        {"material", material},
        {"mesh", s.mesh},
        {"mesh_segments", s.mesh_segments},
        // One number when both axes repeat alike, as before per-axis tiling.
        {"uv_tiling", s.uv_tiling.x == s.uv_tiling.y ? json(s.uv_tiling.x)
                                                     : json({s.uv_tiling.x, s.uv_tiling.y})},
        {"camera",
         {{"yaw", s.camera.yaw_deg},
          {"pitch", s.camera.pitch_deg},
          {"distance", s.camera.distance},
          {"fov_y", s.camera.fov_y_deg},
          {"target", {s.camera.target.x, s.camera.target.y, s.camera.target.z}}}},
        {"light", light},
        {"technique", technique_info(s.technique).name},
        {"height_lod", height_lod_info(s.height_lod).name},
        {"shadows", s.shadows},
        {"shadow_method", shadow_method_name(s.shadow_method)},
        {"pixel_depth_offset", s.pixel_depth_offset},
        {"size", {s.width, s.height}},
        {"shading",
         {{"ambient", s.shading.ambient},
          {"specular", s.shading.specular},
          {"shininess", s.shading.shininess}}}};
    for (const TechniqueParameter& p : technique_parameters()) {
        // The member's own type: an integer parameter stays a JSON integer.
        std::visit([&](auto member) { scene[p.key] = s.*member; }, p.field.scene);
    }
    return scene;
}

namespace {

// Reads the scene-file object at `prefix` ("" or "camera."): each key it finds is checked for
// its type and recorded in the origin, so that validate() names it as the user wrote it.
class Reader {
  public:
    Reader(const json& j, std::string prefix, const std::string& source, SceneOrigin* origin)
        : j_(j), prefix_(std::move(prefix)), source_(source), origin_(origin) {}

    bool has(const char* key) const { return j_.contains(key); }
    Reader object(const char* key) const {
        if (!j_.at(key).is_object()) {
            fail(key, "must be an object");
        }
        return Reader(j_.at(key), prefix_ + key + ".", source_, origin_);
    }

    void read(const char* key, std::string& out) const {
        if (found(key)) {
            require(key, at(key).is_string());
            out = at(key).get<std::string>();
        }
    }
    void read(const char* key, bool& out) const {
        if (found(key)) {
            require(key, at(key).is_boolean());
            out = at(key).get<bool>();
        }
    }
    void read(const char* key, int& out) const {
        if (found(key)) {
            out = integer(key, at(key));
        }
    }
    void read(const char* key, float& out) const {
        if (found(key)) {
            out = number(key, at(key));
        }
    }
    void read(const char* key, glm::vec3& out) const {
        if (found(key)) {
            const std::vector<float> v = numbers(key, 3);
            out = glm::vec3(v[0], v[1], v[2]);
        }
    }
    // A number (both axes) or [u, v].
    void read_tiling(const char* key, glm::vec2& out) const {
        if (found(key)) {
            if (at(key).is_array()) {
                const std::vector<float> v = numbers(key, 2);
                out = glm::vec2(v[0], v[1]);
            } else {
                out = glm::vec2(number(key, at(key)));
            }
        }
    }
    // [width, height]
    void read_size(const char* key, int& width, int& height) const {
        if (found(key)) {
            const json& v = at(key);
            if (!v.is_array() || v.size() != 2) {
                fail(key, "must be [width, height]");
            }
            width = integer(key, v[0]);
            height = integer(key, v[1]);
        }
    }

    [[noreturn]] void fail(const char* key, const std::string& what) const {
        throw Error(source_ + ": key '" + prefix_ + key + "' " + what);
    }

  private:
    const json& j_;
    std::string prefix_;
    const std::string& source_;
    SceneOrigin* origin_;

    const json& at(const char* key) const { return j_.at(key); }
    bool found(const char* key) const {
        if (!j_.contains(key)) {
            return false;
        }
        if (origin_) {
            origin_->file_keys.insert(prefix_ + key);
        }
        return true;
    }
    void require(const char* key, bool ok) const {
        if (!ok) {
            fail(key, "has the wrong type (" + at(key).dump() + ")");
        }
    }
    // A float: a JSON number within float range (a double beyond it would not convert).
    float number(const char* key, const json& v) const {
        require(key, v.is_number());
        const double x = v.get<double>();
        if (!(std::fabs(x) <= double(std::numeric_limits<float>::max()))) {
            fail(key, "is beyond the range of a float (" + v.dump() + ")");
        }
        return float(x);
    }
    // An int, checked before converting (nlohmann's float -> int is undefined beyond int's
    // range): 320.5 is not an integer, 1e20 and 3000000000 are out of range.
    int integer(const char* key, const json& v) const {
        require(key, v.is_number());
        const double x = v.get<double>();
        if (v.is_number_float() && x != std::floor(x)) {
            fail(key, "must be an integer, got " + v.dump());
        }
        if (v.is_number_unsigned() ? v.get<std::uint64_t>() > std::uint64_t(INT_MAX)
                                   : !(x >= double(INT_MIN) && x <= double(INT_MAX))) {
            fail(key, "is beyond the integer range [" + std::to_string(INT_MIN) + ", " +
                          std::to_string(INT_MAX) + "] (" + v.dump() + ")");
        }
        return v.is_number_float() ? int(x) : int(v.get<std::int64_t>());
    }
    std::vector<float> numbers(const char* key, std::size_t count) const {
        const json& v = at(key);
        if (!v.is_array() || v.size() != count) {
            fail(key, "must be an array of " + std::to_string(count) + " numbers");
        }
        std::vector<float> out;
        for (const json& x : v) {
            out.push_back(number(key, x));
        }
        return out;
    }
};

}  // namespace

SceneDescription scene_from_json(const json& j, const SceneDescription& base,
                                 const std::string& source, SceneOrigin* origin) {
    if (!j.is_object()) {
        throw Error(source + ": expected a JSON object describing a scene");
    }
    if (origin) {
        origin->file = source;
    }
    SceneDescription s = base;
    const Reader r(j, "", source, origin);
    if (r.has("material")) {
        const Reader m = r.object("material");
        m.read("builtin", s.material.builtin);
        m.read("builtin_size", s.material.builtin_size);
        m.read("albedo", s.material.albedo);
        m.read("height", s.material.height);
        m.read("height_is_depth", s.material.reading.is_depth);
        m.read("height_channel", s.material.reading.channel);
        m.read("height_midlevel", s.material.reading.midlevel);
        m.read("height_scale", s.material.reading.scale);
        m.read("normal_map", s.material.normal_map);
        if (m.has("normal_map_y")) {
            std::string y;
            m.read("normal_map_y", y);
            s.material.normal_map_y_down =
                normal_map_y_from_name(y, source + ": key 'material.normal_map_y'");
        }
    }
    r.read("mesh", s.mesh);
    r.read("mesh_segments", s.mesh_segments);
    r.read_tiling("uv_tiling", s.uv_tiling);
    if (r.has("camera")) {
        const Reader c = r.object("camera");
        c.read("yaw", s.camera.yaw_deg);
        c.read("pitch", s.camera.pitch_deg);
        c.read("distance", s.camera.distance);
        c.read("fov_y", s.camera.fov_y_deg);
        c.read("target", s.camera.target);
    }
    if (r.has("light")) {
        const Reader l = r.object("light");
        std::string type = s.light.kind == Light::Kind::point ? "point" : "directional";
        l.read("type", type);
        if (type != "point" && type != "directional") {
            l.fail("type", "must be \"directional\" or \"point\", not \"" + type + "\"");
        }
        s.light.kind = type == "point" ? Light::Kind::point : Light::Kind::directional;
        l.read("vector", s.light.vector);
        // Normalized as --light dir: does; the zero vector stays, for validate() to refuse.
        if (s.light.kind == Light::Kind::directional) {
            s.light.vector = unit_direction(s.light.vector).value_or(s.light.vector);
        }
        l.read("color", s.light.color);
        l.read("intensity", s.light.intensity);
        l.read("angular_radius", s.light.angular_radius_deg);
    }
    if (r.has("technique")) {
        std::string name;
        r.read("technique", name);
        s.technique = technique_from_name(name);
    }
    for (const TechniqueParameter& p : technique_parameters()) {
        std::visit([&](auto member) { r.read(p.key, s.*member); }, p.field.scene);
    }
    if (r.has("height_lod")) {
        std::string name;
        r.read("height_lod", name);
        s.height_lod = height_lod_from_name(name, source + ": key 'height_lod'");
    }
    r.read("shadows", s.shadows);
    r.read("pixel_depth_offset", s.pixel_depth_offset);
    if (r.has("shadow_method")) {
        std::string name;
        r.read("shadow_method", name);
        s.shadow_method = shadow_method_from_name(name, source + ": key 'shadow_method'");
    }
    r.read_size("size", s.width, s.height);
    if (r.has("shading")) {
        const Reader sh = r.object("shading");
        sh.read("ambient", s.shading.ambient);
        sh.read("specular", s.shading.specular);
        sh.read("shininess", s.shading.shininess);
    }
    return s;
}

SceneDescription load_scene_file(const std::filesystem::path& path, const SceneDescription& base,
                                 SceneOrigin* origin) {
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
                           "scene file '" + path.string() + "'", origin);
}

bool horizon_shadows(const SceneDescription& scene) {
    return scene.shadows && scene.shadow_method == ShadowMethod::horizon &&
           technique_info(scene.technique).shared_shader;
}

DataKinds scene_data_kinds(const SceneDescription& scene) {
    return technique_info(scene.technique).baked_data |
           (horizon_shadows(scene) ? data_kind_bit(DataKind::horizon) : 0);
}

SceneDescription with_technique(SceneDescription scene, Technique technique) {
    scene.technique = technique;
    scene.shadows = scene.shadows &&
                    (horizon_shadows(scene) || technique_info(technique).shadow_method != nullptr);
    return scene;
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
        scene.material = load_material(m.albedo, height, m.reading);
    }
    scene.texture =
        make_texture(scene.material.rgba, Wrap::repeat, Filter::linear, MipFilter::linear);
    scene.normal_map = m.normal_map.empty() ? flat_normal_map()
                                            : load_normal_map(m.normal_map, m.normal_map_y_down);
    MeshOptions options;
    options.segments = description.mesh_segments;
    scene.mesh = make_mesh(description.mesh, options);
    scene.uv_transform = glm::mat3(1.0f);
    scene.uv_transform[0][0] = description.uv_tiling.x;
    scene.uv_transform[1][1] = description.uv_tiling.y;
    return scene;
}

shader::TechniqueParams technique_params(const SceneDescription& s) {
    shader::TechniqueParams p;
    p.lod = 0.0f;
    p.height_lod = 0.0f;
    p.height_lod_policy = height_lod_info(s.height_lod).glsl_constant;
    copy_parameters(s, p);
    set_technique(p, s.technique);
    p.horizon_shadows = horizon_shadows(s);
    p.shape_ts = glm::vec3(0.0f);
    return p;
}

const DataKindInfo* missing_baked_data(const Scene& scene) {
    const DataKinds kinds = scene_data_kinds(scene.description);
    for (const DataKindInfo& kind : all_data_kinds()) {
        if ((kinds & data_kind_bit(kind.id)) != 0 && !scene.baked[std::size_t(kind.id)]) {
            return &kind;
        }
    }
    return nullptr;
}

void require_baked_data(const Scene& scene) {
    if (const DataKindInfo* kind = missing_baked_data(scene)) {
        const std::string reader =
            kind->id == DataKind::horizon && horizon_shadows(scene.description)
                ? std::string("--shadows horizon")
                : std::string("technique '") + technique_info(scene.description.technique).name +
                      "'";
        throw Error(reader + " needs its " + kind->name + " table (parallax bake " + kind->name +
                    "): the scene has none");
    }
}

}  // namespace parallax
