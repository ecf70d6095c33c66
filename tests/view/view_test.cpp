// `parallax view` (docs/viewer.md) run headless: under Xvfb, where Mesa's llvmpipe gives the
// GLFW window its OpenGL 4.5 core context through GLX, for a few frames, saving the last one.
// The screenshot is the window as the user sees it; in a window this small the panel starts
// collapsed to its title bar, the top kPanelRows rows, so the checks below look at the rows
// under it, which show only the rendered scene:
// - it is the window's size, and not blank: the luma variance is above kMinVariance (a blank
//   or single-colour image has 0; the default scene, bricks on a plane against the background,
//   has 0.017) and more than kMinScene of the pixels are not the background colour (the plane
//   covers a third of them);
// - the technique changes the picture: pom and none differ by more than kMinChange codes on
//   more than kMinChanged of the pixels (the parallax offset moves every brick edge, and pom's
//   bump-mapped shading changes each brick's shade: 13 % of the pixels change that much).
// The bounds are a fifth to a half of the measured values, so llvmpipe versions and GPU
// drivers may differ in rounding and filtering without failing the test.
// Without a display the viewer must fail at once, in one line that says so.
// And the renderer API the viewer draws with, headless: draw() leaves the frame in the targets,
// and the uploads it keeps between draws give the same frames as fresh ones.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include "core/color.hpp"
#include "core/frame_io.hpp"
#include "core/image_io.hpp"
#include "cpu/cpu_renderer.hpp"
#include "gpu/gpu_renderer.hpp"
#include "support/run_cli.hpp"

namespace parallax {
namespace {

using testing::CliResult;
using testing::read_text;
using testing::run_cli;
using testing::TempDir;

constexpr int kWidth = 320;
constexpr int kHeight = 180;
constexpr int kPanelRows = 32;
constexpr double kMinVariance = 0.003;
constexpr double kMinScene = 0.15;
constexpr int kMinChange = 8;  // 8-bit codes
constexpr double kMinChanged = 0.03;

// `command` run by the shell, with the exit code and what it printed.
CliResult run_shell(const std::string& command) {
    TempDir capture;
    const std::string line = command + " >" + (capture / "out").string() + " 2>" +
                             (capture / "err").string() + " </dev/null";
    const int status = std::system(line.c_str());
    CliResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_text(capture / "out");
    r.err = read_text(capture / "err");
    return r;
}

bool on_path(const std::string& program) {
    return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

// The viewer under a fresh Xvfb server (-a: the first free display number, so tests can run in
// parallel), drawing 5 frames into a kWidth x kHeight window and saving the last.
// `environment`: assignments put before the command, e.g. "XDG_CACHE_HOME=/tmp/c ".
CliResult view_under_xvfb(const std::filesystem::path& screenshot, const std::string& flags,
                          const std::string& environment = "") {
    return run_shell(environment + "xvfb-run -a -s '-screen 0 1280x1024x24' " +
                     std::string(PARALLAX_CLI) + " view --frames 5 --window " +
                     std::to_string(kWidth) + "x" + std::to_string(kHeight) + " --screenshot " +
                     screenshot.string() + " " + flags);
}

// A failure, not a skip: a machine that cannot run the viewer headless must say so.
::testing::AssertionResult xvfb_available() {
    if (on_path("xvfb-run") && on_path("xauth")) {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure()
           << "xvfb-run or xauth is missing: install the Debian packages xvfb and xauth "
              "(./run test installs them)";
}

double luma(const ImageF& image, int x, int y) {
    return 0.2126 * image.at(x, y, 0) + 0.7152 * image.at(x, y, 1) + 0.0722 * image.at(x, y, 2);
}

int code(float sample) {
    return int(std::lround(sample * 255.0f));
}

TEST(View, ScreenshotUnderXvfbIsTheWindowAndShowsTheScene) {
    ASSERT_TRUE(xvfb_available());
    TempDir dir;
    const CliResult r = view_under_xvfb(dir / "shot.png", "--technique pom");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("shot.png"), std::string::npos) << "prints the screenshot's path";
    const ImageF shot = load_image(dir / "shot.png");
    ASSERT_EQ(shot.width, kWidth);
    ASSERT_EQ(shot.height, kHeight);
    ASSERT_EQ(shot.channels, 3);

    int background[3];
    for (int c = 0; c < 3; ++c) {
        background[c] = code(linear_to_srgb(kBackground[c]));
    }
    double sum = 0.0, squares = 0.0;
    int scene = 0;
    const int pixels = kWidth * (kHeight - kPanelRows);
    for (int y = kPanelRows; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            const double l = luma(shot, x, y);
            sum += l;
            squares += l * l;
            bool is_background = true;
            for (int c = 0; c < 3; ++c) {
                is_background &= std::abs(code(shot.at(x, y, c)) - background[c]) <= 2;
            }
            scene += !is_background;
        }
    }
    const double mean = sum / pixels;
    const double variance = squares / pixels - mean * mean;
    EXPECT_GT(variance, kMinVariance);
    EXPECT_GT(double(scene) / pixels, kMinScene);
}

// The fraction of pixels below the panel whose colour differs by more than kMinChange.
double changed_fraction(const ImageF& a, const ImageF& b) {
    int changed = 0;
    for (int y = kPanelRows; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            int most = 0;
            for (int c = 0; c < 3; ++c) {
                most = std::max(most, std::abs(code(a.at(x, y, c)) - code(b.at(x, y, c))));
            }
            changed += most > kMinChange;
        }
    }
    return double(changed) / (a.width * (a.height - kPanelRows));
}

TEST(View, TechniqueChangesThePicture) {
    ASSERT_TRUE(xvfb_available());
    TempDir dir;
    const CliResult pom = view_under_xvfb(dir / "pom.png", "--technique pom");
    ASSERT_EQ(pom.exit_code, 0) << pom.err;
    const CliResult none = view_under_xvfb(dir / "none.png", "--technique none");
    ASSERT_EQ(none.exit_code, 0) << none.err;
    const ImageF a = load_image(dir / "pom.png");
    const ImageF b = load_image(dir / "none.png");
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    EXPECT_GT(changed_fraction(a, b), kMinChanged);
}

// A technique that reads baked data: the viewer bakes it into an empty cache (the progress line
// says `baking <what>`, each kind gets its cache folder) and draws a picture that is not the flat
// one of `none`.
void expect_viewer_bakes(const std::string& technique, const std::string& what,
                         const std::vector<std::string>& kinds) {
    ASSERT_TRUE(xvfb_available());
    TempDir dir;
    const std::string cache = "XDG_CACHE_HOME=" + (dir / "cache").string() + " ";
    const CliResult r = view_under_xvfb(dir / "baked.png", "--technique " + technique, cache);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("baking " + what), std::string::npos) << r.err;
    for (const std::string& kind : kinds) {
        EXPECT_TRUE(std::filesystem::exists(dir / "cache" / "parallax" / kind)) << kind;
    }
    const CliResult none = view_under_xvfb(dir / "none.png", "--technique none");
    ASSERT_EQ(none.exit_code, 0) << none.err;
    EXPECT_GT(changed_fraction(load_image(dir / "baked.png"), load_image(dir / "none.png")),
              kMinChanged);
}

