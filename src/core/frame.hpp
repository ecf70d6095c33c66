// A rendered frame: linear colour plus the AOVs every renderer writes (DESIGN.md, "Data flow"),
// and the per-frame statistics its sidecar records.
#pragma once

#include <cstdint>
#include <vector>

#include "core/glm_config.hpp"
#include "core/image.hpp"

namespace parallax {

struct Scene;

struct FrameStats {
    std::int64_t covered_pixels = 0;
    double mean_fetches = 0.0;  // technique fetches per covered pixel (the search cost)
    int max_fetches = 0;
    double mean_shading_fetches = 0.0;  // shading's own fetches (albedo + bump gradient)
    double wall_seconds = 0.0;
    double gpu_seconds = 0.0;  // GPU renderer only: the draw's GPU time (GL timer query)
};

// All planes row-major, row 0 at the top of the image. Uncovered pixels hold zeros in every
// AOV (mask = 0 tells them apart), so no AOV ever holds NaN or Inf.
struct Frame {
    int width = 0;
    int height = 0;
    ImageF color;                // 3 channels, linear RGB
    std::vector<float> u, v;     // seen uv, unwrapped
    std::vector<float> depth;    // eye distance to the seen point, world units
    std::vector<float> mask;     // 1 where the mesh covers the pixel centre
    std::vector<float> fetches;  // technique fetches spent at the pixel
    std::vector<float> shadow;   // the fraction of the light the seen point does not see
                                 // (self-shadowing): 0 or 1 for a point light; between them in
                                 // truth's penumbrae of a disk light (Light::angular_radius_deg)
    std::vector<float> part;     // which shape of the mesh is seen (Vertex::part): where the
                                 // shapes of a "plane+sphere" mesh meet (pixel depth offset)
    FrameStats stats;
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
};

// Sizes `frame` for the scene's image (reusing its buffers when the size is unchanged) and
// sets its matrices; clears the stats. Pixels are left for the renderer to write, every one.
void prepare_frame(Frame& frame, const Scene& scene);

// An uncovered pixel: background colour, zero in every AOV.
void write_background(Frame& frame, std::size_t pixel);

// What a renderer found at a covered pixel.
struct CoveredPixel {
    glm::vec3 color{0.0f};  // linear RGB
    glm::vec2 uv{0.0f};     // seen uv, unwrapped
    float depth = 0.0f;     // eye distance to the seen point
    int fetches = 0;        // technique fetches (0 for truth, which finds its hit without them)
    float shadow = 0.0f;    // Frame::shadow: the fraction of the light hidden from it
    int shading_fetches = 0;
    int part = 0;  // Frame::part
};

// A covered pixel: its colour and AOVs (mask 1).
void write_covered(Frame& frame, std::size_t pixel, const CoveredPixel& p);

// Covered pixels and mean/max technique fetches from the planes; `shading_fetches` is the
// frame's total of shading fetches.
void finish_stats(Frame& frame, std::int64_t shading_fetches);

}  // namespace parallax
