// Writing a frame: the colour PNG (sRGB, 8-bit), the AOV EXR (float channels u, v, depth, mask,
// fetches, shadow) and the JSON sidecar that lets any program reproduce or check the frame
// (DESIGN.md, "Conventions"). The three are one set (core/staged_files.hpp): written to
// temporaries and committed together, so a failure leaves the previous complete set.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/frame.hpp"
#include "core/scene.hpp"
#include "core/staged_files.hpp"

namespace parallax {

struct FrameOutputs {
    std::filesystem::path color;    // PNG
    std::filesystem::path aov;      // EXR; empty: none
    std::filesystem::path sidecar;  // JSON; empty: none
};

nlohmann::json frame_sidecar(const Scene& scene, const Frame& frame, const FrameOutputs& outputs);

// The colour sRGB-encoded, 3 float channels (what the PNG holds once clamped and rounded).
ImageF color_for_display(const Frame& frame);

// The three files one by one (each atomically; for callers that stage them themselves).
void save_frame_color(const std::filesystem::path& path, const Frame& frame);
void save_frame_aovs(const std::filesystem::path& path, const Frame& frame);
// The sidecar records `names`, the names the frame's files have (or will have once committed).
// Throws Error rather than write a number that is not finite (JSON `null`).
void save_frame_sidecar(const std::filesystem::path& path, const Scene& scene, const Frame& frame,
                        const FrameOutputs& names);

// Adds the outputs to `staged`, checking them now, before the frame is rendered (errors name
// --out, --aov), and returns the temporaries to write the frame into.
FrameOutputs stage_frame(StagedFiles& staged, const FrameOutputs& outputs);

// Writes the frame into stage_frame's temporaries; the caller commits `staged`.
void write_staged_frame(StagedFiles& staged, const FrameOutputs& temporaries, const Scene& scene,
                        const Frame& frame, const FrameOutputs& names);

}  // namespace parallax
