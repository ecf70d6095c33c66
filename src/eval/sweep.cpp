#include "eval/sweep.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>

#include <fmt/format.h>

#include "core/animation.hpp"
#include "core/error.hpp"
#include "core/frame_io.hpp"
#include "core/image_io.hpp"
#include "core/mesh.hpp"
#include "core/mesh_parts.hpp"
#include "core/procedural_materials.hpp"
#include "core/scene.hpp"
#include "eval/frame_renderer.hpp"
#include "eval/heatmap.hpp"
#include "eval/shimmer.hpp"
#include "truth/truth_renderer.hpp"

namespace parallax {
namespace {

using Clock = std::chrono::steady_clock;

// The animated scene: the first material on the first mesh, seen from this elevation, with the
// yaw swinging this far either side of the sweep's yaw (a sine, so the loop has no seam).
constexpr float kShowcaseElevation = 30.0f;
constexpr float kOrbitSwingDegrees = 30.0f;
constexpr int kAnimationFrameMs = 80;
constexpr int kMaxAnimationFrames = 1000;

std::vector<Technique> shared_techniques() {
    std::vector<Technique> techniques;
    for (const TechniqueInfo& t : shader_techniques()) {
        techniques.push_back(t.id);
    }
    return techniques;
}

// The spec's values of `axis` (none when the spec does not name it).
const std::vector<int>& values_of(const SweepSpec& s, const ParameterAxis& axis) {
    static const std::vector<int> none;
    const auto found = s.axis_values.find(axis.name);
    return found == s.axis_values.end() ? none : found->second;
}

bool uses_height_lod(Technique t) {
    return technique_info(t).height_search != HeightSearch::none;
}

std::vector<std::string> height_lod_list(const SweepSpec& s) {
    std::vector<std::string> names;
    for (const HeightLod h : s.height_lods) {
        names.push_back(height_lod_info(h).name);
    }
    return names;
}

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string degrees(float elevation) {
    return fmt::format("{:g}\u00b0", elevation);
}

template <class T>
void check_unique(const std::vector<T>& values, const char* flag) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (std::find(values.begin(), values.begin() + i, values[i]) != values.begin() + i) {
            throw Error(fmt::format("{}: '{}' appears more than once", flag, values[i]));
        }
    }
}

void check_names(const std::vector<std::string>& values, const std::vector<std::string>& valid,
                 const char* flag, const char* what) {
    if (values.empty()) {
        throw Error(fmt::format("{}: the sweep needs at least one {} (one of: {})", flag, what,
                                fmt::join(valid, ", ")));
    }
    for (const std::string& v : values) {
        if (std::find(valid.begin(), valid.end(), v) == valid.end()) {
            throw Error(fmt::format("{}: unknown {} '{}' (expected one of: {})", flag, what, v,
                                    fmt::join(valid, ", ")));
        }
    }
    check_unique(values, flag);
}

void check_axis(const SweepSpec& s, const ParameterAxis& axis) {
    const std::string flag = fmt::format("--{}", axis.name);
    const std::vector<int>& values = values_of(s, axis);
    const bool needed = std::any_of(s.techniques.begin(), s.techniques.end(),
                                    [&](Technique t) { return reads(axis, t); });
    if (needed && values.empty()) {
        throw Error(fmt::format("{}: the sweep needs at least one value for {}", flag,
                                axis_readers(axis, ", ", " and ")));
    }
    const auto [min, max] = axis_range(axis);
    for (const int v : values) {
        if (v < min || v > max) {
            throw Error(
                fmt::format("{}: expected integers in [{}, {}], got {}", flag, min, max, v));
        }
    }
    check_unique(values, flag.c_str());
}

// The scene of one view; the technique and its parameter are set per variant.
SceneDescription view_description(const SweepSpec& spec, const SweepMaterial& material,
                                  const std::string& mesh, float elevation) {
    SceneDescription d;
    d.material = material.source;
    d.mesh = mesh;
    d.depth_scale = spec.depth_scale;
    d.width = spec.width;
    d.height = spec.height;
    d.camera.yaw_deg = spec.yaw;
    d.camera.pitch_deg = elevation;
    d.camera.distance = spec.distance;
    d.light.angular_radius_deg = spec.light_radius;
    d.pixel_depth_offset = spec.pixel_depth_offset;
    return d;
}

