#include "view_panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>

#include <imgui.h>

#include "bake/bakers.hpp"
#include "core/error.hpp"
#include "core/mesh.hpp"
#include "core/procedural_materials.hpp"
#include "core/technique_parameters.hpp"
#include "gpu/gl_context.hpp"

namespace parallax::cli {
namespace {

constexpr float kItemWidth = 180.0f;  // pixels: sliders and pickers, and the colour bar
constexpr ImGuiSliderFlags kClamp = ImGuiSliderFlags_AlwaysClamp;  // also for Ctrl+click typing

glm::vec3 light_direction(float azimuth_deg, float elevation_deg) {
    const float a = glm::radians(azimuth_deg);
    const float e = glm::radians(elevation_deg);
    return {std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)};
}

bool picker(const char* label, const std::vector<std::string>& items, int& selected) {
    bool changed = false;
    if (ImGui::BeginCombo(label, items[std::size_t(selected)].c_str())) {
        for (int i = 0; i < int(items.size()); ++i) {
            if (ImGui::Selectable(items[std::size_t(i)].c_str(), i == selected) && i != selected) {
                selected = i;
                changed = true;
            }
        }
        ImGui::EndCombo();
    }
    return changed;
}

void technique_picker(Technique& technique) {
    if (ImGui::BeginCombo("technique", technique_info(technique).name)) {
        for (const Technique id : viewer_techniques()) {
            const TechniqueInfo& t = technique_info(id);
            if (ImGui::Selectable(t.name, t.id == technique)) {
                technique = t.id;
            }
            if (ImGui::IsItemHovered()) {
                ImGui::SetTooltip("%s: %s", t.paper, t.description);
            }
        }
        ImGui::EndCombo();
    }
}

// Self-shadowing in the colour: off, the technique's own method where it has one, or the
// horizon map's (any technique; baked in about a second the first time: docs/techniques/
// horizon.md). A technique switched to that has no method of its own shows "off".
void shadows_picker(SceneDescription& s) {
    const bool own = technique_info(s.technique).shadow != nullptr;
    std::vector<std::string> choices = {"off"};
    if (own) {
        choices.push_back("its own method");
    }
    choices.push_back("horizon map");
    int index = 0;
    if (s.shadows && s.shadow_method == ShadowMethod::horizon) {
        index = int(choices.size()) - 1;
    } else if (s.shadows && own) {
        index = 1;
    }
    if (picker("shadows", choices, index)) {
        s.shadows = index != 0;
        s.shadow_method = choices[std::size_t(index)] == "horizon map" ? ShadowMethod::horizon
                                                                       : ShadowMethod::own;
    }
}

// The level of the techniques' height fetches (shading keeps the footprint's).
void height_lod_picker(HeightLod& policy) {
    if (ImGui::BeginCombo("height LOD", height_lod_info(policy).name)) {
        for (const HeightLodInfo& h : all_height_lods()) {
            if (ImGui::Selectable(h.name, h.id == policy)) {
                policy = h.id;
            }
            if (ImGui::IsItemHovered()) {
                ImGui::SetTooltip("%s", h.description);
            }
        }
        ImGui::EndCombo();
    }
}

// The row's slider, labelled by its key; true when the user moved it.
bool parameter_slider(const TechniqueParameter& p, SceneDescription& s) {
    std::string label = p.key;  // "min layers"
    std::replace(label.begin(), label.end(), '_', ' ');
    const ImGuiSliderFlags flags =
        kClamp | (p.slider.logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
    if (is_integer(p)) {
        int value = int(parameter_value(p, s));
        if (!ImGui::SliderInt(label.c_str(), &value, int(p.min), int(p.slider.max), p.slider.format,
                              flags)) {
            return false;
        }
        set_parameter_value(p, s, value);
        return true;
    }
    float value = float(parameter_value(p, s));
    if (!ImGui::SliderFloat(label.c_str(), &value, float(p.min), p.slider.max, p.slider.format,
                            flags)) {
        return false;
    }
    set_parameter_value(p, s, value);
    return true;
}

// A parameter bounded below by another (max_layers >= min_layers, validate()) stays valid
// whichever of the two sliders moves.
void parameter_sliders(SceneDescription& s) {
    for (const TechniqueParameter& p : technique_parameters()) {
        if (!parameter_slider(p, s)) {
            continue;
        }
        const double value = parameter_value(p, s);
        if (p.at_least) {
            const TechniqueParameter& lower = technique_parameter(p.at_least);
            set_parameter_value(lower, s, std::min(parameter_value(lower, s), value));
        }
        for (const TechniqueParameter& upper : technique_parameters()) {
            if (upper.at_least && upper.at_least == std::string_view(p.key)) {
                set_parameter_value(upper, s, std::max(parameter_value(upper, s), value));
            }
        }
    }
}

// Moving either slider makes the light directional (a point light has no single direction).
void light_sliders(ViewSettings& v) {
    bool changed = ImGui::SliderFloat("light azimuth", &v.light_azimuth_deg, -180.0f, 180.0f,
                                      "%.0f deg", kClamp);
    changed |= ImGui::SliderFloat("light elevation", &v.light_elevation_deg, -90.0f, 90.0f,
                                  "%.0f deg", kClamp);
    if (changed) {
        v.scene.light.kind = Light::Kind::directional;
        v.scene.light.vector = light_direction(v.light_azimuth_deg, v.light_elevation_deg);
    }
}

// The heat map's colour bar with its range: 0 fetches at the left, max layers at the right.
void fetch_legend(unsigned texture, int heat_max) {
    const float left = ImGui::GetCursorPosX();
    ImGui::Image(reinterpret_cast<ImTextureID>(std::intptr_t(texture)), ImVec2(kItemWidth, 12.0f));
    ImGui::TextUnformatted("0");
    const std::string top = std::to_string(heat_max) + "+";
    ImGui::SameLine(left + kItemWidth - ImGui::CalcTextSize(top.c_str()).x);
    ImGui::TextUnformatted(top.c_str());
    ImGui::TextDisabled("technique fetches per pixel");
}

}  // namespace

std::vector<Technique> viewer_techniques() {
    std::vector<Technique> out;
    for (const TechniqueInfo& t : shader_techniques()) {
        out.push_back(t.id);
    }
    return out;
}

ViewSettings initial_view_settings(const SceneDescription& scene) {
    ViewSettings v;
    v.scene = scene;
    v.initial_mesh = scene.mesh;
    for (const std::string& name : builtin_material_names()) {
        MaterialSource source;
        source.builtin = name;
        source.builtin_size = scene.material.builtin_size;
        if (scene.material.albedo.empty() && name == scene.material.builtin) {
            v.material = int(v.materials.size());
        }
        v.materials.push_back(source);
        v.material_labels.push_back(name);
    }
    if (!scene.material.albedo.empty()) {
        v.material = int(v.materials.size());
        v.materials.push_back(scene.material);
        std::string label = std::filesystem::path(scene.material.albedo).filename().string();
        if (!scene.material.height.empty()) {
            label += " + " + std::filesystem::path(scene.material.height).filename().string();
        }
        v.material_labels.push_back(label);
    }
    // A directional light's vector is its direction; a point light's, its position, which is
    // its direction seen from the origin, where the meshes are centred.
    const glm::vec3 towards = scene.light.vector;
    const float length = glm::length(towards);
    const glm::vec3 d = length > 0.0f ? towards / length : glm::vec3(0.0f, 1.0f, 0.0f);
    v.light_azimuth_deg = glm::degrees(std::atan2(d.x, d.z));
    v.light_elevation_deg = glm::degrees(std::asin(std::clamp(d.y, -1.0f, 1.0f)));
    return v;
}

const char* truth_view_name(TruthView view) {
    switch (view) {
        case TruthView::off:
            return "off";
        case TruthView::split:
            return "split";
        case TruthView::difference:
            return "difference";
    }
    return "off";
}

TruthView truth_view_from_name(const std::string& name, const std::string& where) {
    for (const TruthView view : {TruthView::off, TruthView::split, TruthView::difference}) {
        if (name == truth_view_name(view)) {
            return view;
        }
    }
    throw Error(where + ": expected off, split or difference, got '" + name + "'");
}

bool view_panel(ViewSettings& settings, const PanelStatus& status, bool start_collapsed) {
    SceneDescription& s = settings.scene;
    ImGui::SetNextWindowPos(ImVec2(8.0f, 8.0f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowCollapsed(start_collapsed, ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("parallax", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return false;
    }
    ImGui::PushItemWidth(kItemWidth);
    technique_picker(s.technique);
    parameter_sliders(s);
    height_lod_picker(s.height_lod);
    shadows_picker(s);
    light_sliders(settings);

    // The built-ins, the sunk sphere (shapes that meet: the pixel depth offset's case), and a
    // --mesh of several shapes given at the start.
    std::vector<std::string> meshes = mesh_names();
    for (const std::string& extra : {std::string(kViewerSunkSphere), settings.initial_mesh}) {
        if (std::find(meshes.begin(), meshes.end(), extra) == meshes.end()) {
            meshes.push_back(extra);
        }
    }
    int mesh = int(std::find(meshes.begin(), meshes.end(), s.mesh) - meshes.begin());
    bool surface_changed = false;
    if (mesh < int(meshes.size()) && picker("mesh", meshes, mesh)) {
        s.mesh = meshes[std::size_t(mesh)];
        surface_changed = true;
    }
    if (picker("material", settings.material_labels, settings.material)) {
        s.material = settings.materials[std::size_t(settings.material)];
        surface_changed = true;
    }
    // Visibility by the seen point's depth: where shapes meet (docs/renderer.md).
    ImGui::Checkbox("pixel depth offset", &s.pixel_depth_offset);
    ImGui::Checkbox("fetches per pixel", &settings.show_fetches);
    if (settings.show_fetches) {
        fetch_legend(status.legend_texture, s.max_layers);
    }
    // The truth of this view, ray traced on the CPU (view_truth.hpp).
    const std::vector<std::string> truth_views = {"off", "side by side", "difference"};
    int truth = int(settings.truth_view);
    if (picker("truth", truth_views, truth)) {
        settings.truth_view = TruthView(truth);
    }
    ImGui::SameLine();
    settings.take_truth = ImGui::Button("ray trace (T)") || settings.take_truth;
    ImGui::PopItemWidth();

    ImGui::Separator();
    ImGui::Text("camera %.0f,%.0f,%.2f", double(s.camera.yaw_deg), double(s.camera.pitch_deg),
                double(s.camera.distance));
    if (timer_measures_draws(status.renderer)) {
        ImGui::Text("GPU %.2f ms, frame %.1f ms", status.gpu_ms, status.frame_ms);
    } else {
        ImGui::Text("frame %.1f ms (no GPU time: a software rasterizer's timer measures nothing)",
                    status.frame_ms);
    }
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + kItemWidth * 1.6f);
    if (!status.baking.empty()) {
        ImGui::TextColored(ImVec4(0.98f, 0.55f, 0.04f, 1.0f), "%s; bump meanwhile",
                           status.baking.c_str());
    }
    if (!status.truth.empty() && settings.truth_view != TruthView::off) {
        ImGui::TextColored(ImVec4(0.98f, 0.55f, 0.04f, 1.0f), "%s", status.truth.c_str());
    }
    ImGui::TextUnformatted(status.renderer.c_str());
    ImGui::PopTextWrapPos();
    ImGui::End();
    return surface_changed;
}

}  // namespace parallax::cli
