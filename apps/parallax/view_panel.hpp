// The viewer's panel (Dear ImGui): what it edits (the scene's technique, parameters, height
// level of detail, light, mesh and material, and the debug view) and what it reports (GL
// renderer, GPU time).
#pragma once

#include <string>
#include <vector>

#include "core/scene.hpp"

namespace parallax::cli {

// --truth-view and the panel's picker: the technique alone, beside the truth (the technique left
// of the middle, the truth right of it), or their colour difference as a heat map.
enum class TruthView { off, split, difference };
// "off", "split", "difference"; and back (Error naming `where` for any other name).
const char* truth_view_name(TruthView view);
TruthView truth_view_from_name(const std::string& name, const std::string& where);

struct ViewSettings {
    SceneDescription scene;  // the renderer draws this every frame (its size follows the window)
    // The material picker: the built-in materials, then the scene's material file if it has one.
    std::vector<MaterialSource> materials;
    std::vector<std::string> material_labels;
    int material = 0;
    std::string initial_mesh;  // the scene's mesh at the start: the mesh picker offers it too
    // Of the light direction, kept here because at 90 degrees elevation the direction alone
    // forgets the azimuth the slider was at.
    float light_azimuth_deg = 0.0f;
    float light_elevation_deg = 0.0f;
    bool show_fetches = false;  // the debug view: technique fetches per pixel as a heat map
    // The truth snapshot (view_truth.hpp): how to show it while it matches the view, and a
    // request from the panel's button to ray trace this view (the viewer clears it).
    TruthView truth_view = TruthView::off;
    bool take_truth = false;
};

// The mesh picker's shapes that meet, besides the built-ins.
inline constexpr const char* kViewerSunkSphere = "plane+sphere@0:0:0:0.5";

// The techniques the viewer offers: every shader technique (vdm's table bakes in the
// background: view_background_bake.hpp).
std::vector<Technique> viewer_techniques();

// The panel's initial state for `scene`: its material selected, its light's direction (a point
// light's as seen from the origin).
ViewSettings initial_view_settings(const SceneDescription& scene);

struct PanelStatus {
    const std::string& renderer;  // GL_RENDERER, GL_VERSION
    double gpu_ms;                // the last draw's GPU time (GL timer query)
    double frame_ms;              // wall time of the last frame, panel and display included
    unsigned legend_texture;      // ViewDisplay::legend_texture()
    std::string baking;           // BackgroundBake::status(): what bump stands in for, or ""
    std::string truth;            // TruthSnapshot::status(), or ""
};

// Builds the panel for this frame and applies its edits to `settings`. Returns true when the
// mesh or the material changed, so the scene must be built again.
bool view_panel(ViewSettings& settings, const PanelStatus& status, bool start_collapsed);

}  // namespace parallax::cli