// About a second.
TEST(View, BakesTheDistanceVolumeForSphereTrace) {
    expect_viewer_bakes("sphere-trace", "distance volume", {"distance"});
}

// Milliseconds.
TEST(View, BakesTheMaxPyramidForMaxmip) {
    expect_viewer_bakes("maxmip", "max pyramid", {"maxmip"});
}

// cone reads the cone map (under a second at the default size) and the max pyramid.
TEST(View, BakesTheConeMapAndPyramidForCone) {
    expect_viewer_bakes("cone", "cone map", {"cone", "maxmip"});
}

// relaxed-cone reads the relaxed cone map (a bake of about 7 s for the default bricks at 512²)
// and the pyramid.
TEST(View, BakesTheRelaxedConeMapAndPyramidForRelaxedCone) {
    expect_viewer_bakes("relaxed-cone", "relaxed cone map", {"relaxed-cone", "maxmip"});
}

// vdm (issue 14, item 5): its table bakes on a worker thread in an interactive session (bump
// stands in meanwhile); a scripted run waits for it. Here from a small table file (32² texels,
// under a second), and the picture is vdm's, not the stand-in's: it moves texels that bump
// does not.
TEST(View, DrawsVdmFromItsTable) {
    ASSERT_TRUE(xvfb_available());
    TempDir dir;
    const std::string table = (dir / "bricks.vdm").string();
    const CliResult bake = run_shell(std::string(PARALLAX_CLI) +
                                     " bake vdm --material-size 64 --table-size 32 --out " + table);
    ASSERT_EQ(bake.exit_code, 0) << bake.err;
    const CliResult vdm =
        view_under_xvfb(dir / "vdm.png", "--technique vdm --material-size 64 --vdm-table " + table);
    ASSERT_EQ(vdm.exit_code, 0) << vdm.err;
    const CliResult bump = view_under_xvfb(dir / "bump.png", "--technique bump --material-size 64");
    ASSERT_EQ(bump.exit_code, 0) << bump.err;
    EXPECT_GT(changed_fraction(load_image(dir / "vdm.png"), load_image(dir / "bump.png")),
              kMinChanged);
}

