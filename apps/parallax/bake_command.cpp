// `parallax bake vdm`: the VDM table of a material (docs/techniques/vdm.md), baked with Embree,
// compressed, and written as a table file (or into the cache that `render --technique vdm`
// reads).
#include <cmath>
#include <cstdio>
#include <memory>

#include <fmt/format.h>

#include "bake/vdm_file.hpp"
#include "bake/vdm_source.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "core/procedural_materials.hpp"
#include "core/staged_files.hpp"

namespace parallax::cli {
namespace {

struct BakeVdmFlags {
    std::string material = "bricks";
    std::string height_map;
    bool depth_map = false;
    int material_size = 512;
    float depth_scale = 0.05f;
    VdmLayout layout;
    float max_polar_deg = 80.0f;
    int density = 1;
    int silhouette_steps = 6;
    int rank = 32;
    int silhouette_rank = 8;
    std::string quantization = "unorm8";
    std::string out;
    bool force = false;
};

VdmQuantization parse_quantization(const std::string& name) {
    if (name == "float16") {
        return VdmQuantization::float16;
    }
    if (name == "unorm8") {
        return VdmQuantization::unorm8;
    }
    throw Error("--quantization: expected float16 or unorm8, got '" + name + "'");
}

}  // namespace

Action add_bake_command(CLI::App& app) {
    auto flags = std::make_shared<BakeVdmFlags>();
    CLI::App* bake = app.add_subcommand("bake", "Precompute a technique's data (the VDM table)");
    bake->require_subcommand(1);
    CLI::App* vdm = bake->add_subcommand(
        "vdm",
        "Bake the view-dependent displacement table of a material (Wang et al. 2003): rays cast "
        "with Embree over its height field bent to each curvature, then compressed (SVD)");
    vdm->add_option("--material", flags->material,
                    "Built-in material or an image file (RGBA with height in A)")
        ->capture_default_str();
    vdm->add_option("--height-map", flags->height_map, "Height image for --material FILE");
    vdm->add_flag("--depth-map", flags->depth_map, "The height data stores depth: D = 1 - value");
    vdm->add_option("--material-size", flags->material_size, "Texels per side of a built-in")
        ->capture_default_str();
    vdm->add_option("--depth-scale", flags->depth_scale,
                    "Shell depth in uv units: the table is valid for this depth only")
        ->capture_default_str();
    vdm->add_option("--size", flags->layout.size, "Table texels per side (ray origins)")
        ->capture_default_str();
    vdm->add_option("--polar", flags->layout.polar_count, "Polar angle samples, 0 to --max-polar")
        ->capture_default_str();
    vdm->add_option("--azimuths", flags->layout.azimuth_count, "Azimuth samples around 360°")
        ->capture_default_str();
    vdm->add_option("--curvatures", flags->layout.curvature_count,
                    "Curvature samples (even; zero is one of them)")
        ->capture_default_str();
    vdm->add_option("--max-polar", flags->max_polar_deg,
                    "Largest polar sample, degrees from the normal; steeper views reuse it")
        ->capture_default_str();
    vdm->add_option("--max-curvature", flags->layout.max_curvature,
                    "Curvature range, 1/uv units (convex positive): samples span about "
                    "-max .. +max")
        ->capture_default_str();
    vdm->add_option("--density", flags->density, "Micro-mesh vertices per table texel")
        ->capture_default_str();
    vdm->add_option("--silhouette-steps", flags->silhouette_steps,
                    "Bisection steps of the maximal polar angle")
        ->capture_default_str();
    vdm->add_option("--rank", flags->rank, "SVD components of the table (multiple of 4)")
        ->capture_default_str();
    vdm->add_option("--silhouette-rank", flags->silhouette_rank,
                    "SVD components of the maximal-polar-angle map (multiple of 4)")
        ->capture_default_str();
    vdm->add_option("--quantization", flags->quantization, "float16 or unorm8")
        ->capture_default_str();
    vdm->add_option("--out", flags->out,
                    "Table file (.vdm); default: the cache that render --technique vdm reads");
    vdm->add_flag("--force", flags->force,
                  "Replace --out if it exists (also one that appears during the bake)");
    return [flags] {
        SceneDescription d;
        if (is_builtin_material(flags->material)) {
            d.material.builtin = flags->material;
            d.material.builtin_size = flags->material_size;
        } else {
            if (!std::filesystem::exists(flags->material)) {
                throw Error("--material: '" + flags->material +
                            "' is neither a built-in material nor an existing file");
            }
            d.material.albedo = flags->material;
            d.material.height = flags->height_map;
            d.material.height_is_depth = flags->depth_map;
        }
        d.depth_scale = flags->depth_scale;
        validate(d);
        if (!(flags->max_polar_deg > 0.0f && flags->max_polar_deg <= 89.0f)) {
            throw Error(fmt::format("--max-polar: expected degrees in (0, 89], got {:g}",
                                    flags->max_polar_deg));
        }
        if (!(flags->density >= 1 && flags->density <= 8)) {
            throw Error(fmt::format("--density: expected 1 to 8, got {}", flags->density));
        }
        VdmSourceOptions options;
        options.bake.layout = flags->layout;
        options.bake.layout.max_polar = flags->max_polar_deg * 3.14159265f / 180.0f;
        options.bake.layout.depth_scale = d.depth_scale;
        options.bake.vertices_per_texel = flags->density;
        options.bake.silhouette_steps = flags->silhouette_steps;
        options.compress.rank = flags->rank;
        options.compress.silhouette_rank = flags->silhouette_rank;
        options.compress.quantization = parse_quantization(flags->quantization);
        validate(options.bake.layout);
        // Checked before the bake, which takes a while, rather than by compress_vdm after it.
        for (const auto& [rank, flag] : {std::pair{flags->rank, "--rank"},
                                         std::pair{flags->silhouette_rank, "--silhouette-rank"}}) {
            if (rank < 4 || rank % 4 != 0 || rank > 4 * shader::MAX_VDM_GROUPS) {
                throw Error(fmt::format("{}: expected a multiple of 4 in [4, {}], got {}", flag,
                                        4 * shader::MAX_VDM_GROUPS, rank));
            }
        }

        const std::filesystem::path out =
            flags->out.empty() ? std::filesystem::path() : std::filesystem::path(flags->out);
        // The cache is keyed by the layout and the compression; it holds default-density bakes.
        if (out.empty() && (flags->density != 1 || flags->silhouette_steps != 6)) {
            throw Error(
                "--density and --silhouette-steps other than 1 and 6 need --out: the "
                "cache that render reads holds bakes at the defaults");
        }
        ProtectedInputs inputs;
        inputs.add(d.material.albedo);
        inputs.add(d.material.height);
        if (!out.empty()) {
            check_output_path(flags->out, ".vdm", "--out", inputs);
        }
        const Scene scene = build_scene(d);
        const std::filesystem::path target =
            out.empty() ? vdm_cache_path(scene.material.hash, options.bake.layout, options.compress)
                        : out;
        if (out.empty()) {
            std::filesystem::create_directories(target.parent_path());
        }
        // Existence (without --force) and writability are checked here, before the bake, and
        // again by the commit, which never replaces a file that appeared during the bake.
        StagedFiles staged(out.empty() || flags->force ? Replace::existing : Replace::never,
                           inputs);
        const std::filesystem::path temporary = staged.add(target, out.empty() ? "cache" : "--out");
        VdmBakeStats stats;
        const VdmCompressed table = bake_and_compress(scene, options, &stats);
        write_vdm_file(temporary, table, scene.material.hash, /*overwrite=*/true);
        staged.commit();
        std::printf(
            "vdm: %s, %d² texels x %d directions x %d curvatures, %lld rays in %.1f s "
            "(%.1f M rays/s), rank %d + %d, %.2f MB -> %s\n",
            scene.material.name.c_str(), table.layout.size,
            table.layout.polar_count * table.layout.azimuth_count, table.layout.curvature_count,
            static_cast<long long>(stats.rays), stats.seconds,
            double(stats.rays) / stats.seconds * 1e-6, table.rank, table.silhouette_rank,
            double(table.stored_bytes()) / 1e6, target.string().c_str());
    };
}

}  // namespace parallax::cli
