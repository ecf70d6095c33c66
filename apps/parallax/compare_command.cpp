// `parallax compare`: the evaluation sweep (src/eval/sweep.hpp) of techniques against the
// ray-traced truth, written as results.csv, results.json and an HTML report (docs/compare.md).
// The output is staged in a hidden folder inside --out-dir and committed only when complete,
// and only the files an earlier compare wrote there are replaced or removed
// (core/output_folder.hpp), so a failed run never leaves a half-written report and never
// touches what the user keeps beside it.
#include <charconv>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>

#include <unistd.h>

#include <fmt/format.h>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/output_folder.hpp"
#include "core/parse.hpp"
#include "eval/report.hpp"
#include "eval/sweep.hpp"
#include "render_flags.hpp"

namespace parallax::cli {

namespace {

namespace fs = std::filesystem;

struct CompareFlags {
    bool quick = false;
    std::string techniques, materials, meshes, elevations, height_lods, shadow_methods, size;
    std::map<std::string, std::string> axis_values;  // --layers, --iterations: by axis name
    // --material, --height-map, --normal-map: repeated
    std::vector<std::string> material_files, height_maps, normal_maps;
    std::string normal_map_y = "up";
    bool depth_map = false;
    HeightReading height_reading;   // --height-channel, --height-midlevel, --height-scale
    const CLI::App* app = nullptr;  // for the order of --material and --height-map
    int material_size = 0;
    float depth_scale = 0.0f;
    float yaw = 0.0f;
    float distance = 0.0f;
    std::string camera;  // render's --camera yaw,pitch,distance: one view
    float light_radius = 0.0f;
    int pixel_depth_offset = 1;
    int animation_frames = 0;
    std::string out_dir = "compare";
    std::string backend = "cpu";
    std::string truth_spp;
    std::array<std::string, kDataKindCount> table_files;  // --<kind>-table FILE by DataKind
    std::vector<CLI::Option*> options;                    // to tell which flags were given

    bool has(const std::string& name) const {
        return std::any_of(options.begin(), options.end(), [&](const CLI::Option* o) {
            return o->get_name() == name && o->count() > 0;
        });
    }
};

// "a,b,c" -> {a, b, c}; "" -> {} (an empty axis, which validate() reports by its flag).
std::vector<std::string> split_list(const std::string& text, const char* flag) {
    std::vector<std::string> items;
    if (text.empty()) {
        return items;
    }
    std::size_t begin = 0;
    for (;;) {
        const std::size_t comma = text.find(',', begin);
        items.push_back(text.substr(begin, comma - begin));
        if (items.back().empty()) {
            throw Error(fmt::format("{}: empty entry in '{}'", flag, text));
        }
        if (comma == std::string::npos) {
            return items;
        }
        begin = comma + 1;
    }
}

std::vector<int> parse_ints(const std::string& text, const char* flag) {
    std::vector<int> values;
    for (const std::string& item : split_list(text, flag)) {
        int value = 0;
        const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), value);
        if (error != std::errc() || end != item.data() + item.size()) {
            throw Error(
                fmt::format("{}: expected comma-separated whole numbers, got '{}'", flag, text));
        }
        values.push_back(value);
    }
    return values;
}

std::vector<Technique> parse_techniques(const std::string& text) {
    std::vector<std::string> names;
    for (const TechniqueInfo& t : shader_techniques()) {
        names.push_back(t.name);
    }
    std::vector<Technique> techniques;
    for (const std::string& name : split_list(text, "--techniques")) {
        try {
            techniques.push_back(technique_from_name(name));
        } catch (const Error&) {
            throw Error(fmt::format("--techniques: unknown technique '{}' (expected one of: {})",
                                    name, fmt::join(names, ", ")));
        }
    }
    return techniques;  // validate() rejects truth with its own message
}

std::vector<HeightLod> parse_height_lods(const std::string& text) {
    std::vector<HeightLod> policies;
    for (const std::string& name : split_list(text, "--height-lods")) {
        policies.push_back(height_lod_from_name(name, "--height-lods"));
    }
    return policies;  // validate() reports an empty or repeated list
}

std::vector<ShadowMethod> parse_shadow_methods(const std::string& text) {
    std::vector<ShadowMethod> methods;
    for (const std::string& name : split_list(text, "--shadow-methods")) {
        methods.push_back(shadow_method_from_name(name, "--shadow-methods"));
    }
    return methods;  // validate() reports a repeated one; an empty list measures no shadows
}

