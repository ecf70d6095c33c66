// The subcommands of the `parallax` CLI. Each registers its flags on the app and returns the
// action to run once the command line is parsed.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <span>

#include <CLI/CLI.hpp>

#include "bake/bakers.hpp"
#include "core/protected_inputs.hpp"
#include "core/scene.hpp"

namespace parallax::cli {

using Action = std::function<void()>;

// Flags that describe a scene (shared by `render` and `gallery`), applied on top of the
// defaults and of --scene FILE, in that order.
struct SceneFlags {
    std::string scene_file;
    // --material NAME|FILE and --height-map FILE, each repeatable only where several_materials
    // (gallery); paired by their order on the command line (paired_height_maps).
    std::vector<std::string> materials;
    std::vector<std::string> height_maps;
    std::vector<std::string> normal_maps;
    std::string normal_map_y = "up";
    bool several_materials = false;  // set before add_to
    bool depth_map = false;
    HeightReading height_reading;  // --height-channel, --height-midlevel, --height-scale
    int material_size = 512;
    std::string technique = "pom";
    std::string mesh = "plane";
    int segments = 64;
    std::string uv_tiling = "1";  // U or U,V
    std::string size = "1280x720";
    std::string camera = "30,35,3.2";
    float fov = 40.0f;
    std::string light;
    float light_radius = 0.0f;
    // The technique parameters' flags (core/technique_parameters.hpp) write into this one's
    // members, so their defaults are SceneDescription's.
    SceneDescription parameters;
    // The flags that set every parameter of a sweep axis at once (--layers), by axis name.
    std::map<std::string, int> axis_values;
    std::string height_lod = height_lod_info(kDefaultHeightLod).name;
    int pixel_depth_offset = 1;  // 0 or 1
    std::string shadows;  // --shadows [METHOD]: "" or "own", a technique's own ("vdm"), "horizon"
    // --<kind>-table FILE by DataKind (not part of the description: where baked data comes from;
    // empty: the cache).
    std::array<std::string, kDataKindCount> table_files;

    std::vector<CLI::Option*> options;  // to tell which flags were given
    const CLI::App* command = nullptr;  // add_to's: for the order of --material and --height-map

    void add_to(CLI::App& app, bool with_technique);
    // Takes one of add_to's flags off `app` again, for a command where it would be accepted
    // and ignored (view and bench have no --size: the window's size, --sizes).
    void remove_from(CLI::App& app, const std::string& flag);
    // The material's flags alone (--material, --height-map, --depth-map, the height reading's,
    // --material-size), for commands that read a material but render no scene (bake).
    void add_material_to(CLI::App& app);
    // The scene, validated (core/scene_validation.hpp). `rendered`: the techniques a command
    // renders (gallery's and bench's --techniques; empty: the scene's own technique); a flag
    // or key that none of them reads (--vdm-table, --shadows, "shadows") is an error.
    // `material`: which of several --material (several_materials), in the order given.
    SceneDescription describe(std::span<const Technique> rendered = {},
                              std::size_t material = 0) const;
    // How many scenes describe() tells apart by `material`: the --material count, at least 1.
    std::size_t material_count() const;
    // Every file the scene is read from: the flags' and those named inside --scene FILE
    // (`description` is describe()'s), so that no output overwrites one of them.
    ProtectedInputs inputs(const SceneDescription& description) const;
    // Where the baked data of the commands that render comes from: the table files given, else
    // the cache.
    BakeSettings bake_settings() const;
};

Action add_render_command(CLI::App& app);
Action add_gallery_command(CLI::App& app);
Action add_compare_command(CLI::App& app);
Action add_techniques_command(CLI::App& app);
Action add_view_command(CLI::App& app);
Action add_bench_command(CLI::App& app);
Action add_bake_command(CLI::App& app);
Action add_material_command(CLI::App& app);
Action add_mesh_command(CLI::App& app);
Action add_export_command(CLI::App& app);

// Technique names (gallery's and bench's --techniques) in order; an unknown or repeated name is
// an Error naming `flag`.
std::vector<Technique> parse_techniques(const std::vector<std::string>& names,
                                        const std::string& flag);

// Throws parallax::Error when `output` is one of `inputs`, lacks the extension, is a folder, or
// its folder is missing; `flag` names the flag in the message.
void check_output_path(const std::string& output, const std::string& extension,
                       const std::string& flag, const ProtectedInputs& inputs);

// One --material with the files that belong to it ("" where it has none).
struct MaterialFiles {
    std::string material;
    std::string height_map;
    std::string normal_map;
};

// --material, --height-map and --normal-map as given on `app`'s command line, in order: each
// height map and normal map belongs to the --material just before it. Throws naming the file
// when no --material comes before it or its material already has one of its kind.
std::vector<MaterialFiles> paired_material_files(const CLI::App& app,
                                                 const std::vector<std::string>& materials,
                                                 const std::vector<std::string>& height_maps,
                                                 const std::vector<std::string>& normal_maps);

// --normal-map (repeatable where --material is) and --normal-map-y into `files` and `y`.
void add_normal_map_flags(CLI::App& app, std::vector<std::string>& files, std::string& y,
                          std::vector<CLI::Option*>& options);

// --height-channel, --height-midlevel and --height-scale into `reading` (render's, gallery's and
// compare's own material files' flags).
void add_height_reading_flags(CLI::App& app, HeightReading& reading,
                              std::vector<CLI::Option*>& options);

// A 0-or-1 flag's value (--pixel-depth-offset): true for 1; throws Error
// "<flag>: expected 0 or 1, got N" for anything else.
bool switch_value(int value, const std::string& flag);

}  // namespace parallax::cli
