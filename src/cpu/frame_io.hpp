// Writing a frame: the colour PNG (sRGB, 8-bit), the AOV EXR (float channels u, v, depth, mask,
// fetches, shadow) and the JSON sidecar that lets any program reproduce or check the frame
// (DESIGN.md, "Conventions"). Every file is written to a temporary name and renamed, so a failure
// leaves no partial output.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/scene.hpp"
#include "cpu/frame.hpp"

namespace parallax {

struct FrameOutputs {
    std::filesystem::path color;    // PNG
    std::filesystem::path aov;      // EXR; empty: none
    std::filesystem::path sidecar;  // JSON; empty: none
};

nlohmann::json frame_sidecar(const Scene& scene, const Frame& frame, const FrameOutputs& outputs);

// The colour sRGB-encoded, 3 float channels (what the PNG holds once clamped and rounded).
ImageF color_for_display(const Frame& frame);

void write_frame(const Scene& scene, const Frame& frame, const FrameOutputs& outputs);

}  // namespace parallax