// The variant's axis values on the scene's defaults: an axis the variant does not name (a
// shadows variant names none) is at its parameters' defaults, not at the previous variant's.
void set_variant(SceneDescription& d, const SweepVariant& v) {
    d.technique = v.technique;
    d.shadows = v.shadows;
    d.shadow_method = v.shadow_method;
    for (const ParameterAxis& axis : parameter_axes()) {
        for (const TechniqueParameter* p : axis_parameters(axis)) {
            set_parameter_value(*p, d, parameter_default(*p));
        }
    }
    for (const AxisValue& a : v.values) {
        set_axis_value(*a.axis, d, a.value);
    }
    d.height_lod = v.height_lod;
}

// The baked data kinds the variants read (scene_data_kinds of each).
DataKinds variants_data_kinds(const std::vector<SweepVariant>& variants) {
    DataKinds kinds = 0;
    for (const SweepVariant& v : variants) {
        SceneDescription d;
        set_variant(d, v);
        kinds |= scene_data_kinds(d);
    }
    return kinds;
}

// "bricks_sphere_e15": the prefix of every image of one view.
// A several-shape mesh's name ("plane+sphere@0:0:0:0.5") and a material file's stem may have
// characters that a file name or a relative link should not: all but letters, digits, '.', '_'
// and '-' become '-' ("plane-sphere-0-0-0-0.5").
std::string file_safe(std::string name) {
    std::replace_if(
        name.begin(), name.end(),
        [](unsigned char c) { return !std::isalnum(c) && c != '.' && c != '_' && c != '-'; }, '-');
    return name;
}

// SweepRow::baked_bytes and bake_seconds of the variant the scene describes now.
void add_baked_cost(const Scene& scene, SweepRow& row) {
    const DataKinds kinds = scene_data_kinds(scene.description);
    for (const DataKindInfo& kind : all_data_kinds()) {
        const std::shared_ptr<const BakedTextures>& data = scene.baked[std::size_t(kind.id)];
        if ((kinds & data_kind_bit(kind.id)) == 0 || !data) {
            continue;
        }
        row.baked_bytes += gpu_bytes(*data);
        row.bake_seconds = add_bake_seconds(row.bake_seconds, data->cost.seconds);
    }
}

std::string view_stem(const std::string& material, const std::string& mesh, float elevation) {
    return fmt::format("{}_{}_e{:g}", file_safe(material), file_safe(mesh), elevation);
}

std::string variant_stem(const SweepVariant& v) {
    std::string parameter = v.parameter;
    std::erase(parameter, '=');
    std::replace(parameter.begin(), parameter.end(), ' ', '_');  // "layers32_lodminor"
    return std::string(technique_info(v.technique).name) +
           (parameter.empty() ? "" : "_" + parameter);
}

// One self-overwriting status line: "[ 37/420] pom layers=32 bricks/sphere 15°  ETA 12 s".
class ProgressLine {
  public:
    ProgressLine(std::FILE* out, int total) : out_(out), total_(total) {}
    ~ProgressLine() { clear(); }
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    // Announces the next step; the ETA assumes the remaining steps take the average so far.
    void step(const std::string& what) { show(what, started_++); }
    // Announces work that is not a step of its own (a truth build).
    void note(const std::string& what) { show(what, started_); }

    void clear() {
        if (out_ && width_ > 0) {
            std::fprintf(out_, "\r%*s\r", width_, "");
            std::fflush(out_);
            width_ = 0;
        }
    }

  private:
    void show(const std::string& what, int done) {
        if (!out_) {
            return;
        }
        const int digits = int(std::to_string(total_).size());
        std::string line =
            fmt::format("[{:>{}}/{}] {}", std::min(done + 1, total_), digits, total_, what);
        if (done > 0) {
            const double eta = seconds_since(start_) / done * (total_ - done);
            line += fmt::format("  ETA {:.0f} s", eta);
        }
        const int width = int(line.size());
        std::fprintf(out_, "\r%-*s", std::max(width, width_), line.c_str());
        std::fflush(out_);
        width_ = std::max(width, width_);
    }

    std::FILE* out_;
    int total_;
    int started_ = 0;
    int width_ = 0;
    Clock::time_point start_ = Clock::now();
};

int value_sum(const SweepVariant& v) {
    int sum = 0;
    for (const AxisValue& a : v.values) {
        sum += a.value;
    }
    return sum;
}

