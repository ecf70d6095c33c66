#include <algorithm>
#include <filesystem>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/image_io.hpp"
#include "core/parse.hpp"
#include "core/procedural_materials.hpp"

namespace parallax::cli {

namespace {

std::string builtin_material_list() {
    std::string list;
    for (const std::string& name : builtin_material_names()) {
        list += (list.empty() ? "" : ", ") + name;
    }
    return list;
}

}  // namespace

void SceneFlags::add_to(CLI::App& app, bool with_technique) {
    const auto add = [&](CLI::Option* o) { options.push_back(o); };
    add(app.add_option("--scene", scene_file,
                       "Scene JSON file (or a frame's sidecar) to start from; flags override it")
            ->check(CLI::ExistingFile));
    add(app.add_option("--material", material,
                       "Built-in material (" + builtin_material_list() +
                           ") or an image file: RGBA with height in A, or albedo with --height-map")
            ->capture_default_str());
    add(app.add_option("--height-map", height_map,
                       "Height image (grey, 8/16-bit PNG or EXR) for --material FILE"));
    add(app.add_flag("--depth-map", depth_map, "The height data stores depth: D = 1 - value"));
    add(app.add_option("--material-size", material_size, "Texels per side of a built-in material")
            ->capture_default_str());
    if (with_technique) {
        add(app.add_option("--technique", technique, "Technique: " + technique_names())
                ->capture_default_str());
    }
    add(app.add_option("--mesh", mesh, "Coarse mesh: plane, cube, sphere, cylinder, torus")
            ->capture_default_str());
    add(app.add_option("--segments", segments, "Mesh tessellation")->capture_default_str());
    add(app.add_option("--uv-tiling", uv_tiling, "Extra uv repeat on top of the mesh's own")
            ->capture_default_str());
    add(app.add_option("--size", size, "Image size WxH")->capture_default_str());
    add(app.add_option("--depth-scale", depth_scale,
                       "Shell depth in uv units: height 0 lies this far below the surface")
            ->capture_default_str());
    add(app.add_option("--camera", camera,
                       "Orbit camera yaw,pitch,distance (degrees, degrees above the xz-plane, "
                       "world units)")
            ->capture_default_str());
    add(app.add_option("--fov", fov, "Vertical field of view, degrees")->capture_default_str());
    add(app.add_option("--light", light,
                       "Light: dir:x,y,z (towards the light) or point:x,y,z, optional 4th number "
                       "= intensity"));
    add(app.add_option("--layers", layers, "Sets both --min-layers and --max-layers"));
    add(app.add_option("--min-layers", min_layers, "steep, pom: layers looking straight down")
            ->capture_default_str());
    add(app.add_option("--max-layers", max_layers, "steep, pom: layers at grazing angles")
            ->capture_default_str());
    add(app.add_option("--iterations", iterations, "parallax-slope: tangent-plane iterations")
            ->capture_default_str());
    add(app.add_option("--height-lod", height_lod,
                       "Mip level of the techniques' height fetches (shading keeps the footprint's "
                       "level): " +
                           height_lod_names())
            ->capture_default_str());
    add(app.add_option("--shadows", shadows,
                       "Self-shadowing in the colour by the technique's own method: vdm (its "
                       "table test, --technique vdm) or rays (truth's shadow rays); without a "
                       "value, the technique's own")
            ->expected(0, 1));
    add(app.add_option("--vdm-table", vdm_table,
                       "vdm: table file from `parallax bake vdm` (default: bake once into the "
                       "cache and reuse)")
            ->check(CLI::ExistingFile));
}

namespace {

bool given(const std::vector<CLI::Option*>& options, const std::string& name) {
    return std::any_of(options.begin(), options.end(), [&](const CLI::Option* o) {
        return o->get_name() == name && o->count() > 0;
    });
}

// --shadows METHOD must be the technique's own: only vdm and truth self-shadow.
void check_shadow_method(const std::string& method, Technique technique) {
    if (method.empty() || method == "own") {
        return;
    }
    Technique owner = Technique::vdm;
    if (method == "rays") {
        owner = Technique::truth;
    } else if (method != "vdm") {
        throw Error("--shadows: expected vdm or rays (or no value), got '" + method + "'");
    }
    if (technique != owner) {
        throw Error("--shadows " + method + " is the self-shadowing of --technique " +
                    technique_info(owner).name + ", not of " + technique_info(technique).name);
    }
}

}  // namespace

SceneDescription SceneFlags::describe() const {
    SceneDescription s;
    if (!scene_file.empty()) {
        s = load_scene_file(scene_file, s);
    }
    const auto has = [&](const char* name) { return given(options, name); };
    if (has("--material")) {
        if (is_builtin_material(material)) {
            s.material = MaterialSource{};
            s.material.builtin = material;
        } else {
            if (!std::filesystem::exists(material)) {
                throw Error("--material: '" + material + "' is neither a built-in material (" +
                            builtin_material_list() + ") nor an existing file");
            }
            s.material.albedo = material;
            s.material.height.clear();
        }
    }
    if (has("--height-map")) {
        if (s.material.albedo.empty()) {
            throw Error(
                "--height-map needs --material FILE (an albedo image), not a built-in material");
        }
        s.material.height = height_map;
    }
    if (has("--depth-map"))
        s.material.height_is_depth = depth_map;
    if (has("--material-size"))
        s.material.builtin_size = material_size;
    if (has("--technique"))
        s.technique = technique_from_name(technique);
    if (has("--mesh"))
        s.mesh = mesh;
    if (has("--segments"))
        s.mesh_segments = segments;
    if (has("--uv-tiling"))
        s.uv_tiling = uv_tiling;
    if (has("--size"))
        std::tie(s.width, s.height) = parse_size(size);
    if (has("--depth-scale"))
        s.depth_scale = depth_scale;
    if (has("--camera")) {
        const OrbitCamera parsed = parse_orbit_camera(camera);
        s.camera.yaw_deg = parsed.yaw_deg;
        s.camera.pitch_deg = parsed.pitch_deg;
        s.camera.distance = parsed.distance;
    }
    if (has("--fov")) {
        if (!(fov > 0.0f && fov < 180.0f)) {
            throw Error("--fov: expected degrees in (0, 180), got " + std::to_string(fov));
        }
        s.camera.fov_y_deg = fov;
    }
    if (has("--light"))
        s.light = parse_light(light);
    if (has("--min-layers"))
        s.min_layers = min_layers;
    if (has("--max-layers"))
        s.max_layers = max_layers;
    if (has("--layers"))
        s.min_layers = s.max_layers = layers;
    if (has("--iterations"))
        s.iterations = iterations;
    if (has("--height-lod"))
        s.height_lod = height_lod_from_name(height_lod, "--height-lod");
    if (has("--shadows")) {
        s.shadows = true;
        check_shadow_method(shadows, s.technique);
    }
    validate(s);
    return s;
}

ProtectedInputs SceneFlags::inputs(const SceneDescription& description) const {
    ProtectedInputs inputs;
    inputs.add(scene_file);
    inputs.add(description.material.albedo);
    inputs.add(description.material.height);
    inputs.add(vdm_table);
    return inputs;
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
