// The flags of commands that render: the backend (core/backend.hpp's choice) and truth's rays
// per pixel. The renderer itself is src/eval/frame_renderer.hpp's.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "eval/frame_renderer.hpp"
#include "truth/truth_renderer.hpp"

namespace parallax::cli {

// The flag that picks the backend, for commands that render.
void add_backend_flag(CLI::App& app, std::string& backend);

// --truth-spp N: N x N rays per pixel for truth's colour (TruthRenderOptions::spp). Taken as
// text, so that every bad value gets the same one-line error:
// "--truth-spp: expected an integer in [1, 8], got X".
// `defaults` ends the help text: " (default: 1)".
void add_truth_spp_flag(CLI::App& app, std::string& spp, const std::string& defaults);
int parse_truth_spp(const std::string& text);

}  // namespace parallax::cli