// The share of pixels in columns [x0, x1), below the panel, where `a` and `b` differ by more
// than `codes` in some channel.
double differing_share(const ImageF& a, const ImageF& b, int x0, int x1, int codes) {
    int differing = 0;
    for (int y = kPanelRows; y < a.height; ++y) {
        for (int x = x0; x < x1; ++x) {
            int most = 0;
            for (int c = 0; c < 3; ++c) {
                most = std::max(most, std::abs(code(a.at(x, y, c)) - code(b.at(x, y, c))));
            }
            differing += most > codes;
        }
    }
    return double(differing) / double((x1 - x0) * (a.height - kPanelRows));
}

// The truth snapshot (issue 14, item 5): --truth-view split shows the technique left of the
// middle and the truth, ray traced on the CPU, right of it. Left: pom's own picture exactly (the
// same GPU draw). Right: `render --technique truth` of the same view, within 2 codes (the same
// shading, the sRGB encode in GLSL against C++) on all but 1 % of the pixels (bilinear albedo
// at the GPU's 8-bit filter weights). difference: both background, so the heat map's black
// where nothing differs, and not the split picture.
TEST(View, TruthSnapshotBesideTheTechnique) {
    ASSERT_TRUE(xvfb_available());
    TempDir dir;
    const std::string scene = "--technique pom --material-size 64 ";
    const CliResult split = view_under_xvfb(dir / "split.png", scene + "--truth-view split");
    ASSERT_EQ(split.exit_code, 0) << split.err;
    const CliResult pom = view_under_xvfb(dir / "pom.png", scene);
    ASSERT_EQ(pom.exit_code, 0) << pom.err;
    const CliResult truth =
        run_cli("render --technique truth --material-size 64 --size " + std::to_string(kWidth) +
                "x" + std::to_string(kHeight) + " --out " + (dir / "truth.png").string());
    ASSERT_EQ(truth.exit_code, 0) << truth.err;
    const ImageF a = load_image(dir / "split.png");
    const ImageF p = load_image(dir / "pom.png");
    const ImageF t = load_image(dir / "truth.png");
    const int middle = kWidth / 2;
    EXPECT_EQ(differing_share(a, p, 0, middle, 0), 0.0);
    EXPECT_LT(differing_share(a, t, middle + 1, kWidth, 2), 0.01);
    // The truth half is the truth's, not pom's: they differ where pom's march misses.
    EXPECT_GT(differing_share(a, p, middle + 1, kWidth, 2), 0.01);

    const CliResult difference =
        view_under_xvfb(dir / "difference.png", scene + "--truth-view difference");
    ASSERT_EQ(difference.exit_code, 0) << difference.err;
    const ImageF d = load_image(dir / "difference.png");
    EXPECT_LE(code(d.at(kWidth - 1, kHeight - 1, 0)), 1);  // inferno(0) = (0, 0, 4) / 255
    EXPECT_LE(code(d.at(kWidth - 1, kHeight - 1, 2)), 5);
    EXPECT_GT(differing_share(d, a, 0, kWidth, kMinChange), kMinChanged);
}

TEST(View, WithoutADisplayFailsInOneLineNamingIt) {
    TempDir dir;
    const CliResult r = run_shell("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(PARALLAX_CLI) +
                                  " view --frames 1 --screenshot " + (dir / "shot.png").string());
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("display"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("xvfb-run"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "shot.png"));
}