// For the animation: the technique's variant with its largest parameter value (the best it
// can do in the sweep), or its only variant.
std::vector<SweepVariant> representative_variants(const SweepSpec& spec,
                                                  const std::vector<SweepVariant>& variants) {
    std::vector<SweepVariant> chosen;
    for (const Technique t : spec.techniques) {
        const SweepVariant* best = nullptr;
        for (const SweepVariant& v : variants) {
            if (v.technique == t && (!best || value_sum(v) > value_sum(*best))) {
                best = &v;
            }
        }
        chosen.push_back(*best);
    }
    return chosen;
}

// The orbit: frame i of n looks from yaw + swing * sin(2 pi i / n). Returns the frames as
// written (display-encoded), for the shimmer metric.
template <class Render>
std::vector<ImageF> render_orbit(Scene& scene, const SweepSpec& spec,
                                 const std::filesystem::path& file, const std::string& label,
                                 ProgressLine& progress, Render render) {
    std::vector<ImageF> frames;
    for (int i = 0; i < spec.animation_frames; ++i) {
        progress.step(fmt::format("animation {} frame {}", label, i + 1));
        const float phase =
            2.0f * std::numbers::pi_v<float> * float(i) / float(spec.animation_frames);
        scene.description.camera.yaw_deg = spec.yaw + kOrbitSwingDegrees * std::sin(phase);
        frames.push_back(color_for_display(render(scene)));
    }
    save_animated_webp(file, frames, kAnimationFrameMs);
    return frames;
}

void render_animations(Scene& scene, const TruthScene& truth, const SweepSpec& spec,
                       const std::vector<SweepVariant>& variants, FrameRenderer& renderer,
                       const std::filesystem::path& anim_dir, ProgressLine& progress,
                       SweepResult& result) {
    scene.description.width = spec.animation_width;
    scene.description.height = spec.animation_height;
    scene.description.camera.pitch_deg = kShowcaseElevation;
    const std::vector<ImageF> truth_frames =
        render_orbit(scene, spec, anim_dir / "truth.webp", "truth", progress,
                     [&](const Scene& s) { return render_truth(s, truth, {spec.truth_spp}); });
    result.animations.push_back({"truth", "", "truth.webp", mean_frame_change(truth_frames), 0.0});
    for (const SweepVariant& v : representative_variants(spec, variants)) {
        set_variant(scene.description, v);
        const std::string file = variant_stem(v) + ".webp";
        const std::string name = technique_info(v.technique).name;
        const std::vector<ImageF> frames =
            render_orbit(scene, spec, anim_dir / file, variant_name(name, v.parameter), progress,
                         [&](const Scene& s) { return renderer.render(s); });
        result.animations.push_back(
            {name, v.parameter, file, mean_frame_change(frames), shimmer(frames, truth_frames)});
    }
}

}  // namespace

double add_bake_seconds(double total, double seconds) {
    return total < 0.0 || seconds < 0.0 ? -1.0 : total + seconds;
}

std::vector<SweepMaterial> sweep_materials(const SweepSpec& spec) {
    std::vector<SweepMaterial> materials;
    for (const std::string& name : spec.materials) {
        SweepMaterial m{name, {}};
        m.source.builtin = name;
        m.source.builtin_size = spec.material_size;
        materials.push_back(m);
    }
    for (const MaterialSource& source : spec.material_files) {
        materials.push_back({material_source_name(source), source});
    }
    return materials;
}

SweepSpec quick_sweep() {
    SweepSpec s;
    s.techniques = shared_techniques();
    s.materials = {"bricks", "spikes", "grates"};
    s.meshes = {"plane", "sphere"};
    s.elevations = {90, 60, 30, 15, 5};
    for (const ParameterAxis& axis : parameter_axes()) {
        s.axis_values[axis.name] = axis.quick_sweep;
    }
    s.height_lods = {kDefaultHeightLod};
    s.width = 320;
    s.height = 180;
    s.material_size = 128;
    s.animation_frames = 24;
    // 2 x 2 rays: 2.5x the 1-ray truth frame's time, within 35-43 dB PSNR of 8 x 8 on the
    // quick materials (docs/truth.md has the tables).
    s.truth_spp = 2;
    // A table that bakes in seconds (the default takes ~40 s per material on 2 cores).
    s.vdm_layout.size = 64;
    s.vdm_layout.azimuth_count = 16;
    s.vdm_layout.curvature_count = 8;
    s.vdm_compress.rank = 16;
    return s;
}

