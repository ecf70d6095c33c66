#include "bake_kinds.hpp"

#include <memory>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "core/error.hpp"

namespace parallax::cli {
namespace {

struct VdmFlags {
    VdmLayout layout;
    float max_polar_deg = 80.0f;
    int density = 1;
    int silhouette_steps = 6;
    int rank = 32;
    int silhouette_rank = 8;
    std::string quantization = "unorm8";
    int refit_passes = 0;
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

std::function<void(BakeSettings&, bool)> add_vdm_flags(CLI::App& vdm) {
    auto flags = std::make_shared<VdmFlags>();
    // Not --size: that is an image's WxH in every other command (issue 14, one CLI grammar).
    vdm.add_option("--table-size", flags->layout.size, "Table texels per side (ray origins)")
        ->capture_default_str();
    vdm.add_option("--polar", flags->layout.polar_count, "Polar angle samples, 0 to --max-polar")
        ->capture_default_str();
    vdm.add_option("--azimuths", flags->layout.azimuth_count, "Azimuth samples around 360°")
        ->capture_default_str();
    vdm.add_option("--curvatures", flags->layout.curvature_count,
                   "Curvature samples (even; zero is one of them)")
        ->capture_default_str();
    vdm.add_option("--max-polar", flags->max_polar_deg,
                   "Largest polar sample, degrees from the normal; steeper views reuse it")
        ->capture_default_str();
    vdm.add_option("--max-curvature", flags->layout.max_curvature,
                   "Curvature range, 1/uv units (convex positive): samples span about "
                   "-max .. +max")
        ->capture_default_str();
    vdm.add_option("--density", flags->density, "Micro-mesh vertices per table texel")
        ->capture_default_str();
    vdm.add_option("--silhouette-steps", flags->silhouette_steps,
                   "Bisection steps of the maximal polar angle")
        ->capture_default_str();
    vdm.add_option("--rank", flags->rank, "SVD components of the table (multiple of 4)")
        ->capture_default_str();
    vdm.add_option("--silhouette-rank", flags->silhouette_rank,
                   "SVD components of the maximal-polar-angle map (multiple of 4)")
        ->capture_default_str();
    vdm.add_option("--quantization", flags->quantization, "float16 or unorm8")
        ->capture_default_str();
    vdm.add_option("--refit-passes", flags->refit_passes,
                   "Passes that refit the no-hit entries to the factorization and factorize "
                   "again (at most 32): less error at the hits, one more SVD each "
                   "(docs/techniques/vdm_compression.md)")
        ->capture_default_str();
    return [flags](BakeSettings& settings, bool to_cache) {
        if (!(flags->max_polar_deg > 0.0f && flags->max_polar_deg <= 89.0f)) {
            throw Error(fmt::format("--max-polar: expected degrees in (0, 89], got {:g}",
                                    flags->max_polar_deg));
        }
        if (!(flags->density >= 1 && flags->density <= 8)) {
            throw Error(fmt::format("--density: expected 1 to 8, got {}", flags->density));
        }
        VdmBakeOptions& bake = settings.vdm_bake;
        bake.layout = flags->layout;
        bake.layout.max_polar = flags->max_polar_deg * 3.14159265f / 180.0f;
        bake.vertices_per_texel = flags->density;
        bake.silhouette_steps = flags->silhouette_steps;
        settings.vdm_compress.rank = flags->rank;
        settings.vdm_compress.silhouette_rank = flags->silhouette_rank;
        settings.vdm_compress.quantization = parse_quantization(flags->quantization);
        settings.vdm_compress.refit_passes = flags->refit_passes;
        validate(bake.layout);
        // Checked before the bake, which takes a while, rather than by compress_vdm after it.
        for (const auto& [rank, flag] : {std::pair{flags->rank, "--rank"},
                                         std::pair{flags->silhouette_rank, "--silhouette-rank"}}) {
            if (rank < 4 || rank % 4 != 0 || rank > 4 * shader::MAX_VDM_GROUPS) {
                throw Error(fmt::format("{}: expected a multiple of 4 in [4, {}], got {}", flag,
                                        4 * shader::MAX_VDM_GROUPS, rank));
            }
        }
        if (flags->refit_passes < 0 || flags->refit_passes > kMaxVdmRefitPasses) {
            throw Error(fmt::format("--refit-passes: expected 0 to {}, got {}", kMaxVdmRefitPasses,
                                    flags->refit_passes));
        }
        // The cache is keyed by the layout and the compression; it holds default-density bakes.
        if (to_cache && (flags->density != 1 || flags->silhouette_steps != 6)) {
            throw Error(
                "--density and --silhouette-steps other than 1 and 6 need --out: the "
                "cache that render reads holds bakes at the defaults");
        }
    };
}

std::function<void(BakeSettings&, bool)> add_distance_flags(CLI::App& distance) {
    auto slices = std::make_shared<int>(DistanceBakeOptions{}.slices);
    distance
        .add_option("--slices", *slices,
                    "Voxel layers over the shell's depth (2 to 256); the volume has the "
                    "material's texels per layer")
        ->capture_default_str();
    return [slices](BakeSettings& settings, bool /*to_cache*/) {
        if (*slices < 2 || *slices > 256) {
            throw Error(fmt::format("--slices: expected 2 to 256, got {}", *slices));
        }
        settings.distance_bake.slices = *slices;
    };
}

std::function<void(BakeSettings&, bool)> add_horizon_flags(CLI::App& horizon) {
    auto azimuths = std::make_shared<int>(HorizonBakeOptions{}.azimuths);
    horizon
        .add_option("--azimuths", *azimuths,
                    "Azimuths around 360°, a multiple of 4 in [4, 32] (one texture layer per 4; "
                    "render reads the cache's at the default)")
        ->capture_default_str();
    return [azimuths](BakeSettings& settings, bool /*to_cache*/) {
        check_horizon_azimuths(*azimuths, "--azimuths");
        settings.horizon_bake.azimuths = *azimuths;
    };
}

// A kind whose bake has no settings of its own.
std::function<void(BakeSettings&, bool)> add_no_flags(CLI::App& /*sub*/) {
    return [](BakeSettings& /*settings*/, bool /*to_cache*/) {};
}

const BakeKindCommand kCommands[] = {
    {DataKind::vdm,
     "Bake the view-dependent displacement table of a material (Wang et al. 2003): rays cast "
     "with Embree over its height field bent to each curvature, then compressed (SVD)",
     true, add_vdm_flags},
    {DataKind::distance,
     "Bake the distance volume that sphere-trace steps through (Donnelly 2005): the exact "
     "Euclidean distance to a hull of the bilinear height field, per voxel over (u, v, height), "
     "tiling, in linear time (Felzenszwalb & Huttenlocher 2012)",
     true, add_distance_flags},
    {DataKind::maxmip,
     "Bake the max pyramid that maxmip walks (Tevs et al. 2008): each bilinear cell's four "
     "corners, then per level the largest height under each node, tiling, exact, in linear "
     "time; one pyramid serves every depth scale",
     false, add_no_flags},
    {DataKind::cone,
     "Bake the cone map that cone steps through (Dummer 2006, robust as in Bán et al. 2024): per "
     "bilinear cell its largest corner and the widest cone the bilinear field never enters, "
     "exact, tiling, by a branch-and-bound over the max pyramid; one map serves every depth scale",
     false, add_no_flags},
    {DataKind::relaxed_cone,
     "Bake the relaxed cone map that relaxed-cone steps through (Policarpo & Oliveira 2007): per "
     "bilinear cell its largest corner and the widest cone inside which no ray from above the cell "
     "comes out of the bilinear field, tiling, never wider than exact, by the cone map's "
     "branch-and-bound; one map serves every depth scale",
     false, add_no_flags},
    {DataKind::horizon,
     "Bake the horizon map that --shadows horizon reads with any technique (Max 1988; Sloan & "
     "Cohen 2000): per texel the bilinear height field's horizon elevation in K azimuths, exact "
     "along each (a quadratic per cell), tiling, 8 bits each; one map serves every depth scale",
     false, add_horizon_flags},
};

}  // namespace

std::span<const BakeKindCommand> bake_kind_commands() {
    return kCommands;
}

}  // namespace parallax::cli