// Checked before any window opens, so these need no display either.
TEST(View, RejectsTruthAndBadScreenshotPaths) {
    TempDir dir;
    const std::string cli = "env -u DISPLAY " + std::string(PARALLAX_CLI) + " view --frames 1 ";
    const CliResult truth = run_shell(cli + "--technique truth");
    EXPECT_NE(truth.exit_code, 0);
    EXPECT_NE(truth.err.find("--technique"), std::string::npos) << truth.err;
    const CliResult extension = run_shell(cli + "--screenshot " + (dir / "shot.jpg").string());
    EXPECT_NE(extension.exit_code, 0);
    EXPECT_NE(extension.err.find("--screenshot"), std::string::npos) << extension.err;
    const CliResult folder =
        run_shell(cli + "--screenshot " + (dir / "missing" / "shot.png").string());
    EXPECT_NE(folder.exit_code, 0);
    EXPECT_NE(folder.err.find("does not exist"), std::string::npos) << folder.err;
    const CliResult window = run_shell(cli + "--window 320by180");
    EXPECT_NE(window.exit_code, 0);
    EXPECT_NE(window.err.find("--window"), std::string::npos) << window.err;
}

GpuRenderer& headless_gpu() {
    static GpuRenderer renderer;
    return renderer;
}

Scene small_scene(const std::string& mesh, const std::string& material) {
    SceneDescription d;
    d.mesh = mesh;
    d.material.builtin = material;
    d.material.builtin_size = 64;
    d.width = 64;
    d.height = 40;
    return build_scene(d);
}

TEST(ViewRenderer, DrawLeavesTheFrameInTheTargets) {
    GpuRenderer& gpu = headless_gpu();
    const Scene scene = small_scene("sphere", "bricks");
    const Frame frame = gpu.render(scene);
    EXPECT_GE(gpu.draw(scene), 0.0);
    const GpuRenderer::Targets& t = gpu.targets();
    ASSERT_EQ(t.width, 64);
    ASSERT_EQ(t.height, 40);
    std::vector<glm::vec4> color(std::size_t(t.width) * t.height);
    std::vector<glm::vec4> aov0(color.size());
    const GLsizei bytes = GLsizei(color.size() * sizeof(glm::vec4));
    glGetTextureImage(t.color, 0, GL_RGBA, GL_FLOAT, bytes, color.data());
    glGetTextureImage(t.aov0, 0, GL_RGBA, GL_FLOAT, bytes, aov0.data());
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    for (int y = 0; y < t.height; ++y) {
        for (int x = 0; x < t.width; ++x) {
            const std::size_t gl = std::size_t(t.height - 1 - y) * t.width + x;  // bottom row first
            const std::size_t top = std::size_t(y) * t.width + x;
            ASSERT_EQ(color[gl].r, frame.color.at(x, y, 0)) << x << "," << y;
            ASSERT_EQ(aov0[gl].w, frame.mask[top]) << x << "," << y;
        }
    }
}

// PSNR of the display-encoded colours in dB. The CPU renderer is the reference for what the GPU
// must show, with the parity test's bound (tests/gpu/parity_test.cpp: >= 40 dB; llvmpipe gives
// 70 dB and more here); the right mesh with another material gives 25 dB, another mesh 20 dB.
double psnr_db(const Frame& a, const Frame& b) {
    const ImageF x = color_for_display(a);
    const ImageF y = color_for_display(b);
    double squares = 0.0;
    for (std::size_t i = 0; i < x.samples.size(); ++i) {
        const double e = double(x.samples[i]) - double(y.samples[i]);
        squares += e * e;
    }
    const double mse = squares / double(x.samples.size());
    return mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : 99.0;
}

TEST(ViewRenderer, KeptUploadsGiveTheSameFramesAsFreshOnes) {
    constexpr double kSameScene = 40.0;  // dB
    GpuRenderer& gpu = headless_gpu();
    const Scene a = small_scene("plane", "bricks");
    const Frame first = gpu.render(a);
    EXPECT_GT(psnr_db(first, render_cpu(a)), kSameScene);
    // A new view and technique keep every upload.
    Scene turned = a;
    turned.description.camera.yaw_deg += 40.0f;
    turned.description.technique = Technique::steep;
    EXPECT_GT(psnr_db(gpu.render(turned), render_cpu(turned)), kSameScene);
    // Another mesh and material replace them; another size replaces the framebuffer.
    const Scene b = small_scene("torus", "cobbles");
    EXPECT_GT(psnr_db(gpu.render(b), render_cpu(b)), kSameScene);
    Scene wider = a;
    wider.description.width = 96;
    const Frame wide = gpu.render(wider);
    ASSERT_EQ(wide.width, 96);
    EXPECT_GT(psnr_db(wide, render_cpu(wider)), kSameScene);
    const Frame again = gpu.render(a);
    EXPECT_EQ(again.color.samples, first.color.samples);
    EXPECT_EQ(again.u, first.u);
    EXPECT_EQ(again.fetches, first.fetches);
}

}  // namespace
}  // namespace parallax
