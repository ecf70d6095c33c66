// `parallax view`: the interactive viewer. The GPU renderer draws the scene into its targets
// every frame in a GLFW window's context; the display program shows them (colour, or fetches
// per pixel as a heat map) under a Dear ImGui panel that edits the technique, its parameters,
// the light, mesh and material. docs/viewer.md describes the controls.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/parse.hpp"
#include "gpu/gpu_renderer.hpp"
#include "view_background_bake.hpp"
#include "view_controls.hpp"
#include "view_display.hpp"
#include "view_panel.hpp"
#include "view_screenshot.hpp"
#include "view_truth.hpp"
#include "view_window.hpp"

namespace parallax::cli {
namespace {

struct ViewFlags {
    SceneFlags scene;
    int frames = 0;
    std::string screenshot;
    std::string window = "1280x720";
    std::string truth_view = "off";
};

// Below this window size the panel starts collapsed to its title bar, so the image stays
// visible (the open panel is about 330 x 330 pixels).
constexpr int kPanelRoomWidth = 640;
constexpr int kPanelRoomHeight = 480;

std::pair<int, int> parse_window_size(const std::string& text) {
    try {
        return parse_size(text);
    } catch (const Error&) {
        throw Error("--window: expected 'WxH' with W and H whole numbers in [1, " +
                    std::to_string(kMaxImageSide) + "], got '" + text + "'");
    }
}

void check_shader_technique(Technique technique) {
    const TechniqueInfo& info = technique_info(technique);
    if (!info.shared_shader) {
        throw Error(std::string("--technique: the viewer draws shader techniques on the GPU; '") +
                    info.name + "' is ray traced on the CPU (use parallax render)");
    }
}

void save(const std::filesystem::path& path, glm::ivec2 size) {
    if (size.x == 0 || size.y == 0) {
        throw Error("cannot save '" + path.string() + "': the window is minimised");
    }
    save_screenshot(path, size);
    std::printf("screenshot: %s\n", path.string().c_str());
    std::fflush(stdout);
}

void run_viewer(const ViewFlags& flags) {
    // Every technique the panel can switch to may read the flags given.
    const SceneDescription description = flags.scene.describe(viewer_techniques());
    check_shader_technique(description.technique);
    const auto [width, height] = parse_window_size(flags.window);
    if (!flags.screenshot.empty()) {
        check_output_path(flags.screenshot, ".png", "--screenshot",
                          flags.scene.inputs(description));
    }
    ViewSettings settings = initial_view_settings(description);
    settings.truth_view = truth_view_from_name(flags.truth_view, "--truth-view");
    Scene scene = build_scene(settings.scene);  // input errors before a window opens
    // Baked data (a table file, the cache, or a bake of about a second) when the technique needs
    // it: after a material change or a switch of technique. It stays while the depth slider
    // moves (bakes_interactively: such data bounds any depth).
    // vdm's table takes tens of seconds: it bakes on a worker thread while bump stands in,
    // except in a scripted run (--frames, --screenshot), which waits for it.
    BakedDataSource baked_data(flags.scene.bake_settings());
    BackgroundBake background(flags.scene.bake_settings());
    const bool scripted = flags.frames > 0 || !flags.screenshot.empty();
    const auto attach = [&](Scene& s) {
        baked_data.attach(s, interactive_kinds(scene_data_kinds(s.description)));
        if (!background.attach(s, scripted)) {
            s.description.technique = Technique::bump;  // reads nothing baked
        }
    };
    attach(scene);

    ViewWindow window(width, height, "parallax view");
    GpuRenderer renderer{GpuRenderer::UseCurrentContext{}};
    const ViewDisplay display;
    TruthSnapshot truth;
    // --truth-view traces the first view at once; a scripted run waits for it.
    settings.take_truth = settings.truth_view != TruthView::off;
    const bool start_collapsed = width < kPanelRoomWidth || height < kPanelRoomHeight;
    double gpu_ms = 0.0;
    auto previous = std::chrono::steady_clock::now();
    for (int frame = 1;; ++frame) {
        window.begin_frame();
        const auto now = std::chrono::steady_clock::now();
        const double frame_ms = std::chrono::duration<double, std::milli>(now - previous).count();
        previous = now;
        const bool last = window.should_close() || (flags.frames > 0 && frame >= flags.frames);
        if (window.should_close() && flags.screenshot.empty()) {
            break;
        }
        orbit_with_mouse(settings.scene.camera);
        if (close_key_pressed(window)) {
            window.request_close();
        }
        if (view_panel(settings,
                       {renderer.renderer(), gpu_ms, frame_ms, display.legend_texture(),
                        background.status(scene), truth.status(scene.description)},
                       start_collapsed)) {
            scene = build_scene(settings.scene);
        }
        const glm::ivec2 size = window.framebuffer_size();
        if (size.x > 0 && size.y > 0) {  // zero while minimised
            scene.description = settings.scene;
            scene.description.width = size.x;
            scene.description.height = size.y;
            attach(scene);  // nothing to do unless a slot it reads is empty or out of date
            gpu_ms = renderer.draw(scene) * 1e3;
            if (settings.take_truth || truth_key_pressed(window)) {
                truth.take(scene);
                settings.take_truth = false;
                if (settings.truth_view == TruthView::off) {
                    settings.truth_view = TruthView::split;  // T shows what it asked for
                }
            }
            truth.poll(scripted);
            ViewDisplay::Mode mode =
                settings.show_fetches ? ViewDisplay::Mode::fetches : ViewDisplay::Mode::color;
            if (settings.truth_view != TruthView::off && truth.matches(scene.description)) {
                mode = settings.truth_view == TruthView::split
                           ? ViewDisplay::Mode::truth_split
                           : ViewDisplay::Mode::truth_difference;
            }
            display.draw(renderer.targets(), mode, float(settings.scene.max_layers),
                         truth.texture());
        }
        window.render_ui();
        if (screenshot_key_pressed(window)) {
            save(std::filesystem::absolute(timestamped_screenshot_path()), size);
        }
        if (last) {
            if (!flags.screenshot.empty()) {
                save(flags.screenshot, size);
            }
            break;
        }
        window.present();
    }
}

}  // namespace

Action add_view_command(CLI::App& app) {
    auto flags = std::make_shared<ViewFlags>();
    CLI::App* view = app.add_subcommand(
        "view",
        "Interactive viewer on the GPU: orbit the scene with the mouse, change technique, "
        "parameters, light, mesh and material in a panel, see fetches per pixel as a heat map");
    flags->scene.add_to(*view, true);
    // The image is the window's size, so --size would only mislead.
    flags->scene.remove_from(*view, "--size");
    view->add_option("--window", flags->window, "Window size WxH (the image's size)")
        ->capture_default_str();
    view->add_option("--frames", flags->frames,
                     "Draw this many frames, then exit (0: until the window is closed)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    view->add_option("--truth-view", flags->truth_view,
                     "Show the ray-traced truth of the view (T or the panel's button traces it): "
                     "off, split (the technique left of the middle, the truth right of it) or "
                     "difference (their colour difference as a heat map); given, the first view "
                     "is traced at once, and a scripted run (--frames, --screenshot) waits for it")
        ->capture_default_str();
    view->add_option("--screenshot", flags->screenshot,
                     "Before exiting, save the last frame as this PNG (8-bit sRGB, what the "
                     "window shows)");
    return [flags] { run_viewer(*flags); };
}

}  // namespace parallax::cli
