// The material's normal map (core/normal_map.hpp; docs/materials.md, "Normal maps"): the file is
// decoded as data in both green conventions and checked, and shading takes its normal from it in
// the techniques and in truth. The checks: a normal map made of the heights' own normals draws
// the picture the heights draw (the shader's gradient is the same central difference, so only
// the normalisation before rather than after the bilinear filter, and mips of normals rather
// than of heights, separate them), a flat one draws a clearly different picture, and truth reads
// it too.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/frame_io.hpp"
#include "core/image_io.hpp"
#include "core/procedural_materials.hpp"
#include "cpu/cpu_renderer.hpp"
#include "eval/metrics.hpp"
#include "support/temp_dir.hpp"
#include "truth/truth_renderer.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;

constexpr int kSize = 64;
constexpr float kDepth = 0.06f;

std::string error_of(const auto& action) {
    try {
        action();
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

// cobbles as one RGBA EXR, its own normals (height_normals_rgb) as a 16-bit PNG in OpenGL's
// green convention and in DirectX's, and a flat map.
struct Files {
    testing::TempDir dir;
    fs::path material = dir / "cobbles.exr";

    Files() {
        const Material m = builtin_material("cobbles", kSize);
        std::vector<ExrChannel> channels = {{"R", {}}, {"G", {}}, {"B", {}}, {"A", {}}};
        for (std::size_t i = 0; i < m.rgba.samples.size(); ++i) {
            channels[i % 4].values.push_back(m.rgba.samples[i]);
        }
        save_exr(material, kSize, kSize, channels);
        ImageF rgb = height_normals_rgb(m.rgba, kDepth);
        save_png(dir / "normals.png", rgb, 16);
        for (int y = 0; y < kSize; ++y) {
            for (int x = 0; x < kSize; ++x) {
                rgb.at(x, y, 1) = 1.0f - rgb.at(x, y, 1);  // DirectX's green
            }
        }
        save_png(dir / "normals-dx.png", rgb, 16);
        ImageF flat(4, 4, 3, 0.5f);
        for (int i = 0; i < 16; ++i) {
            flat.samples[std::size_t(i) * 3 + 2] = 1.0f;  // (0, 0, 1)
        }
        save_png(dir / "flat.png", flat, 8);
    }
};

Scene scene_with(const Files& files, const std::string& normal_map, bool y_down = false) {
    SceneDescription d;
    d.material.albedo = files.material.string();
    d.material.normal_map = normal_map;
    d.material.normal_map_y_down = y_down;
    d.technique = Technique::pom;
    d.depth_scale = kDepth;
    d.width = 160;
    d.height = 90;
    d.camera.pitch_deg = 30.0f;
    d.camera.distance = 0.8f;
    d.camera.pitch_deg = 70.0f;
    return build_scene(d);
}

double psnr(const Frame& a, const Frame& b) {
    return compare_frames(a, b, {kSize, kSize}).color_psnr;
}

TEST(NormalMap, DecodedAsDataInBothConventions) {
    const Files files;
    const NormalMap up = load_normal_map(files.dir / "normals.png", false);
    const NormalMap dx = load_normal_map(files.dir / "normals-dx.png", true);
    const TextureLevel& a = up.texture.levels[0];
    const TextureLevel& b = dx.texture.levels[0];
    ASSERT_EQ(a.texels.size(), b.texels.size());
    float worst = 0.0f;
    for (std::size_t i = 0; i < a.texels.size(); ++i) {
        worst = std::max(worst, glm::length(glm::vec3(a.texels[i]) - glm::vec3(b.texels[i])));
        EXPECT_NEAR(glm::length(glm::vec3(a.texels[i])), 1.0f, 1e-5f);  // renormalised
    }
    // The two files store green as g and 1 - g, each rounded to 16 bits: 2^-15 apart at most.
    EXPECT_LT(worst, 1e-4f);
    const NormalMap flat = load_normal_map(files.dir / "flat.png", false);
    // 8-bit 128 is 0.50196: (0.0039, 0.0039, 1) renormalised.
    EXPECT_NEAR(flat.texture.levels[0].texels[0].z, 1.0f, 1e-4f);
}

TEST(NormalMap, FilesThatAreNoNormalMapAreErrors) {
    const testing::TempDir dir;
    ImageF black(2, 2, 3, 0.0f);
    black.at(1, 1, 2) = 1.0f;
    save_png(dir / "black.png", black);
    const std::string e = error_of([&] { load_normal_map(dir / "black.png", false); });
    EXPECT_NE(e.find("black.png' has (0, 0, 0) at pixel (0, 0), not a tangent-space normal"),
              std::string::npos)
        << e;
    ImageF inward(1, 1, 3, 0.5f);
    inward.at(0, 0, 2) = 0.2f;  // z = -0.6
    save_png(dir / "inward.png", inward);
    EXPECT_NE(error_of([&] { load_normal_map(dir / "inward.png", false); }).find("z >= 0"),
              std::string::npos);
    save_png(dir / "grey.png", ImageF(1, 1, 1, 0.5f));
    EXPECT_NE(error_of([&] {
                  load_normal_map(dir / "grey.png", false);
              }).find("has 1 channel (expected RGB"),
              std::string::npos);
}

// PSNR of the display colour, in a close view where the footprint's level is about 0 (further
// away the mips of normals and of heights part: 34.5 dB at distance 2.2, pitch 30): the heights'
// own normals against the heights, above 36 dB (measured 38.7: the normalisation before rather
// than after the bilinear filter, which the specular lobe magnifies at the stones' steep edges);
// the flat map below 30 dB (measured 19.7: the stones' shading is gone), so the map is really
// read; the map read with the wrong green convention 5 dB below the right one (measured
// 17.6), so +v is where the heights say; the DirectX file with --normal-map-y down draws the
// OpenGL file's picture (the files' 16-bit rounding: 99 dB, identical after the 8-bit encode).
TEST(NormalMap, ShadingTakesItsNormalFromTheMap) {
    const Files files;
    const Frame heights = render_cpu(scene_with(files, ""));
    const Frame own = render_cpu(scene_with(files, (files.dir / "normals.png").string()));
    const Frame dx = render_cpu(scene_with(files, (files.dir / "normals-dx.png").string(), true));
    const Frame flat = render_cpu(scene_with(files, (files.dir / "flat.png").string()));
    const Frame wrong =
        render_cpu(scene_with(files, (files.dir / "normals.png").string(), /*y_down=*/true));
    const double own_psnr = psnr(own, heights), flat_psnr = psnr(flat, heights);
    const double wrong_psnr = psnr(wrong, heights);
    std::printf("own normals %.1f dB, flat %.1f dB, green the wrong way %.1f dB, DirectX %.1f dB\n",
                own_psnr, flat_psnr, wrong_psnr, psnr(dx, own));
    EXPECT_GT(own_psnr, 36.0);
    EXPECT_LT(flat_psnr, 30.0);
    EXPECT_LT(wrong_psnr, own_psnr - 5.0);
    EXPECT_GT(psnr(dx, own), 60.0);
    // The seen uv is the heights' either way: the map changes shading only.
    EXPECT_EQ(own.u, heights.u);
    EXPECT_EQ(flat.v, heights.v);
    // Truth shades with the map too: pom with the flat map agrees with truth with it (measured
    // 52.3 dB, as 55.4 without a map), and would not with truth without it (under 30 dB).
    const Scene flat_scene = scene_with(files, (files.dir / "flat.png").string());
    const Frame flat_truth = render_truth(flat_scene, TruthScene(flat_scene));
    const Scene plain_scene = scene_with(files, "");
    const Frame plain_truth = render_truth(plain_scene, TruthScene(plain_scene));
    EXPECT_GT(psnr(flat, flat_truth), 45.0);
    EXPECT_LT(psnr(flat, plain_truth), 30.0);
}

}  // namespace
}  // namespace parallax