// --material FILE [--height-map FILE] [--normal-map FILE], repeated: each height map and normal
// map belongs to the --material just before it.
std::vector<MaterialSource> material_files(const CompareFlags& f) {
    std::vector<MaterialSource> files;
    for (const MaterialFiles& given :
         paired_material_files(*f.app, f.material_files, f.height_maps, f.normal_maps)) {
        MaterialSource m;
        m.albedo = given.material;
        m.height = given.height_map;
        m.normal_map = given.normal_map;
        m.normal_map_y_down = !m.normal_map.empty() && f.has("--normal-map-y") &&
                              normal_map_y_from_name(f.normal_map_y, "--normal-map-y");
        m.reading = f.height_reading;
        m.reading.is_depth = f.depth_map;
        files.push_back(m);
    }
    if (f.has("--normal-map-y") &&
        std::none_of(files.begin(), files.end(),
                     [](const MaterialSource& m) { return !m.normal_map.empty(); })) {
        throw Error("--normal-map-y applies to the --normal-map files, and none is given");
    }
    for (const char* flag :
         {"--depth-map", "--height-channel", "--height-midlevel", "--height-scale"}) {
        if (f.has(flag) && files.empty()) {
            throw Error(std::string(flag) +
                        " applies to the height data of --material FILE, and none is given");
        }
    }
    return files;
}

// The preset (--quick or the full sweep) with every given flag applied on top.
SweepSpec describe(const CompareFlags& f) {
    SweepSpec s = f.quick ? quick_sweep() : full_sweep();
    if (f.has("--techniques"))
        s.techniques = parse_techniques(f.techniques);
    s.material_files = material_files(f);
    if (f.has("--materials")) {
        s.materials = split_list(f.materials, "--materials");
    } else if (!s.material_files.empty()) {
        s.materials.clear();  // the files alone, unless --materials names built-ins as well
    }
    if (f.has("--meshes"))
        s.meshes = split_list(f.meshes, "--meshes");
    if (f.has("--elevations")) {
        const auto values =
            f.elevations.empty() ? std::vector<float>() : try_parse_floats(f.elevations);
        if (!values) {
            throw Error("--elevations: expected comma-separated degrees, got '" + f.elevations +
                        "'");
        }
        s.elevations = *values;
    }
    for (const auto& [name, text] : f.axis_values) {
        const std::string flag = "--" + name;
        if (f.has(flag))
            s.axis_values[name] = parse_ints(text, flag.c_str());
    }
    if (f.has("--height-lods"))
        s.height_lods = parse_height_lods(f.height_lods);
    if (f.has("--shadow-methods"))
        s.shadow_methods = parse_shadow_methods(f.shadow_methods);
    if (f.has("--size"))
        std::tie(s.width, s.height) = parse_size(f.size);
    if (f.has("--material-size"))
        s.material_size = f.material_size;
    if (f.has("--depth-scale"))
        s.depth_scale = f.depth_scale;
    if (f.has("--yaw"))
        s.yaw = f.yaw;
    if (f.has("--distance"))
        s.distance = f.distance;
    if (f.has("--camera")) {
        // render's view as a sweep of one elevation, so a rendered view can be measured as
        // given; the flags it replaces would say the same twice.
        for (const char* flag : {"--yaw", "--distance", "--elevations"}) {
            if (f.has(flag)) {
                throw Error(std::string("--camera sets yaw, pitch (the one elevation) and "
                                        "distance; ") +
                            flag + " is one of them, expected either");
            }
        }
        const OrbitCamera camera = parse_orbit_camera(f.camera);
        if (!(camera.pitch_deg > 0.0f)) {
            throw Error(
                fmt::format("--camera: compare measures views from above the surface: "
                            "expected pitch in (0, 90] degrees, got {:g}",
                            camera.pitch_deg));
        }
        s.yaw = camera.yaw_deg;
        s.elevations = {camera.pitch_deg};
        s.distance = camera.distance;
    }
    if (f.has("--light-radius"))
        s.light_radius = f.light_radius;
    if (f.has("--pixel-depth-offset"))
        s.pixel_depth_offset = switch_value(f.pixel_depth_offset, "--pixel-depth-offset");
    if (f.has("--animation-frames"))
        s.animation_frames = f.animation_frames;
    s.backend = parse_backend(f.backend);
    if (f.has("--truth-spp"))
        s.truth_spp = parse_truth_spp(f.truth_spp);
    for (std::size_t k = 0; k < f.table_files.size(); ++k) {
        s.table_files[k] = f.table_files[k];
    }
    validate(s);
    return s;
}

bool is_compare_output(const fs::path& folder) {
    std::ifstream in(folder / "results.json");
    const nlohmann::json json = nlohmann::json::parse(in, nullptr, false);
    return !json.is_discarded() && json.is_object() &&
           json.value("generator", "") == std::string(kCompareGenerator);
}

