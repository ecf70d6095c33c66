// The report's answer to "which technique, where" (issue 14, item 4): the variants' mean uv
// error broken down by camera elevation, mesh and material, and a recommendation in words
// derived from those numbers. Both summarize subsets of the rows (eval/report.hpp), so each
// cell is the summary table's number restricted to one elevation, mesh or material.
#pragma once

#include <string>
#include <vector>

#include "eval/sweep.hpp"

namespace parallax {

// A variant whose uv error is within this factor of the best one's counts as as good, for the
// cheaper pick of the recommendation: 25 % is about what separates the summary's neighbours
// on the frontier, and below what a single view's noise moves.
inline constexpr double kAsGoodFactor = 1.25;

// Per elevation, from the highest: the variant with the least mean uv error there, and the one
// with the fewest mean fetches among those within kAsGoodFactor of it. Shadow variants (the
// same search with a shadow method) are left out: they move no texel. Consecutive elevations
// with the same two picks are one sentence: "At 90°, 60° and 30°: pom layers=32 (0.930 texels
// mean uv error, 16.9 fetches per pixel); as good within 25 % for fewer fetches: pom layers=8
// (1.10 texels, 5.5 fetches)." HTML-escaped; empty for no rows.
std::string recommendation_html(const std::vector<SweepRow>& rows);

// Three tables (by elevation, by mesh, by material), one row per technique: its best variant
// over the whole sweep, its mean uv error in each column, the best of each column bold.
std::string breakdown_html(const std::vector<SweepRow>& rows);

}  // namespace parallax