SweepSpec full_sweep() {
    SweepSpec s;
    s.techniques = shared_techniques();
    s.materials = builtin_material_names();
    s.meshes = mesh_names();
    s.meshes.push_back("plane+sphere@0:0:0:0.5");  // shapes that meet: part_mismatch
    s.elevations = {90, 60, 30, 15, 5};
    for (const ParameterAxis& axis : parameter_axes()) {
        s.axis_values[axis.name] = axis.full_sweep;
    }
    s.height_lods = {kDefaultHeightLod};
    s.width = 640;
    s.height = 360;
    s.material_size = 256;
    s.animation_frames = 48;
    // 3 x 3 rays: 4.5x the 1-ray time, within 42-49 dB of 8 x 8: the reference's own error
    // stays under 2 % of the techniques' (22-25 dB against it).
    s.truth_spp = 3;
    return s;
}

std::string sweep_readers_of(DataKind k) {
    return k == DataKind::horizon ? "--shadow-methods horizon" : technique_names_reading(k);
}

namespace {

// A table file holds one material's baked data and is read for every view, so the sweep must
// measure that material alone, and some variant must read the table (scene_data_kinds).
void check_table_files(const SweepSpec& s) {
    if (std::all_of(s.table_files.begin(), s.table_files.end(),
                    [](const std::filesystem::path& file) { return file.empty(); })) {
        return;
    }
    const std::vector<SweepMaterial> materials = sweep_materials(s);
    const DataKinds read = variants_data_kinds(sweep_variants(s));
    for (const DataKindInfo& kind : all_data_kinds()) {
        const std::filesystem::path& file = s.table_files[std::size_t(kind.id)];
        if (file.empty()) {
            continue;
        }
        const std::string flag = table_flag(kind);
        if (!std::filesystem::is_regular_file(file)) {
            throw Error(fmt::format("{}: no such file '{}'", flag, file.string()));
        }
        if (materials.size() != 1) {
            std::vector<std::string> names;
            for (const SweepMaterial& m : materials) {
                names.push_back(m.name);
            }
            throw Error(fmt::format(
                "{}: a table holds one material's data, and the sweep measures {} ({}): name "
                "its material alone with --materials or --material",
                flag, materials.size(), fmt::join(names, ", ")));
        }
        if ((read & data_kind_bit(kind.id)) == 0) {
            throw Error(fmt::format("{}: no variant of the sweep reads it (it is read by {})", flag,
                                    sweep_readers_of(kind.id)));
        }
    }
}

}  // namespace