// What a compare that kept no list of its files wrote (it replaced the whole folder): the two
// results files and everything under report/. Taken as compare's own, so that rerunning over
// such an output (./run's out/) replaces it as it always did.
std::vector<fs::path> files_of_an_unlisted_compare(const fs::path& folder) {
    if (!is_compare_output(folder)) {
        return {};
    }
    std::vector<fs::path> files = {"results.csv", "results.json"};
    std::error_code error;
    if (fs::is_directory(folder / "report", error)) {
        for (const fs::directory_entry& entry :
             fs::recursive_directory_iterator(folder / "report", error)) {
            if (entry.is_regular_file()) {
                files.push_back("report" / entry.path().lexically_relative(folder / "report"));
            }
        }
    }
    return files;
}

std::string joined(const std::vector<std::string>& items) {
    return fmt::format("{}", fmt::join(items, ","));
}

std::string technique_list(const SweepSpec& spec) {
    std::vector<std::string> names;
    for (const Technique t : spec.techniques) {
        names.push_back(technique_info(t).name);
    }
    return joined(names);
}

// " (default: 8,16,32,64; --quick: 8,32)": the presets' values for the help text, taken from
// the presets themselves so the help cannot drift from them.
template <class Get>
std::string defaults(Get get) {
    const std::string full = get(full_sweep()), quick = get(quick_sweep());
    return " (default: " + full + (quick == full ? "" : "; --quick: " + quick) + ")";
}

}  // namespace

