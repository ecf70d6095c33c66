#include <algorithm>
#include <filesystem>
#include <functional>
#include <span>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/image_io.hpp"
#include "core/mesh_parts.hpp"
#include "core/parse.hpp"
#include "core/procedural_materials.hpp"
#include "core/technique_parameters.hpp"

namespace parallax::cli {

namespace {

// "vdm": the techniques that read data kind `k`; "--shadows horizon" for the horizon map.
std::string readers_of(DataKind k) {
    return k == DataKind::horizon ? "--shadows horizon" : technique_names_reading(k);
}

// The --shadows methods: every registry row's own ("march", "vdm", "rays"), each once, in
// registry order.
std::vector<std::string> shadow_methods() {
    std::vector<std::string> methods;
    for (const TechniqueInfo& t : all_techniques()) {
        if (t.shadow_method != nullptr &&
            std::find(methods.begin(), methods.end(), t.shadow_method) == methods.end()) {
            methods.push_back(t.shadow_method);
        }
    }
    return methods;
}

// The techniques whose own method `method` is: "steep, pom, relief".
std::string owners_of(const std::string& method) {
    std::string owners;
    for (const TechniqueInfo& t : all_techniques()) {
        if (t.shadow_method != nullptr && method == t.shadow_method) {
            owners += (owners.empty() ? "" : ", ") + std::string(t.name);
        }
    }
    return owners;
}

// --uv-tiling U or U,V (validate() checks the ranges).
glm::vec2 parse_uv_tiling(const std::string& text) {
    const std::optional<std::vector<float>> values = try_parse_floats(text);
    if (!values || values->empty() || values->size() > 2) {
        throw Error("--uv-tiling: expected U or U,V (repeats along u and along v), got '" + text +
                    "'");
    }
    return values->size() == 1 ? glm::vec2(values->front()) : glm::vec2((*values)[0], (*values)[1]);
}

std::string builtin_material_list() {
    std::string list;
    for (const std::string& name : builtin_material_names()) {
        list += (list.empty() ? "" : ", ") + name;
    }
    return list;
}

// One flag per row of the parameter table, and one per axis of several parameters.
void add_parameter_flags(CLI::App& app, SceneFlags& flags) {
    for (const ParameterAxis& axis : parameter_axes()) {
        if (axis_parameters(axis).size() < 2) {
            continue;  // the parameter's own flag is the axis's
        }
        flags.options.push_back(app.add_option(std::string("--") + axis.name,
                                               flags.axis_values[axis.name], axis_help(axis)));
    }
    for (const TechniqueParameter& p : technique_parameters()) {
        std::visit(
            [&](auto member) {
                flags.options.push_back(
                    app.add_option(p.flag, flags.parameters.*member, parameter_help(p))
                        ->capture_default_str());
            },
            p.field.scene);
    }
}

}  // namespace

void SceneFlags::add_material_to(CLI::App& app) {
    const auto add = [&](CLI::Option* o) { options.push_back(o); };
    command = &app;
    const std::string several = several_materials
                                    ? "; repeatable, each rendered in turn (default: bricks)"
                                    : " (default: bricks)";
    // One value per flag, so that the flags' order pairs each height map with its material.
    add(app.add_option("--material", materials,
                       "Built-in material (" + builtin_material_list() +
                           ") or an image file: RGBA with height in A, or albedo with the "
                           "--height-map after it" +
                           several)
            ->allow_extra_args(false));
    add(app.add_option("--height-map", height_maps,
                       "Height image (grey, 8/16-bit PNG or EXR) of the --material FILE just "
                       "before it")
            ->allow_extra_args(false));
    add(app.add_flag("--depth-map", depth_map, "The height data stores depth: D = 1 - value"));
    add_height_reading_flags(app, height_reading, options);
    add_normal_map_flags(app, normal_maps, normal_map_y, options);
    add(app.add_option("--material-size", material_size, "Texels per side of a built-in material")
            ->capture_default_str());
}

std::vector<MaterialFiles> paired_material_files(const CLI::App& app,
                                                 const std::vector<std::string>& materials,
                                                 const std::vector<std::string>& height_maps,
                                                 const std::vector<std::string>& normal_maps) {
    std::vector<MaterialFiles> pairs;
    std::size_t material = 0;
    std::size_t height = 0;
    std::size_t normal = 0;
    const auto belong = [&](const std::string& flag, const std::string& file,
                            std::string MaterialFiles::*member) {
        if (pairs.empty() || !(pairs.back().*member).empty()) {
            throw Error(flag + " '" + file +
                        "': expected it right after the --material FILE it belongs to, one per "
                        "material");
        }
        pairs.back().*member = file;
    };
    for (const CLI::Option* o : app.parse_order()) {
        if (o->get_name() == "--material") {
            pairs.push_back({materials.at(material++), "", ""});
        } else if (o->get_name() == "--height-map") {
            belong("--height-map", height_maps.at(height++), &MaterialFiles::height_map);
        } else if (o->get_name() == "--normal-map") {
            belong("--normal-map", normal_maps.at(normal++), &MaterialFiles::normal_map);
        }
    }
    return pairs;
}

void add_normal_map_flags(CLI::App& app, std::vector<std::string>& files, std::string& y,
                          std::vector<CLI::Option*>& options) {
    options.push_back(app.add_option("--normal-map", files,
                                     "Tangent-space normal map (RGB = (n + 1) / 2; PNG or EXR) of "
                                     "the --material FILE just before it: shading's normal, "
                                     "instead of the heights' gradient")
                          ->allow_extra_args(false));
    options.push_back(app.add_option("--normal-map-y", y,
                                     "The normal map's green channel: up (+v: OpenGL, Blender, "
                                     "Unity) or down (-v: DirectX, Unreal)")
                          ->capture_default_str());
}

void add_height_reading_flags(CLI::App& app, HeightReading& reading,
                              std::vector<CLI::Option*>& options) {
    options.push_back(app.add_option(
        "--height-channel", reading.channel,
        "The channel that holds the height in --material FILE's height data: an EXR channel's "
        "name (height, Z, ...), or R, G, B, A (Y for grey) of a PNG (default: the height map's "
        "first channel, or the material file's alpha)"));
    options.push_back(app.add_option("--height-midlevel", reading.midlevel,
                                     "The height value v that lies on the coarse surface "
                                     "(Blender's Midlevel): D = 1 + scale * (v - midlevel) must "
                                     "land in [0, 1], the shell lying below the surface")
                          ->capture_default_str());
    options.push_back(app.add_option("--height-scale", reading.scale,
                                     "Scales the heights' distance below --height-midlevel, in "
                                     "[0.0001, 10000] (the shell's depth is --depth-scale)")
                          ->capture_default_str());
}

void SceneFlags::remove_from(CLI::App& app, const std::string& flag) {
    CLI::Option* option = app.get_option(flag);
    options.erase(std::find(options.begin(), options.end(), option));
    app.remove_option(option);
}

void SceneFlags::add_to(CLI::App& app, bool with_technique) {
    const auto add = [&](CLI::Option* o) { options.push_back(o); };
    add(app.add_option("--scene", scene_file,
                       "Scene JSON file (or a frame's sidecar) to start from; flags override it")
            ->check(CLI::ExistingFile));
    add_material_to(app);
    if (with_technique) {
        add(app.add_option("--technique", technique, "Technique: " + technique_names())
                ->capture_default_str());
    }
    add(app.add_option("--mesh", mesh, "Coarse mesh: " + mesh_name_grammar())
            ->capture_default_str());
    add(app.add_option("--segments", segments, "Mesh tessellation")->capture_default_str());
    add(app.add_option("--uv-tiling", uv_tiling,
                       "Extra uv repeat on top of the mesh's own: U (both axes) or U,V (u and v "
                       "apart, e.g. 1,2 for a 512x256 texture's texels to be square), each in "
                       "[0.001, 1000]")
            ->capture_default_str());
    add(app.add_option("--size", size,
                       "Image size WxH, W and H in [1, 16384]; refused when the frame (96 bytes "
                       "per pixel) needs more than half the machine's memory")
            ->capture_default_str());
    add(app.add_option("--camera", camera,
                       "Orbit camera yaw,pitch,distance: degrees (finite), degrees above the "
                       "xz-plane in [-90, 90], world units in [0.1, 90]")
            ->capture_default_str());
    add(app.add_option("--fov", fov, "Vertical field of view, degrees in [1, 179]")
            ->capture_default_str());
    add(app.add_option("--light", light,
                       "Light: dir:x,y,z (towards the light, nonzero) or point:x,y,z, coordinates "
                       "in [-10000, 10000], optional 4th number = intensity in [0, 1e6]"));
    add(app.add_option("--light-radius", light_radius,
                       "Angular radius of a directional light's disk, degrees in [0, 30] (0: a "
                       "point direction): truth's shadow rays sample the disk, steep, pom, relief "
                       "and secant shade a soft penumbra, the other techniques test its centre")
            ->capture_default_str());
    add_parameter_flags(app, *this);
    add(app.add_option("--height-lod", height_lod,
                       "Mip level of the techniques' height fetches (shading keeps the footprint's "
                       "level): " +
                           height_lod_names())
            ->capture_default_str());
    add(app.add_option("--pixel-depth-offset", pixel_depth_offset,
                       "1: visibility by the seen point's depth (gl_FragDepth on the GPU), so "
                       "displaced surfaces meet other shapes of the mesh where they really do; "
                       "0: by the coarse surface's depth, keeping the GPU's early depth test")
            ->capture_default_str());
    std::string methods;
    for (const std::string& method : shadow_methods()) {
        methods += (methods.empty() ? "" : "; ") + method + " (" + owners_of(method) + ")";
    }
    add(app.add_option("--shadows", shadows,
                       "Self-shadowing in the colour: the technique's own method (" + methods +
                           "; without a value or `own`, the technique's own: an error for a "
                           "technique without one), or horizon (the horizon map, with any "
                           "technique: one or two fetches, soft under --light-radius)")
            ->expected(0, 1));
    for (const DataKindInfo& kind : all_data_kinds()) {
        add(app.add_option(table_flag(kind), table_files[std::size_t(kind.id)],
                           readers_of(kind.id) + ": table file from `parallax bake " + kind.name +
                               "` (default: bake once into the cache and reuse); an error when " +
                               "no technique that reads it is rendered")
                ->check(CLI::ExistingFile));
    }
}

namespace {

bool given(const std::vector<CLI::Option*>& options, const std::string& name) {
    return std::any_of(options.begin(), options.end(), [&](const CLI::Option* o) {
        return o->get_name() == name && o->count() > 0;
    });
}

std::string names_of(std::span<const Technique> techniques) {
    std::string names;
    for (const Technique t : techniques) {
        names += (names.empty() ? "" : ", ") + std::string(technique_info(t).name);
    }
    return names;
}

bool any_of(std::span<const Technique> techniques, const std::function<bool(Technique)>& test) {
    return std::any_of(techniques.begin(), techniques.end(), test);
}

// The flags that only some techniques read must reach one of those rendered: otherwise they
// would be accepted and ignored.
void check_used(const SceneDescription& s, const SceneOrigin& origin,
                const std::vector<CLI::Option*>& options, const std::string& shadow_method,
                std::span<const Technique> rendered) {
    for (const TechniqueParameter& p : technique_parameters()) {
        if (given(options, p.flag) && !any_of(rendered, [&](Technique t) { return reads(p, t); })) {
            throw Error(std::string(p.flag) + ": only " + parameter_readers(p, ", ", ", ") +
                        " read it, and none is rendered (" + names_of(rendered) + ")");
        }
    }
    for (const ParameterAxis& axis : parameter_axes()) {
        const std::string flag = std::string("--") + axis.name;
        if (axis_parameters(axis).size() >= 2 && given(options, flag) &&
            !any_of(rendered, [&](Technique t) { return reads(axis, t); })) {
            throw Error(flag + ": only " + axis_readers(axis, ", ", ", ") +
                        " read it, and none is rendered (" + names_of(rendered) + ")");
        }
    }
    for (const DataKindInfo& kind : all_data_kinds()) {
        const auto reads_kind = [&](Technique t) {
            SceneDescription d = s;
            d.technique = t;
            return (scene_data_kinds(d) & data_kind_bit(kind.id)) != 0;
        };
        if (given(options, table_flag(kind)) && !any_of(rendered, reads_kind)) {
            throw Error(table_flag(kind) + ": only " + readers_of(kind.id) +
                        " reads this table, and " +
                        (kind.id == DataKind::horizon ? "it is not given" : "it is not rendered") +
                        " (" + names_of(rendered) + ")");
        }
    }
    if (shadow_method == "horizon") {
        if (!any_of(rendered, [](Technique t) { return technique_info(t).shared_shader; })) {
            throw Error(
                "--shadows horizon: the horizon map shadows the techniques in shared "
                "code, not " +
                names_of(rendered) + " (truth's shadows are its shadow rays: --shadows)");
        }
    } else if (!shadow_method.empty() && shadow_method != "own") {
        const std::vector<std::string> methods = shadow_methods();
        if (std::find(methods.begin(), methods.end(), shadow_method) == methods.end()) {
            std::string expected;
            for (const std::string& m : methods) {
                expected += m + " or ";
            }
            expected += "horizon";
            throw Error("--shadows: expected " + expected + " (or no value), got '" +
                        shadow_method + "'");
        }
        const auto owns = [&](Technique t) {
            const char* method = technique_info(t).shadow_method;
            return method && shadow_method == method;
        };
        if (!any_of(rendered, owns)) {
            throw Error("--shadows " + shadow_method + " is the self-shadowing of " +
                        owners_of(shadow_method) + ", not of " + names_of(rendered));
        }
    }
    if (s.shadows && s.shadow_method == ShadowMethod::own &&
        !any_of(rendered, [](Technique t) { return technique_info(t).shadow_method != nullptr; })) {
        std::string owners;
        for (const TechniqueInfo& t : all_techniques()) {
            if (t.shadow_method != nullptr) {
                owners += (owners.empty() ? "" : ", ") + std::string(t.name);
            }
        }
        throw Error(origin.name("--shadows", "shadows") +
                    ": expected a technique that shadows itself (" + owners + "), got " +
                    names_of(rendered) + " (--shadows horizon shadows any technique)");
    }
}

}  // namespace

std::size_t SceneFlags::material_count() const {
    return std::max<std::size_t>(1, materials.size());
}

SceneDescription SceneFlags::describe(std::span<const Technique> rendered,
                                      std::size_t index) const {
    SceneDescription s;
    SceneOrigin origin;
    if (!scene_file.empty()) {
        s = load_scene_file(scene_file, s, &origin);
    }
    // A flag given overrides the file's keys ("light." all of light's): errors then name it.
    const auto has = [&](const std::string& name, const std::vector<std::string_view>& keys) {
        if (!given(options, name)) {
            return false;
        }
        for (const std::string_view key : keys) {
            std::erase_if(origin.file_keys, [&](const std::string& k) {
                return k == key || (key.ends_with('.') && k.starts_with(key));
            });
        }
        return true;
    };
    // Several --material of both kinds (gallery): the flags of one kind apply to those of it.
    bool mixed = false;
    if (has("--material", {"material."})) {
        if (materials.size() > 1 && !several_materials) {
            throw Error("--material: given " + std::to_string(materials.size()) +
                        " times; expected one (gallery and compare take several)");
        }
        const std::vector<MaterialFiles> pairs =
            paired_material_files(*command, materials, height_maps, normal_maps);
        mixed = std::any_of(pairs.begin(), pairs.end(),
                            [](const auto& p) { return is_builtin_material(p.material); }) &&
                !std::all_of(pairs.begin(), pairs.end(),
                             [](const auto& p) { return is_builtin_material(p.material); });
        const MaterialFiles& chosen = pairs.at(index);
        const std::string& name = chosen.material;
        // A new material: the scene file's height map and reading were for its old one.
        s.material = MaterialSource{};
        if (is_builtin_material(name)) {
            s.material.builtin = name;
        } else {
            if (!std::filesystem::exists(name)) {
                throw Error("--material: '" + name + "' is neither a built-in material (" +
                            builtin_material_list() + ") nor an existing file");
            }
            s.material.albedo = name;
        }
        for (const auto& [flag, file] : {std::pair{"--height-map", chosen.height_map},
                                         std::pair{"--normal-map", chosen.normal_map}}) {
            if (!file.empty() && s.material.albedo.empty()) {
                throw Error(std::string(flag) + " '" + file +
                            "' needs --material FILE (an albedo image), not the built-in "
                            "material '" +
                            name + "'");
            }
        }
        s.material.height = chosen.height_map;
        s.material.normal_map = chosen.normal_map;
    } else {
        // The height map and normal map of --scene FILE's material.
        const auto of_scene_file = [&](const char* flag, const char* key,
                                       const std::vector<std::string>& files, std::string& to) {
            if (!has(flag, {key})) {
                return;
            }
            if (files.size() > 1) {
                throw Error(std::string(flag) + ": given " + std::to_string(files.size()) +
                            " times; expected one per --material FILE");
            }
            if (s.material.albedo.empty()) {
                throw Error(std::string(flag) +
                            " needs --material FILE (an albedo image), not a built-in material");
            }
            to = files.front();
        };
        of_scene_file("--height-map", "material.height", height_maps, s.material.height);
        of_scene_file("--normal-map", "material.normal_map", normal_maps, s.material.normal_map);
    }
    const bool file = !s.material.albedo.empty();
    // Each applies to one kind of material only; given for the other it would be ignored.
    if (has("--depth-map", {"material.height_is_depth"}) && (file || !mixed)) {
        if (!file) {
            throw Error(
                "--depth-map applies to the height data of --material FILE, not to the "
                "built-in material '" +
                s.material.builtin + "' (its heights are heights)");
        }
        s.material.reading.is_depth = depth_map;
    }
    // A built-in material refuses these in validate(), naming the flag.
    if (file || !mixed) {
        if (has("--height-channel", {"material.height_channel"}))
            s.material.reading.channel = height_reading.channel;
        if (has("--height-midlevel", {"material.height_midlevel"}))
            s.material.reading.midlevel = height_reading.midlevel;
        if (has("--height-scale", {"material.height_scale"}))
            s.material.reading.scale = height_reading.scale;
    }
    if (has("--normal-map-y", {"material.normal_map_y"}) && (file || !mixed)) {
        s.material.normal_map_y_down = normal_map_y_from_name(normal_map_y, "--normal-map-y");
    }
    if (has("--material-size", {"material.builtin_size"}) && (!file || !mixed)) {
        if (file) {
            throw Error("--material-size sets a built-in material's texels per side; '" +
                        s.material.albedo + "' has its own size");
        }
        s.material.builtin_size = material_size;
    }
    if (has("--technique", {"technique"}))
        s.technique = technique_from_name(technique);
    if (has("--mesh", {"mesh"}))
        s.mesh = mesh;
    if (has("--segments", {"mesh_segments"}))
        s.mesh_segments = segments;
    if (has("--uv-tiling", {"uv_tiling"}))
        s.uv_tiling = parse_uv_tiling(uv_tiling);
    if (has("--size", {"size"}))
        std::tie(s.width, s.height) = parse_size(size);
    if (has("--camera", {"camera.yaw", "camera.pitch", "camera.distance"})) {
        const OrbitCamera parsed = parse_orbit_camera(camera);
        s.camera.yaw_deg = parsed.yaw_deg;
        s.camera.pitch_deg = parsed.pitch_deg;
        s.camera.distance = parsed.distance;
    }
    if (has("--fov", {"camera.fov_y"}))
        s.camera.fov_y_deg = fov;
    if (has("--light", {"light."}))
        s.light = parse_light(light);
    if (has("--light-radius", {"light.angular_radius"}))
        s.light.angular_radius_deg = light_radius;
    for (const TechniqueParameter& p : technique_parameters()) {
        if (has(p.flag, {p.key})) {
            set_parameter_value(p, s, parameter_value(p, parameters));
        }
    }
    // After the parameters' own flags: --layers overrides --min-layers.
    for (const auto& [name, value] : axis_values) {
        const ParameterAxis& axis = parameter_axis(name);
        std::vector<std::string_view> keys;
        for (const TechniqueParameter* p : axis_parameters(axis)) {
            keys.push_back(p->key);
        }
        if (has(std::string("--") + name, keys)) {
            set_axis_value(axis, s, value);
        }
    }
    if (has("--pixel-depth-offset", {"pixel_depth_offset"})) {
        s.pixel_depth_offset = switch_value(pixel_depth_offset, "--pixel-depth-offset");
    }
    if (has("--height-lod", {"height_lod"}))
        s.height_lod = height_lod_from_name(height_lod, "--height-lod");
    if (has("--shadows", {"shadows", "shadow_method"})) {
        s.shadows = true;
        s.shadow_method = shadows == "horizon" ? ShadowMethod::horizon : ShadowMethod::own;
    }

    const Technique own[] = {s.technique};
    const std::span<const Technique> techniques = rendered.empty() ? own : rendered;
    check_used(s, origin, options, shadows, techniques);
    validate(s, origin);
    return s;
}

std::vector<Technique> parse_techniques(const std::vector<std::string>& names,
                                        const std::string& flag) {
    std::vector<Technique> techniques;
    for (const std::string& name : names) {
        const Technique t = technique_from_name(name);
        if (std::find(techniques.begin(), techniques.end(), t) != techniques.end()) {
            throw Error(flag + ": '" + name +
                        "' is listed twice (each technique is rendered once)");
        }
        techniques.push_back(t);
    }
    return techniques;
}

ProtectedInputs SceneFlags::inputs(const SceneDescription& description) const {
    ProtectedInputs inputs;
    inputs.add(scene_file);
    inputs.add(description.material.albedo);
    inputs.add(description.material.height);
    inputs.add(description.material.normal_map);
    for (const std::string& file : table_files) {
        inputs.add(file);
    }
    return inputs;
}

BakeSettings SceneFlags::bake_settings() const {
    BakeSettings settings;
    for (std::size_t k = 0; k < table_files.size(); ++k) {
        settings.table_files[k] = table_files[k];
    }
    return settings;
}

bool switch_value(int value, const std::string& flag) {
    if (value != 0 && value != 1) {
        throw Error(flag + ": expected 0 or 1, got " + std::to_string(value));
    }
    return value == 1;
}

void check_output_path(const std::string& output, const std::string& extension,
                       const std::string& flag, const ProtectedInputs& inputs) {
    const std::filesystem::path path(output);
    if (path.extension() != extension) {
        throw Error(flag + ": expected a " + extension + " file name, got '" + output + "'");
    }
    const std::filesystem::path folder = path.parent_path().empty() ? "." : path.parent_path();
    if (!std::filesystem::is_directory(folder)) {
        throw Error(flag + ": output folder '" + folder.string() + "' does not exist");
    }
    if (std::filesystem::is_directory(path)) {
        throw Error(flag + ": '" + output + "' is a folder; expected a file name");
    }
    inputs.check(path, flag);
}

}  // namespace parallax::cli