void validate(const SweepSpec& s) {
    if (s.techniques.empty()) {
        throw Error("--techniques: the sweep needs at least one technique (one of: " +
                    technique_names() + ")");
    }
    for (const Technique t : s.techniques) {
        if (!technique_info(t).shared_shader) {
            throw Error(fmt::format(
                "--techniques: '{}' is the reference every technique is measured against, not "
                "one of them",
                technique_info(t).name));
        }
    }
    std::vector<std::string> technique_list;
    for (const Technique t : s.techniques) {
        technique_list.push_back(technique_info(t).name);
    }
    check_unique(technique_list, "--techniques");
    if (!s.materials.empty() || s.material_files.empty()) {
        check_names(s.materials, builtin_material_names(), "--materials", "built-in material");
    }
    std::vector<std::string> names;
    for (const SweepMaterial& m : sweep_materials(s)) {
        if (!m.source.albedo.empty()) {
            for (const std::string& file : {m.source.albedo, m.source.height}) {
                if (!file.empty() && !std::filesystem::is_regular_file(file)) {
                    throw Error(fmt::format("{}: no such file '{}'",
                                            file == m.source.albedo ? "--material" : "--height-map",
                                            file));
                }
            }
        }
        if (std::find(names.begin(), names.end(), m.name) != names.end()) {
            throw Error(fmt::format(
                "--material: two materials are named '{}' (a file is named by its stem; rename "
                "one)",
                m.name));
        }
        names.push_back(m.name);
    }
    if (s.meshes.empty()) {
        throw Error("--meshes: the sweep needs at least one mesh (" + mesh_name_grammar() + ")");
    }
    for (const std::string& mesh : s.meshes) {
        try {
            parse_mesh_parts(mesh);
        } catch (const Error& e) {
            throw Error(std::string("--meshes: ") + e.what());
        }
    }
    check_unique(s.meshes, "--meshes");
    if (s.elevations.empty()) {
        throw Error("--elevations: the sweep needs at least one elevation in (0, 90] degrees");
    }
    for (const float e : s.elevations) {
        if (!(e > 0.0f && e <= 90.0f)) {
            throw Error(fmt::format("--elevations: expected degrees in (0, 90], got {:g}", e));
        }
    }
    check_unique(s.elevations, "--elevations");
    for (const ParameterAxis& axis : parameter_axes()) {
        check_axis(s, axis);
    }
    if (std::any_of(s.techniques.begin(), s.techniques.end(), uses_height_lod) &&
        s.height_lods.empty()) {
        throw Error("--height-lods: the sweep needs at least one policy (one of: " +
                    height_lod_names() + ")");
    }
    check_unique(height_lod_list(s), "--height-lods");
    check_unique(shadow_method_list(s), "--shadow-methods");
    if (!(std::isfinite(s.yaw))) {
        throw Error("--yaw: expected a finite number of degrees");
    }
    if (!(std::isfinite(s.distance) && s.distance > 0.0f)) {
        throw Error(fmt::format("--distance: expected a positive number, got {:g}", s.distance));
    }
    if (s.truth_spp < 1 || s.truth_spp > kMaxTruthSpp) {
        throw Error(fmt::format("--truth-spp: expected an integer in [1, {}], got {}", kMaxTruthSpp,
                                s.truth_spp));
    }
    if (s.animation_frames < 0 || s.animation_frames > kMaxAnimationFrames) {
        throw Error(fmt::format("--animation-frames: expected an integer in [0, {}], got {}",
                                kMaxAnimationFrames, s.animation_frames));
    }
    check_table_files(s);
    // Size, depth scale and material size: the scene's own checks, which name the same flags.
    for (const SweepMaterial& m : sweep_materials(s)) {
        parallax::validate(view_description(s, m, s.meshes[0], s.elevations[0]));
    }
}

namespace {

nlohmann::json material_files_json(const SweepSpec& s) {
    nlohmann::json files = nlohmann::json::array();
    for (const MaterialSource& m : s.material_files) {
        files.push_back(material_file_json(m));
    }
    return files;
}

// The table files given, by kind name: {"vdm": "bricks.vdm"}.
nlohmann::json table_files_json(const SweepSpec& s) {
    nlohmann::json files = nlohmann::json::object();
    for (const DataKindInfo& kind : all_data_kinds()) {
        const std::filesystem::path& file = s.table_files[std::size_t(kind.id)];
        if (!file.empty()) {
            files[kind.name] = file.string();
        }
    }
    return files;
}

}  // namespace

nlohmann::json sweep_to_json(const SweepSpec& s) {
    std::vector<std::string> techniques;
    for (const Technique t : s.techniques) {
        techniques.push_back(technique_info(t).name);
    }
    nlohmann::json json = {
        {"techniques", techniques},
        {"materials", s.materials},
        {"material_files", material_files_json(s)},
        {"meshes", s.meshes},
        {"elevations", s.elevations},
        {"height_lods", height_lod_list(s)},
        {"shadow_methods", shadow_method_list(s)},
        {"size", {s.width, s.height}},
        {"yaw", s.yaw},
        {"distance", s.distance},
        {"depth_scale", s.depth_scale},
        {"light_radius", s.light_radius},
        {"pixel_depth_offset", s.pixel_depth_offset},
        {"material_size", s.material_size},
        {"animation_frames", s.animation_frames},
        {"animation_size", {s.animation_width, s.animation_height}},
        {"backend", backend_name(s.backend)},
        {"truth_spp", s.truth_spp},
        {"table_files", table_files_json(s)},
        {"vdm_table",
         {{"size", s.vdm_layout.size},
          {"polar_count", s.vdm_layout.polar_count},
          {"azimuth_count", s.vdm_layout.azimuth_count},
          {"curvature_count", s.vdm_layout.curvature_count},
          {"max_polar_degrees", s.vdm_layout.max_polar * 180.0 / std::numbers::pi},
          {"max_curvature", s.vdm_layout.max_curvature},
          {"rank", s.vdm_compress.rank},
          {"silhouette_rank", s.vdm_compress.silhouette_rank},
          {"refit_passes", s.vdm_compress.refit_passes}}}};
    if (!s.table_files[std::size_t(DataKind::vdm)].empty()) {
        json.erase("vdm_table");  // the file's own layout and compression were read
    }
    for (const ParameterAxis& axis : parameter_axes()) {
        json[axis.name] = values_of(s, axis);
    }
    return json;
}