Action add_compare_command(CLI::App& app) {
    auto flags = std::make_shared<CompareFlags>();
    CLI::App* compare = app.add_subcommand(
        "compare",
        "Measure techniques against the ray-traced truth over a sweep of materials, meshes, "
        "elevations and parameters: results.csv, results.json and an HTML report");
    const auto add = [&](CLI::Option* o) { flags->options.push_back(o); };
    const auto list = [](const std::vector<std::string>& v) { return joined(v); };
    const auto numbers = [](const auto& v) { return fmt::format("{}", fmt::join(v, ",")); };
    add(compare->add_flag("--quick", flags->quick,
                          "The small preset (CI, README); flags given as well override it"));
    add(compare->add_option("--techniques", flags->techniques,
                            "Techniques to measure, comma-separated (not truth: the reference)" +
                                defaults(technique_list)));
    add(compare->add_option(
        "--materials", flags->materials,
        "Built-in materials" + defaults([&](const SweepSpec& s) { return list(s.materials); })));
    add(compare
            ->add_option("--material", flags->material_files,
                         "Your own material, repeatable: an image file, RGBA with height in A, "
                         "or albedo with the --height-map after it; named by the file's stem, "
                         "measured after --materials (and instead of the preset's built-ins "
                         "when --materials is not given)")
            ->allow_extra_args(false));
    add(compare
            ->add_option("--height-map", flags->height_maps,
                         "Height image (grey, 8/16-bit PNG or EXR) of the --material FILE just "
                         "before it")
            ->allow_extra_args(false));
    add(compare->add_flag("--depth-map", flags->depth_map,
                          "The --material files' height data stores depth: D = 1 - value"));
    add_height_reading_flags(*compare, flags->height_reading, flags->options);
    add_normal_map_flags(*compare, flags->normal_maps, flags->normal_map_y, flags->options);
    add(compare->add_option("--meshes", flags->meshes, "Meshes" + defaults([&](const SweepSpec& s) {
                                                           return list(s.meshes);
                                                       })));
    add(compare->add_option(
        "--elevations", flags->elevations,
        "Camera elevations, degrees in (0, 90]" +
            defaults([&](const SweepSpec& s) { return numbers(s.elevations); })));
    for (const ParameterAxis& axis : parameter_axes()) {
        const std::string sets =
            axis_parameters(axis).size() > 1 ? " (each sets " + axis_keys(axis) + ")" : "";
        add(compare->add_option(std::string("--") + axis.name, flags->axis_values[axis.name],
                                axis_readers(axis, ", ", ", ") + ": " + axis.values + sets +
                                    defaults([&](const SweepSpec& s) {
                                        return numbers(s.axis_values.at(axis.name));
                                    })));
    }
    add(compare->add_option("--height-lods", flags->height_lods,
                            "Height LOD policies (" + height_lod_names() +
                                "): each technique with height fetches runs once per policy" +
                                defaults([](const SweepSpec& s) {
                                    std::vector<std::string> names;
                                    for (const HeightLod h : s.height_lods) {
                                        names.push_back(height_lod_info(h).name);
                                    }
                                    return joined(names);
                                })));
    add(compare->add_option(
        "--shadow-methods", flags->shadow_methods,
        "Shadow methods measured against truth's shadow rays: own (each technique's own, "
        "\"pom shadows\"), horizon (the horizon map's with every technique, \"pom shadows "
        "horizon\")" +
            defaults([](const SweepSpec& s) { return joined(shadow_method_list(s)); })));
    add(compare->add_option("--size", flags->size, "Image size WxH" + defaults([](auto s) {
                                                       return fmt::format("{}x{}", s.width,
                                                                          s.height);
                                                   })));
    add(compare->add_option("--material-size", flags->material_size,
                            "Texels per side of each material" + defaults([](const SweepSpec& s) {
                                return std::to_string(s.material_size);
                            })));
    add(compare->add_option("--depth-scale", flags->depth_scale,
                            "Shell depth in uv units" + defaults([](const SweepSpec& s) {
                                return fmt::format("{:g}", s.depth_scale);
                            })));
    add(compare->add_option("--yaw", flags->yaw,
                            "Camera azimuth, degrees" + defaults([](const SweepSpec& s) {
                                return fmt::format("{:g}", s.yaw);
                            })));
    add(compare->add_option("--distance", flags->distance,
                            "Camera distance" + defaults([](const SweepSpec& s) {
                                return fmt::format("{:g}", s.distance);
                            })));
    add(compare->add_option("--camera", flags->camera,
                            "One view as render's --camera yaw,pitch,distance (degrees, degrees "
                            "above the plane, world units): --yaw, --elevations PITCH and "
                            "--distance in one flag"));
    add(compare->add_option(
        "--light-radius", flags->light_radius,
        "Angular radius of the light's disk, degrees in [0, 30]: truth's shadow rays sample it "
        "and the shadows variants' mismatch counts the penumbrae (steep, pom, relief and secant "
        "shade soft ones, the other techniques test the disk's centre)" +
            defaults([](const SweepSpec& s) { return fmt::format("{:g}", s.light_radius); })));
    add(compare
            ->add_option("--pixel-depth-offset", flags->pixel_depth_offset,
                         "1: every technique frame's visibility by its seen points' depth; 0: "
                         "by the coarse surface's (part_mismatch shows the difference where "
                         "the shapes of a mesh like plane+sphere@0:0:0:0.5 meet)")
            ->capture_default_str());
    add(compare->add_option(
        "--animation-frames", flags->animation_frames,
        "Frames of each orbit animation, 0 = none" +
            defaults([](const SweepSpec& s) { return std::to_string(s.animation_frames); })));
    add(compare
            ->add_option("--out-dir", flags->out_dir,
                         "Output folder (created if missing); only files an earlier compare "
                         "wrote there are replaced or removed")
            ->capture_default_str());
    add_backend_flag(*compare, flags->backend);
    add_truth_spp_flag(*compare, flags->truth_spp,
                       defaults([](const SweepSpec& s) { return std::to_string(s.truth_spp); }));
    flags->options.push_back(compare->get_option("--truth-spp"));
    for (const DataKindInfo& kind : all_data_kinds()) {
        compare->add_option(
            table_flag(kind), flags->table_files[std::size_t(kind.id)],
            fmt::format("{}: table file from `parallax bake {}` to measure instead of the "
                        "cache's, for the one material measured, at compare's --material-size "
                        "(an error names what does not match; default: the cache's, baked on "
                        "the first run)",
                        sweep_readers_of(kind.id), kind.name));
    }
    flags->app = compare;
    return [flags] {
        const SweepSpec spec = describe(*flags);
        OutputFolder folder(flags->out_dir, "compare", "--out-dir");
        folder.adopt_unlisted(files_of_an_unlisted_compare(flags->out_dir));
        // The names known now are checked now, not after the sweep; every one at the commit.
        for (const char* file : {"results.csv", "results.json", "report/index.html"}) {
            folder.check_free(file);
        }
        // A self-overwriting progress line only makes sense on a terminal, not in a log file.
        const SweepResult result =
            run_sweep(spec, folder.staging() / "report", isatty(fileno(stderr)) ? stderr : nullptr);
        write_report(folder.staging(), spec, result);
        folder.commit();

        const std::vector<VariantSummary> summary = summarize(result.rows);
        std::printf("best by mean uv error (of %zu variants, %zu frames on %s, %.1f s):\n",
                    summary.size(), result.rows.size(), result.renderer.c_str(),
                    result.total_seconds);
        for (std::size_t i = 0; i < std::min<std::size_t>(3, summary.size()); ++i) {
            const VariantSummary& v = summary[i];
            std::printf("  %zu. %-36s %8.3f texels  %7.1f fetches/pixel\n", i + 1,
                        variant_name(v.technique, v.parameter).c_str(), v.uv_mean, v.mean_fetches);
        }
        std::printf("wrote %s\n",
                    (fs::path(flags->out_dir) / "report" / "index.html").string().c_str());
    };
}

}  // namespace parallax::cli
