// The viewer's image: the GPU renderer's targets drawn over the whole window by a
// fullscreen-triangle program (shaders/glsl/view_display.{vert,frag}), as display-encoded
// (sRGB) colour, as a heat map of the technique's texture fetches per pixel, or beside the
// truth snapshot (view_truth.hpp): the technique left of the middle, the truth right of it, or
// their colour difference as a heat map; and the heat map's colour bar as a small texture for
// the panel, drawn by the same program so the two agree.
#pragma once

#include "gpu/gpu_renderer.hpp"

namespace parallax::cli {

class ViewDisplay {
  public:
    // The values of u_mode in view_display.frag.
    enum class Mode { color = 0, fetches = 1, truth_split = 3, truth_difference = 4 };

    // Needs the window's context current (compiles the program, draws the colour bar).
    ViewDisplay();
    ~ViewDisplay();
    ViewDisplay(const ViewDisplay&) = delete;
    ViewDisplay& operator=(const ViewDisplay&) = delete;

    // Draws `targets` into the window's back buffer, which must have the targets' size.
    // heat_max: fetches at the bright end of the heat map (Mode::fetches). truth: the truth
    // snapshot's texture, of the targets' size (the truth modes).
    void draw(const GpuRenderer::Targets& targets, Mode mode, float heat_max,
              unsigned truth = 0) const;
    // The colour bar from 0 (left) to heat_max (right), an OpenGL texture name.
    unsigned legend_texture() const { return legend_; }

  private:
    unsigned program_ = 0;
    unsigned vao_ = 0;  // empty: the triangle comes from gl_VertexID, but core GL needs one bound
    unsigned legend_ = 0;
};

}  // namespace parallax::cli