std::vector<std::string> shadow_method_list(const SweepSpec& s) {
    std::vector<std::string> names;
    for (const ShadowMethod m : s.shadow_methods) {
        names.push_back(shadow_method_name(m));
    }
    return names;
}

std::vector<SweepVariant> sweep_variants(const SweepSpec& spec) {
    std::vector<SweepVariant> variants;
    // The policy joins the parameter only where the sweep is not the default policy alone, so
    // the presets' variant names and files stay as they were.
    const bool name_policy = spec.height_lods != std::vector<HeightLod>{kDefaultHeightLod};
    const auto with_policies = [&](Technique t, const std::vector<AxisValue>& values) {
        std::string parameter;
        for (const AxisValue& a : values) {
            if (a.axis->is_switch && a.value == 0) {
                continue;
            }
            parameter +=
                fmt::format("{}{}={}", parameter.empty() ? "" : " ", a.axis->name, a.value);
        }
        if (!uses_height_lod(t)) {
            variants.push_back({t, values, parameter});
            return;
        }
        for (const HeightLod h : spec.height_lods) {
            const std::string lod =
                name_policy ? std::string("lod=") + height_lod_info(h).name : "";
            const std::string space = parameter.empty() || lod.empty() ? "" : " ";
            variants.push_back({t, values, parameter + space + lod, false, h});
        }
    };
    const auto measures = [&](ShadowMethod m) {
        return std::find(spec.shadow_methods.begin(), spec.shadow_methods.end(), m) !=
               spec.shadow_methods.end();
    };
    for (const Technique t : spec.techniques) {
        // Every combination of the values of the axes it reads (relief and secant read two).
        std::vector<std::vector<AxisValue>> combinations = {{}};
        for (const ParameterAxis& axis : parameter_axes()) {
            if (!reads(axis, t)) {
                continue;
            }
            std::vector<std::vector<AxisValue>> longer;
            for (const std::vector<AxisValue>& c : combinations) {
                for (const int n : values_of(spec, axis)) {
                    longer.push_back(c);
                    longer.back().push_back({&axis, n});
                }
            }
            combinations = std::move(longer);
        }
        for (const std::vector<AxisValue>& values : combinations) {
            with_policies(t, values);
        }
        // Its own shadow method, in shared code.
        if (measures(ShadowMethod::own) && technique_info(t).shadow != nullptr) {
            variants.push_back({t, {}, shadows_parameter(), true});
            // And with each switch it reads turned on, where the sweep turns it on: pom with
            // silhouettes and shadows together ("pom shadows silhouettes=1").
            for (const ParameterAxis& axis : parameter_axes()) {
                const std::vector<int>& values = values_of(spec, axis);
                if (axis.is_switch && reads(axis, t) &&
                    std::find(values.begin(), values.end(), 1) != values.end()) {
                    variants.push_back({t, {{&axis, 1}}, shadows_parameter(&axis), true});
                }
            }
        }
        if (measures(ShadowMethod::horizon)) {
            variants.push_back({t,
                                {},
                                horizon_shadows_parameter(),
                                true,
                                kDefaultHeightLod,
                                ShadowMethod::horizon});
        }
    }
    return variants;
}

std::string horizon_shadows_parameter() {
    return "shadows horizon";
}

std::string variant_name(const std::string& technique, const std::string& parameter) {
    return parameter.empty() ? technique : technique + " " + parameter;
}

std::string shadows_parameter(const ParameterAxis* switched_on) {
    return switched_on ? fmt::format("shadows {}=1", switched_on->name) : "shadows";
}

