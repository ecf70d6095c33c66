// The evaluation sweep of `parallax compare` (issue 3): every chosen technique, at every value of
// its parameter, on every material, mesh and camera elevation, drawn on the CPU or the GPU and
// measured against the ray-traced truth of the same view. The runner writes each frame's PNG and
// uv-error heat map as it goes and returns one row of metrics per technique frame;
// src/eval/report.hpp turns the rows into results.csv, results.json and an HTML report.
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bake/vdm_compress.hpp"
#include "bake/vdm_table.hpp"
#include "core/backend.hpp"
#include "core/data_kinds.hpp"
#include "core/height_lod.hpp"
#include "core/scene.hpp"
#include "core/technique_parameters.hpp"
#include "core/techniques.hpp"
#include "eval/metrics.hpp"

namespace parallax {

struct SweepSpec {
    std::vector<Technique> techniques;   // shared-shader techniques only: truth is the reference
    std::vector<std::string> materials;  // built-in material names
    // The user's own texture sets (compare --material FILE [--height-map FILE]), measured after
    // the built-in ones, each named by its albedo file's stem (sweep_materials).
    std::vector<MaterialSource> material_files;
    std::vector<std::string> meshes;
    std::vector<float> elevations;  // camera pitch above the xz-plane, degrees in (0, 90]
    // By sweep axis (core/technique_parameters.hpp: "layers", "iterations"): the values every
    // technique that reads the axis runs at; each value sets every parameter of the axis.
    std::map<std::string, std::vector<int>> axis_values;
    // Height LOD policies: every variant of a technique with height fetches (HeightSearch other
    // than none) runs once per policy. The presets hold the default policy alone.
    std::vector<HeightLod> height_lods;
    // The shadow methods measured (compare --shadow-methods): `own` adds each technique's own
    // method's variants ("pom shadows"), `horizon` one variant per technique with the horizon
    // map's ("pom shadows horizon"), each against truth's shadow rays.
    std::vector<ShadowMethod> shadow_methods = {ShadowMethod::own, ShadowMethod::horizon};
    int width = 320;
    int height = 180;
    float yaw = 30.0f;  // camera azimuth, degrees (docs/conventions.md, OrbitCamera)
    float distance = 3.2f;
    float depth_scale = 0.05f;  // uv units
    // The scene's light's angular radius, degrees (Light::angular_radius_deg): 0 a point
    // direction; above, truth's shadows are soft and the shadow mismatch counts the penumbrae.
    float light_radius = 0.0f;
    // SceneDescription::pixel_depth_offset of every technique frame (truth needs none).
    bool pixel_depth_offset = true;
    int material_size = 128;   // texels per side of each built-in material
    int animation_frames = 0;  // orbit animation length; 0: none
    int animation_width = 240;
    int animation_height = 135;
    Backend backend = Backend::cpu;  // technique frames and their animations
    // Truth's colour from N x N rays per pixel (TruthRenderOptions::spp) in every truth frame
    // and the truth animation: what PSNR, SSIM and shimmer compare against. uv, coverage and
    // shadow metrics use the pixel-centre ray's AOVs whatever N.
    int truth_spp = 1;
    // vdm's table, one per material, from the cache (baked on the first run): this layout with
    // the sweep's depth scale, and this compression.
    VdmLayout vdm_layout;
    VdmCompressOptions vdm_compress;
    // By DataKind (compare --<kind>-table FILE): a table from `parallax bake <kind>` to read
    // instead of the cache's, for the sweep's one material (a table holds one material's data,
    // at its size and the sweep's depth scale); empty: the cache's. Where the vdm file is
    // given, vdm_layout and vdm_compress are not used: the file's own are.
    std::array<std::filesystem::path, kDataKindCount> table_files;
};

// One material of the sweep: its name in the rows, the report and the image files, and where
// it comes from.
struct SweepMaterial {
    std::string name;  // a built-in's name, or the albedo file's stem
    MaterialSource source;
};
// The built-in materials, then the files, in order.
std::vector<SweepMaterial> sweep_materials(const SweepSpec& spec);

// What in a sweep reads data kind `k`, for messages: "cone" (its techniques), or
// "--shadow-methods horizon" for the horizon map.
std::string sweep_readers_of(DataKind k);

// Small enough for CI and the README's main job (docs/compare.md has its measured time).
SweepSpec quick_sweep();
// The sweep: every material and mesh, the full parameter ranges.
SweepSpec full_sweep();

// Throws parallax::Error naming the `compare` flag at fault: an empty axis that the chosen
// techniques use, truth or a repeated value in a list, an unknown material or mesh, no
// material at all, a material file that is not there, two materials of one name, an
// elevation outside (0, 90], or a size, depth or count out of range.
void validate(const SweepSpec& spec);
// The names of spec.shadow_methods ("own", "horizon"), in order.
std::vector<std::string> shadow_method_list(const SweepSpec& spec);
nlohmann::json sweep_to_json(const SweepSpec& spec);

// One value of one sweep axis.
struct AxisValue {
    const ParameterAxis* axis;
    int value;
};

// One technique at one value of each axis it reads; `parameter` is "layers=32", "iterations=4"
// (the values, space-separated, in table order), "shadows" (vdm with its own self-shadowing,
// measured against truth with shadow rays), "shadows horizon" (with the horizon map's) or ""
// for techniques without one; " lod=minor" is
// appended (or "lod=minor" is the parameter) when the sweep's height LOD policies are other
// than the default alone.
struct SweepVariant {
    Technique technique;
    std::vector<AxisValue> values;
    std::string parameter;
    bool shadows = false;
    HeightLod height_lod = kDefaultHeightLod;
    ShadowMethod shadow_method = ShadowMethod::own;
};
// Every variant of the sweep in a stable order: techniques as given, parameter values as given.
std::vector<SweepVariant> sweep_variants(const SweepSpec& spec);
// "pom layers=32", or "bump" for a technique without a parameter.
std::string variant_name(const std::string& technique, const std::string& parameter);
// A shadows variant's parameter: "shadows", or "shadows silhouettes=1" with a switch axis on.
std::string shadows_parameter(const ParameterAxis* switched_on = nullptr);
// The horizon map's shadows variant's parameter: "shadows horizon".
std::string horizon_shadows_parameter();

// One technique frame measured against its view's truth frame. File names are in the report's
// images/ folder.
struct SweepRow {
    std::string material;
    std::string mesh;
    float elevation = 0.0f;
    std::string technique;   // registry name
    std::string parameter;   // as SweepVariant::parameter
    std::string height_lod;  // the policy's name; "" for a technique without height fetches
    std::string backend;     // backend_name() of the renderer that drew the frame
    FrameMetrics metrics;    // wall_seconds: GPU frames include the read-back
    std::string image;
    std::string truth_image;  // with shadows for a "shadows" variant
    std::string heatmap_image;
    int truth_spp = 1;  // SweepSpec::truth_spp of the truth frame the colour was compared with
    // The baked data the variant reads (scene_data_kinds): its bytes on the GPU (gpu_bytes) and
    // its bakes' wall seconds, summed over kinds (BakeCost); 0 and 0 when it reads none,
    // seconds < 0 when any bake's time is unknown (a table file given).
    std::uint64_t baked_bytes = 0;
    double bake_seconds = 0.0;
};

// total + seconds for bake times where a negative one is unknown: unknown if either is.
double add_bake_seconds(double total, double seconds);

// An orbit animation of the showcase scene, a file in the report's anim/ folder.
struct SweepAnimation {
    std::string technique;  // registry name, or "truth"
    std::string parameter;
    std::string file;
    // src/eval/shimmer.hpp, display-encoded units: the animation's mean frame-to-frame change,
    // and that minus the truth animation's (0 for the truth itself).
    double mean_frame_change = 0.0;
    double shimmer = 0.0;
};

struct SweepResult {
    std::vector<SweepRow> rows;              // in sweep order: material, mesh, elevation, variant
    std::vector<SweepAnimation> animations;  // truth first; empty when animation_frames is 0
    std::string showcase;                    // "bricks/plane 30°": the animated scene
    std::string renderer;                    // "cpu", or "gpu (<GL_RENDERER>, <GL_VERSION>)"
    double truth_build_seconds = 0.0;        // all TruthScene builds together
    double total_seconds = 0.0;
};

// Runs the sweep, writing images into report_dir/images/ and animations into report_dir/anim/
// (both created). One TruthScene per material and mesh serves all its views and the animation;
// one truth frame per view serves every variant (and one with shadow rays the "shadows" ones). With
// the GPU backend one GpuRenderer, opened before any work (so a machine without OpenGL 4.5 fails at
// once), draws every technique frame and animation frame; the truth stays on the CPU. Progress goes
// to `progress` as one self-overwriting line (nullptr: silent), cleared at the end and on failure.
SweepResult run_sweep(const SweepSpec& spec, const std::filesystem::path& report_dir,
                      std::FILE* progress);

}  // namespace parallax
