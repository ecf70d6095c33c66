// The ground truth (DESIGN.md, "truth"): the really displaced surface, ray traced with Embree 3.
// The base mesh is tessellated into a micro-mesh (two vertices per texel by default, on the
// texel centres), each vertex displaced along the interpolated normal by
// -(1 - D) * depth_scale * uv_scale world units (bilinear D, docs/conventions.md,
// docs/truth.md), closed by walls at creases; one primary ray per pixel centre is traced
// through it (plus N x N more for an antialiased colour, TruthRenderOptions), its hit refined
// to the exact displaced surface, with a shadow ray from each hit towards the light. Hits are
// shaded with the same shared shading function as every technique, at the hit's uv, so truth
// and a technique differ only where their intersections (uv, coverage) and shadows differ.
#pragma once

#include <cstdint>
#include <memory>

#include "core/frame.hpp"
#include "core/scene.hpp"

namespace parallax {

struct TruthOptions {
    // Micro-mesh density along each uv direction, >= 1. An even density puts micro-vertices on
    // the texel centres (on meshes whose vertices sit on texel corners, as the built-in ones
    // do), where the bilinear field has its kinks: the micro-mesh then never cuts a one-texel
    // wall's top, and the exact hit (exact_hit.hpp) does the rest. docs/truth.md, "Accuracy",
    // has the measurements behind 2.
    float vertices_per_texel = 2.0f;
};

// The displaced micro-mesh of a scene's material, mesh, uv transform and depth scale, in an
// Embree BVH. It does not depend on the camera, light or image size: build it once and render
// many views of the same surface.
class TruthScene {
  public:
    TruthScene(const Scene& scene, const TruthOptions& options = {});
    ~TruthScene();
    TruthScene(const TruthScene&) = delete;
    TruthScene& operator=(const TruthScene&) = delete;

    std::int64_t triangle_count() const;
    double build_seconds() const;       // tessellation + displacement + BVH build, wall time
    std::int64_t memory_bytes() const;  // micro-mesh buffers + Embree's allocations (BVH)

    struct Impl;
    const Impl& impl() const { return *impl_; }

  private:
    std::unique_ptr<Impl> impl_;
};

// How a truth frame is rendered (as opposed to TruthOptions, which say what surface is built).
inline constexpr int kMaxTruthSpp = 8;
struct TruthRenderOptions {
    // N: the colour is the mean of N x N rays per pixel, one at the centre of each cell of an
    // N x N grid over the pixel, each hit shaded at mip level 0 (misses: the background). 1:
    // the pixel-centre ray alone, shaded at the coarse fragment's footprint LOD as a technique
    // shades. In [1, kMaxTruthSpp]. The AOVs always come from the pixel-centre ray.
    int spp = 1;
};

// Renders `scene` (its camera, light and size) against `truth`, which must have been built
// from a scene with the same material, mesh, uv tiling and depth scale (parallax::Error if not;
// also for an spp outside [1, kMaxTruthSpp]). AOVs as every renderer (fetches = 0: truth fetches
// only for shading), plus `shadow`. The colour includes the shadows when
// scene.description.shadows is set.
void render_truth(const Scene& scene, const TruthScene& truth, Frame& frame,
                  const TruthRenderOptions& options = {});
Frame render_truth(const Scene& scene, const TruthScene& truth,
                   const TruthRenderOptions& options = {});

}  // namespace parallax
