// Golden images: the default scene (SceneDescription's defaults at 256x144) per technique,
// compared with tests/golden/<technique>.png. Set PARALLAX_UPDATE_GOLDEN=1 to rewrite them
// after an intended change (and look at them before committing). A technique that reads baked
// data renders with a small bake made here (attach_small_baked_data), so its golden pins that
// bake as well as the renderer.
//
// Tolerance: the same code on the same kind of machine renders bit-identical 8-bit images, the
// small bakes included (vdm's 16² table measured bit-identical across bakes, processes and
// thread counts; tests/bake/vdm_compress_test.cpp keeps the compression so). What may differ
// elsewhere is libm's last bit in pow/exp2/log2, which moves a colour by at most one 8-bit step
// and, rarely, a pixel on a steep POM step by more; and a bake's hit distances, which Embree's
// kernels for another instruction set may round differently, moving a quantized factor by a
// step. So: PSNR >= 50 dB and at most 0.2 % of pixels off by more than 2/255.
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "core/frame_io.hpp"
#include "core/image_io.hpp"
#include "core/scene.hpp"
#include "cpu/cpu_renderer.hpp"
#include "support/small_baked_data.hpp"

namespace parallax {
namespace {

class Golden : public ::testing::TestWithParam<Technique> {};

std::filesystem::path golden_path(Technique t) {
    return std::filesystem::path(PARALLAX_SOURCE_DIR) / "tests" / "golden" /
           (std::string(technique_info(t).name) + ".png");
}

TEST_P(Golden, DefaultSceneMatches) {
    SceneDescription d;
    d.technique = GetParam();
    d.width = 256;
    d.height = 144;
    Scene scene = build_scene(d);
    testing::attach_small_baked_data(scene);
    const ImageF rendered = color_for_display(render_cpu(scene));
    const std::filesystem::path path = golden_path(d.technique);
    if (std::getenv("PARALLAX_UPDATE_GOLDEN") != nullptr) {
        save_png(path, rendered, 8);
        GTEST_SKIP() << "rewrote " << path;
    }
    ASSERT_TRUE(std::filesystem::exists(path))
        << path << " missing: run with PARALLAX_UPDATE_GOLDEN=1";
    const ImageF golden = load_image(path);
    ASSERT_EQ(golden.width, rendered.width);
    ASSERT_EQ(golden.height, rendered.height);
    ASSERT_EQ(golden.channels, rendered.channels);
    double squared = 0.0;
    int far_off = 0;
    for (std::size_t i = 0; i < golden.samples.size(); ++i) {
        // Compare the 8-bit values the PNG holds.
        const double a = std::round(std::clamp(rendered.samples[i], 0.0f, 1.0f) * 255.0);
        const double b = std::round(golden.samples[i] * 255.0);
        squared += (a - b) * (a - b);
        far_off += std::fabs(a - b) > 2.0;
    }
    const double mse = squared / double(golden.samples.size());
    const double psnr = mse == 0.0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
    EXPECT_GE(psnr, 50.0) << technique_info(d.technique).name;
    EXPECT_LE(double(far_off) / double(golden.samples.size()), 0.002)
        << technique_info(d.technique).name;
}

std::vector<Technique> every_technique() {
    std::vector<Technique> all;
    for (const TechniqueInfo& t : shader_techniques())
        all.push_back(t.id);
    return all;
}

INSTANTIATE_TEST_SUITE_P(AllTechniques, Golden, ::testing::ValuesIn(every_technique()),
                         [](const ::testing::TestParamInfo<Technique>& param) {
                             std::string name = technique_info(param.param).name;
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

}  // namespace
}  // namespace parallax
