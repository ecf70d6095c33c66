// The outputs of `parallax compare` from a finished sweep (docs/compare.md): results.csv (one
// row per technique frame), animations.csv (one row per orbit animation: its shimmer),
// results.json (the sweep spec, the rows, the per-variant summary and the animations) and
// report/index.html, a self-contained page (inline CSS and SVG, no scripts, only
// relative links to the sweep's own images and animations): the summary, a recommendation and
// breakdowns by elevation, mesh and material (eval/report_breakdown.hpp), the cost/quality
// frontier, the self-shadowing figures, the animations and every view; a click on an image
// enlarges it (CSS :focus), a click elsewhere puts it back.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/sweep.hpp"

namespace parallax {

// "generator" of results.json: how `compare` recognises a folder it may replace.
inline constexpr const char* kCompareGenerator = "parallax compare";

// One technique variant aggregated over the views of the sweep: the mean over views of each
// per-frame metric (the uv metrics over views where both frames cover some pixel).
struct VariantSummary {
    std::string technique;
    std::string parameter;
    int views = 0;
    double uv_mean = 0.0;
    double uv_p95 = 0.0;
    double uv_over_1_texel = 0.0;
    double coverage_mismatch = 0.0;
    double color_psnr = 0.0;
    double color_ssim = 0.0;
    double mean_fetches = 0.0;
    double ms = 0.0;
    double baked_mb = 0.0;      // SweepRow::baked_bytes / 1e6, mean over the views
    double bake_seconds = 0.0;  // SweepRow::bake_seconds, mean; < 0: unknown in some view
    bool pareto = false;        // no other variant has both fewer fetches and less uv error
};

// Sorted by mean uv error, best first.
std::vector<VariantSummary> summarize(const std::vector<SweepRow>& rows);

// Writes out_dir/results.csv, animations.csv, results.json and report/index.html, each
// atomically; the images and animations the sweep wrote into out_dir/report/ must be there.
void write_report(const std::filesystem::path& out_dir, const SweepSpec& spec,
                  const SweepResult& result);

// The parts, for tests and other front ends.
std::string results_csv(const std::vector<SweepRow>& rows);
// One row per orbit animation: its mean frame change and shimmer (src/eval/shimmer.hpp).
std::string animations_csv(const SweepSpec& spec, const SweepResult& result);
nlohmann::json results_json(const SweepSpec& spec, const SweepResult& result);
std::string report_html(const SweepSpec& spec, const SweepResult& result);

}  // namespace parallax
