#include "render_flags.hpp"

#include <charconv>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "core/error.hpp"

namespace parallax::cli {

void add_backend_flag(CLI::App& app, std::string& backend) {
    app.add_option("--backend", backend,
                   "cpu (reference renderer) or gpu (OpenGL 4.5 through EGL: the GPU's driver, "
                   "or Mesa llvmpipe on machines without one); truth always runs on the CPU")
        ->capture_default_str();
}

void add_truth_spp_flag(CLI::App& app, std::string& spp, const std::string& defaults) {
    app.add_option("--truth-spp", spp,
                   "truth: N x N rays per pixel for the colour, each shaded at mip level 0 and "
                   "averaged (1: the pixel-centre ray at the technique's LOD); the AOVs come from "
                   "the centre ray" +
                       defaults);
}

int parse_truth_spp(const std::string& text) {
    int value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || value < 1 ||
        value > kMaxTruthSpp) {
        throw Error(
            fmt::format("--truth-spp: expected an integer in [1, {}], got {}", kMaxTruthSpp, text));
    }
    return value;
}

}  // namespace parallax::cli