SweepResult run_sweep(const SweepSpec& spec, const std::filesystem::path& report_dir,
                      std::FILE* progress_out) {
    validate(spec);
    const Clock::time_point start = Clock::now();
    BakeSettings bake;
    bake.vdm_bake.layout = spec.vdm_layout;
    bake.vdm_compress = spec.vdm_compress;
    bake.table_files = spec.table_files;
    bake.log = nullptr;  // the sweep's own progress line is showing
    FrameRenderer renderer(spec.backend, {}, bake);
    const std::filesystem::path image_dir = report_dir / "images";
    const std::filesystem::path anim_dir = report_dir / "anim";
    std::filesystem::create_directories(image_dir);
    if (spec.animation_frames > 0) {
        std::filesystem::create_directories(anim_dir);
    }
    const std::vector<SweepVariant> variants = sweep_variants(spec);
    const std::vector<SweepMaterial> materials = sweep_materials(spec);
    const int views = int(materials.size() * spec.meshes.size() * spec.elevations.size());
    const int animation_steps = spec.animation_frames * int(spec.techniques.size() + 1);
    ProgressLine progress(progress_out, views * int(variants.size() + 1) + animation_steps);

    SweepResult result;
    result.renderer = renderer.describe();
    result.showcase = materials[0].name + "/" + spec.meshes[0] + " " + degrees(kShowcaseElevation);
    const DataKinds baked_kinds = variants_data_kinds(variants);  // attached once per surface
    const bool any_shadows = std::any_of(variants.begin(), variants.end(),
                                         [](const SweepVariant& v) { return v.shadows; });
    for (const SweepMaterial& material : materials) {
        for (const std::string& mesh : spec.meshes) {
            const std::string surface = material.name + "/" + mesh;
            Scene scene = build_scene(view_description(spec, material, mesh, spec.elevations[0]));
            if (baked_kinds != 0) {
                progress.note("baked data of " + material.name +
                              " (baked once, then from the cache)");
                renderer.attach_baked_data(scene, baked_kinds);
            }
            progress.note("building truth " + surface);
            const Clock::time_point build_start = Clock::now();
            const TruthScene truth(scene);
            result.truth_build_seconds += seconds_since(build_start);
            const glm::ivec2 texels(scene.material.rgba.width, scene.material.rgba.height);

            for (const float elevation : spec.elevations) {
                const std::string view = surface + " " + degrees(elevation);
                const std::string stem = view_stem(material.name, mesh, elevation);
                scene.description = view_description(spec, material, mesh, elevation);
                progress.step("truth " + view);
                const TruthRenderOptions truth_render{spec.truth_spp};
                const Frame truth_frame = render_truth(scene, truth, truth_render);
                const std::string truth_image = stem + "_truth.png";
                save_png(image_dir / truth_image, color_for_display(truth_frame));
                Frame shadowed_truth;  // shadow rays in the colour, for the "shadows" variants
                const std::string shadowed_truth_image = stem + "_truth_shadows.png";
                if (any_shadows) {
                    scene.description.shadows = true;
                    shadowed_truth = render_truth(scene, truth, truth_render);
                    scene.description.shadows = false;
                    save_png(image_dir / shadowed_truth_image, color_for_display(shadowed_truth));
                }

                for (const SweepVariant& v : variants) {
                    const std::string name = technique_info(v.technique).name;
                    progress.step(variant_name(name, v.parameter) + " " + view);
                    set_variant(scene.description, v);
                    const Frame frame = renderer.render(scene);
                    PixelErrors errors;
                    SweepRow row{
                        material.name,
                        mesh,
                        elevation,
                        name,
                        v.parameter,
                        uses_height_lod(v.technique) ? height_lod_info(v.height_lod).name : "",
                        backend_name(spec.backend),
                        compare_frames(frame, v.shadows ? shadowed_truth : truth_frame, texels,
                                       &errors),
                        stem + "_" + variant_stem(v) + ".png",
                        v.shadows ? shadowed_truth_image : truth_image,
                        stem + "_" + variant_stem(v) + "_heat.png",
                        spec.truth_spp};
                    add_baked_cost(scene, row);
                    save_png(image_dir / row.image, color_for_display(frame));
                    save_png(image_dir / row.heatmap_image, uv_error_heatmap(errors));
                    result.rows.push_back(std::move(row));
                }
            }
            if (spec.animation_frames > 0 && result.animations.empty()) {
                render_animations(scene, truth, spec, variants, renderer, anim_dir, progress,
                                  result);
            }
        }
    }
    progress.clear();
    result.total_seconds = seconds_since(start);
    return result;
}

}  // namespace parallax
