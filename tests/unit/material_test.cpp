#include "core/material.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/color.hpp"
#include "core/error.hpp"
#include "core/image_io.hpp"
#include "core/procedural_materials.hpp"
#include "support/temp_dir.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;

// Albedo codes (8-bit) and height codes for a w x h test material.
ImageF albedo_codes(int width, int height) {
    ImageF image(width, height, 3);
    for (std::size_t i = 0; i < image.samples.size(); ++i) {
        image.samples[i] = float((i * 37 + 5) % 256) / 255.0f;
    }
    return image;
}

ImageF height_codes(int width, int height) {
    ImageF image(width, height, 1);
    for (std::size_t i = 0; i < image.samples.size(); ++i) {
        image.samples[i] = float((i * 53 + 11) % 256) / 255.0f;
    }
    return image;
}

ImageF combine_rgba(const ImageF& rgb, const ImageF& grey) {
    ImageF rgba(rgb.width, rgb.height, 4);
    for (int y = 0; y < rgb.height; ++y) {
        for (int x = 0; x < rgb.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                rgba.at(x, y, c) = rgb.at(x, y, c);
            }
            rgba.at(x, y, 3) = grey.at(x, y);
        }
    }
    return rgba;
}

std::string error_message(const auto& action) {
    try {
        action();
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an Error";
    return {};
}

TEST(Color, SrgbDecodeAndEncode) {
    // IEC 61966-2-1 reference values; 1e-4 is the precision the values are quoted to.
    EXPECT_NEAR(srgb_to_linear(128.0f / 255.0f), 0.2158f, 1e-4f);
    EXPECT_NEAR(srgb_to_linear(0.04f), 0.04f / 12.92f, 1e-7f);  // on the linear toe
    EXPECT_EQ(srgb_to_linear(0.0f), 0.0f);
    EXPECT_NEAR(srgb_to_linear(1.0f), 1.0f, 1e-6f);  // one float rounding of pow
    for (int code = 0; code <= 255; ++code) {
        const float encoded = float(code) / 255.0f;
        // Round trip through float pow: a few ulps, far below half an 8-bit code (0.002).
        EXPECT_NEAR(linear_to_srgb(srgb_to_linear(encoded)), encoded, 1e-5f) << code;
    }
}

TEST(Material, RgbaFileAndAlbedoHeightPairAgree) {
    testing::TempDir dir;
    const ImageF albedo = albedo_codes(9, 6);
    const ImageF height = height_codes(9, 6);
    save_png(dir / "albedo.png", albedo);
    save_png(dir / "height.png", height);
    save_png(dir / "combined.png", combine_rgba(albedo, height));

    const Material pair = load_material(dir / "albedo.png", dir / "height.png");
    const Material single = load_material(dir / "combined.png", std::nullopt);
    EXPECT_EQ(pair.rgba.channels, 4);
    EXPECT_EQ(pair.rgba.samples, single.rgba.samples);
    EXPECT_EQ(pair.hash, single.hash);
    EXPECT_EQ(pair.name, "albedo");
    EXPECT_EQ(single.name, "combined");
    // The height is never colour-converted, and row 0 stays the top.
    EXPECT_EQ(single.rgba.at(0, 0, 3), height.at(0, 0));
    EXPECT_EQ(single.rgba.at(8, 5, 3), height.at(8, 5));
}

TEST(Material, AlbedoPngIsDecodedFromSrgb) {
    testing::TempDir dir;
    ImageF rgba(1, 1, 4);
    rgba.samples = {128.0f / 255.0f, 0.0f, 1.0f, 128.0f / 255.0f};
    save_png(dir / "m.png", rgba);
    const Material m = load_material(dir / "m.png", std::nullopt);
    EXPECT_NEAR(m.rgba.at(0, 0, 0), 0.2158f, 1e-4f);  // the quoted sRGB reference precision
    EXPECT_EQ(m.rgba.at(0, 0, 1), 0.0f);
    EXPECT_NEAR(m.rgba.at(0, 0, 2), 1.0f, 1e-6f);    // one float rounding of pow
    EXPECT_EQ(m.rgba.at(0, 0, 3), 128.0f / 255.0f);  // the height is data, not colour
}

TEST(Material, ExrAlbedoIsAlreadyLinear) {
    testing::TempDir dir;
    save_exr(dir / "m.exr", 1, 1, {{"R", {0.5f}}, {"G", {0.25f}}, {"B", {0.125f}}, {"A", {0.75f}}});
    const Material m = load_material(dir / "m.exr", std::nullopt);
    EXPECT_EQ(m.rgba.samples, (std::vector<float>{0.5f, 0.25f, 0.125f, 0.75f}));
}

TEST(Material, GreyAlbedoIsReplicatedAndColourHeightUsesItsFirstChannel) {
    testing::TempDir dir;
    save_exr(dir / "grey.exr", 1, 1, {{"Y", {0.5f}}});
    save_exr(dir / "height.exr", 1, 1, {{"R", {0.2f}}, {"G", {0.9f}}, {"B", {0.9f}}});
    const Material m = load_material(dir / "grey.exr", dir / "height.exr");
    EXPECT_EQ(m.rgba.samples, (std::vector<float>{0.5f, 0.5f, 0.5f, 0.2f}));
}

TEST(Material, GreyAlphaFileHoldsGreyAlbedoAndHeight) {
    testing::TempDir dir;
    save_exr(dir / "m.exr", 1, 1, {{"Y", {0.5f}}, {"A", {0.25f}}});
    const Material m = load_material(dir / "m.exr", std::nullopt);
    EXPECT_EQ(m.rgba.samples, (std::vector<float>{0.5f, 0.5f, 0.5f, 0.25f}));
}

TEST(Material, SixteenBitHeightKeepsItsPrecision) {
    testing::TempDir dir;
    ImageF height(2, 1, 1);
    height.samples = {1234.0f / 65535.0f, 65000.0f / 65535.0f};
    save_png(dir / "albedo.png", albedo_codes(2, 1));
    save_png(dir / "height.png", height, 16);
    const Material m = load_material(dir / "albedo.png", dir / "height.png");
    EXPECT_EQ(m.rgba.at(0, 0, 3), height.samples[0]);
    EXPECT_EQ(m.rgba.at(1, 0, 3), height.samples[1]);
}

TEST(Material, DepthFlagGivesOneMinusValue) {
    testing::TempDir dir;
    const ImageF height = height_codes(4, 3);
    save_png(dir / "albedo.png", albedo_codes(4, 3));
    save_png(dir / "depth.png", height);
    const Material m = load_material(dir / "albedo.png", dir / "depth.png", {.is_depth = true});
    for (int y = 0; y < 3; ++y) {
        for (int x = 0; x < 4; ++x) {
            EXPECT_EQ(m.rgba.at(x, y, 3), 1.0f - height.at(x, y));
        }
    }
}

TEST(Material, FilesOfDifferentSizesAreEnlargedToTheLarger) {
    testing::TempDir dir;
    // A 2x1 albedo (red, blue) and a 4x2 height map: the material is 4x2, the albedo bilinear
    // with repeat wrap between the texel centres, the height as it is.
    save_exr(dir / "albedo.exr", 2, 1,
             {{"R", {1.0f, 0.0f}}, {"G", {0.0f, 0.0f}}, {"B", {0.0f, 1.0f}}});
    const std::vector<float> heights = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f};
    save_exr(dir / "height.exr", 4, 2, {{"Y", heights}});
    const Material m = load_material(dir / "albedo.exr", dir / "height.exr");
    ASSERT_EQ(m.rgba.width, 4);
    ASSERT_EQ(m.rgba.height, 2);
    for (int i = 0; i < 8; ++i) {
        EXPECT_EQ(m.rgba.at(i % 4, i / 4, 3), heights[std::size_t(i)]) << i;
    }
    // Texel centre x + 0.5 of 4 lies at source position (x + 0.5) * 2 / 4 - 0.5: -0.25, 0.25,
    // 0.75, 1.25, so 0.75 of the way to texel 0 (red) from texel 1 (blue, wrapped), then 0.75
    // red, 0.25, and 0.25 (a quarter of the way from texel 1 on to texel 0, wrapped again).
    const float red[] = {0.75f, 0.75f, 0.25f, 0.25f};
    for (int x = 0; x < 4; ++x) {
        for (int y = 0; y < 2; ++y) {
            EXPECT_FLOAT_EQ(m.rgba.at(x, y, 0), red[x]) << x;
            EXPECT_FLOAT_EQ(m.rgba.at(x, y, 2), 1.0f - red[x]) << x;
        }
    }
}

TEST(Material, HeightChannelIsChosenByName) {
    testing::TempDir dir;
    save_exr(dir / "m.exr", 2, 1,
             {{"R", {0.5f, 0.5f}},
              {"G", {0.5f, 0.5f}},
              {"B", {0.5f, 0.5f}},
              {"height", {0.25f, 0.75f}}});
    const Material m = load_material(dir / "m.exr", std::nullopt, {.channel = "height"});
    EXPECT_EQ(m.rgba.at(0, 0, 3), 0.25f);
    EXPECT_EQ(m.rgba.at(1, 0, 3), 0.75f);
    // A PNG's channels by letter: G of an RGB height map.
    ImageF rgb(2, 1, 3);
    rgb.samples = {0.0f, 0.2f, 0.0f, 1.0f, 0.6f, 1.0f};
    save_png(dir / "albedo.png", albedo_codes(2, 1));
    save_png(dir / "rgb.png", rgb, 16);
    const Material g = load_material(dir / "albedo.png", dir / "rgb.png", {.channel = "G"});
    EXPECT_NEAR(g.rgba.at(0, 0, 3), 0.2f, 0.5f / 65535.0f);  // half a 16-bit code
    EXPECT_NEAR(g.rgba.at(1, 0, 3), 0.6f, 0.5f / 65535.0f);
    // A missing channel names the file and the channels it has.
    const std::string message = error_message(
        [&] { load_material(dir / "m.exr", std::nullopt, {.channel = "displacement"}); });
    EXPECT_NE(message.find("no channel 'displacement'"), std::string::npos) << message;
    EXPECT_NE(message.find("its OpenEXR channels: B, G, R, height"), std::string::npos)
        << message;  // OpenEXR keeps them sorted by name
    const std::string png = error_message(
        [&] { load_material(dir / "albedo.png", dir / "rgb.png", {.channel = "A"}); });
    EXPECT_NE(png.find("R, G, B"), std::string::npos) << png;
}

TEST(Material, MidlevelAndScaleRemapTheHeights) {
    testing::TempDir dir;
    // A displacement map around mid-grey: 0.5 on the surface, 0.25 the shell's bottom.
    save_exr(dir / "albedo.exr", 3, 1, {{"Y", {0.5f, 0.5f, 0.5f}}});
    save_exr(dir / "height.exr", 3, 1, {{"Y", {0.5f, 0.375f, 0.25f}}});
    const Material m =
        load_material(dir / "albedo.exr", dir / "height.exr", {.midlevel = 0.5f, .scale = 4.0f});
    EXPECT_EQ(m.rgba.at(0, 0, 3), 1.0f);  // exact: 4 * 0.5 + (1 - 2)
    EXPECT_EQ(m.rgba.at(1, 0, 3), 0.5f);
    EXPECT_EQ(m.rgba.at(2, 0, 3), 0.0f);
    // Depth data is inverted first, then remapped: v = 1 - value.
    save_exr(dir / "depth.exr", 3, 1, {{"Y", {0.5f, 0.625f, 0.75f}}});
    const Material d = load_material(dir / "albedo.exr", dir / "depth.exr",
                                     {.is_depth = true, .midlevel = 0.5f, .scale = 4.0f});
    EXPECT_EQ(d.rgba.samples, m.rgba.samples);
}

TEST(Material, RemapOutsideTheShellNamesTheValueAndAFit) {
    testing::TempDir dir;
    save_exr(dir / "albedo.exr", 3, 1, {{"Y", {0.5f, 0.5f, 0.5f}}});
    save_exr(dir / "height.exr", 3, 1, {{"Y", {0.5f, 0.75f, 0.25f}}});
    // 0.75 rises above the surface at midlevel 0.5.
    const std::string above = error_message(
        [&] { load_material(dir / "albedo.exr", dir / "height.exr", {.midlevel = 0.5f}); });
    EXPECT_NE(above.find((dir / "height.exr").string()), std::string::npos) << above;
    EXPECT_NE(above.find("the value 0.75 at pixel (1, 0)"), std::string::npos) << above;
    EXPECT_NE(above.find("puts at D = 1.25"), std::string::npos) << above;
    EXPECT_NE(above.find("--height-midlevel 0.75 --height-scale 2"), std::string::npos) << above;
    // 0.25 sinks below the shell's bottom at scale 4 from midlevel 0.75: D = 1 - 2 = -1.
    const std::string below = error_message([&] {
        load_material(dir / "albedo.exr", dir / "height.exr", {.midlevel = 0.75f, .scale = 4.0f});
    });
    EXPECT_NE(below.find("the value 0.25 at pixel (2, 0)"), std::string::npos) << below;
    // The fit it names loads.
    const Material fit =
        load_material(dir / "albedo.exr", dir / "height.exr", {.midlevel = 0.75f, .scale = 2.0f});
    EXPECT_EQ(fit.rgba.at(1, 0, 3), 1.0f);
    EXPECT_EQ(fit.rgba.at(2, 0, 3), 0.0f);
    // Values that are no binary fractions: the fit lands on 1 and 0 only to float rounding,
    // which the loader forgives (a millionth) and clamps away.
    save_exr(dir / "odd.exr", 3, 1, {{"Y", {0.1f, 0.37f, 0.83f}}});
    const Material odd = load_material(dir / "albedo.exr", dir / "odd.exr",
                                       {.midlevel = 0.83f, .scale = 1.0f / (0.83f - 0.1f)});
    EXPECT_NEAR(odd.rgba.at(0, 0, 3), 0.0f, 1e-6f);
    EXPECT_NEAR(odd.rgba.at(1, 0, 3), (0.37f - 0.1f) / (0.83f - 0.1f), 1e-6f);
    EXPECT_NEAR(odd.rgba.at(2, 0, 3), 1.0f, 1e-6f);
}

TEST(Material, RgbFileWithoutHeightMapIsAnError) {
    testing::TempDir dir;
    save_png(dir / "albedo.png", albedo_codes(4, 3));
    const std::string message =
        error_message([&] { load_material(dir / "albedo.png", std::nullopt); });
    EXPECT_NE(message.find((dir / "albedo.png").string()), std::string::npos) << message;
    EXPECT_NE(message.find("has no alpha channel to hold the height; pass --height-map FILE"),
              std::string::npos)
        << message;
}

TEST(Material, HeightOutsideTheUnitRangeIsAnError) {
    testing::TempDir dir;
    save_exr(dir / "albedo.exr", 1, 1, {{"Y", {0.5f}}});
    save_exr(dir / "height.exr", 1, 1, {{"Y", {1.5f}}});
    const std::string message =
        error_message([&] { load_material(dir / "albedo.exr", dir / "height.exr"); });
    EXPECT_NE(message.find((dir / "height.exr").string()), std::string::npos) << message;
}

TEST(Material, HashFollowsTheContent) {
    ImageF a(2, 2, 4, 0.5f);
    ImageF b = a;
    EXPECT_EQ(material_hash(a), material_hash(b));
    b.samples[5] = std::nextafter(0.5f, 1.0f);
    EXPECT_NE(material_hash(a), material_hash(b));
    EXPECT_NE(material_hash(ImageF(1, 4, 4)), material_hash(ImageF(4, 1, 4)));
}

// ---- built-in materials -----------------------------------------------------------------------

// Mean and largest |difference| of channel c between column i0 and column i1 (or rows, when
// `rows`), over the whole length of the image.
struct Jumps {
    float mean = 0.0f;
    float max = 0.0f;
};

Jumps jumps_between(const ImageF& image, int c, int i0, int i1, bool rows) {
    Jumps jumps;
    const int length = rows ? image.width : image.height;
    for (int k = 0; k < length; ++k) {
        const float a = rows ? image.at(k, i0, c) : image.at(i0, k, c);
        const float b = rows ? image.at(k, i1, c) : image.at(i1, k, c);
        jumps.mean += std::abs(a - b) / float(length);
        jumps.max = std::max(jumps.max, std::abs(a - b));
    }
    return jumps;
}

// Under repeat wrap the last column (row) is followed by the first. The seam counts as seamless
// when it is no rougher than the roughest pair of neighbouring columns (rows) inside the image:
// its mean jump is at most the largest interior mean jump, and its largest jump at most the
// largest interior jump.
bool seam_is_no_rougher_than_interior(const ImageF& image, int c, bool rows) {
    const int count = rows ? image.height : image.width;
    Jumps interior;
    for (int i = 0; i + 1 < count; ++i) {
        const Jumps j = jumps_between(image, c, i, i + 1, rows);
        interior.mean = std::max(interior.mean, j.mean);
        interior.max = std::max(interior.max, j.max);
    }
    const Jumps seam = jumps_between(image, c, count - 1, 0, rows);
    return seam.mean <= interior.mean && seam.max <= interior.max;
}

class BuiltinMaterial : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinMaterial, IsRgbaInTheUnitRange) {
    const Material m = builtin_material(GetParam(), 64);
    EXPECT_EQ(m.name, GetParam());
    EXPECT_EQ(m.rgba.width, 64);
    EXPECT_EQ(m.rgba.height, 64);
    EXPECT_EQ(m.rgba.channels, 4);
    for (float v : m.rgba.samples) {
        ASSERT_TRUE(v >= 0.0f && v <= 1.0f) << v;
    }
    EXPECT_EQ(m.hash, material_hash(m.rgba));
}

TEST_P(BuiltinMaterial, HeightsUseMostOfTheRange) {
    const Material m = builtin_material(GetParam(), 256);
    float low = 1.0f;
    float high = 0.0f;
    for (int y = 0; y < 256; ++y) {
        for (int x = 0; x < 256; ++x) {
            low = std::min(low, m.rgba.at(x, y, 3));
            high = std::max(high, m.rgba.at(x, y, 3));
        }
    }
    EXPECT_GE(high - low, 0.6f);
}

// The height and each albedo channel, across both seams.
TEST_P(BuiltinMaterial, TilesSeamlessly) {
    const Material m = builtin_material(GetParam(), 256);
    for (bool rows : {false, true}) {
        for (int c = 0; c < 4; ++c) {
            EXPECT_TRUE(seam_is_no_rougher_than_interior(m.rgba, c, rows))
                << (rows ? "rows" : "columns") << ", channel " << c;
        }
    }
}

// The check above can fail: cropping the tile to 15/16 of its width puts its seam through the
// middle of a row of bricks, stones or spikes, against the first column. Not for grates: its
// floor already meets its two-level walls at the full step inside the tile, so no seam can be
// rougher than that; GratesWallsKeepTheirWidth checks its tiling instead (across the seam).
class ContinuousBuiltinMaterial : public ::testing::TestWithParam<std::string> {};

TEST_P(ContinuousBuiltinMaterial, SeamCheckRejectsACroppedTile) {
    const Material m = builtin_material(GetParam(), 256);
    ImageF cropped(240, 256, 4);
    for (int y = 0; y < 256; ++y) {
        for (int x = 0; x < cropped.width; ++x) {
            for (int c = 0; c < 4; ++c) {
                cropped.at(x, y, c) = m.rgba.at(x, y, c);
            }
        }
    }
    bool any_rejected = false;
    for (int c = 0; c < 4; ++c) {
        any_rejected = any_rejected || !seam_is_no_rougher_than_interior(cropped, c, false);
    }
    EXPECT_TRUE(any_rejected);
}

TEST_P(BuiltinMaterial, IsDeterministic) {
    const Material a = builtin_material(GetParam(), 128);
    const Material b = builtin_material(GetParam(), 128);
    EXPECT_EQ(a.hash, b.hash);
    EXPECT_EQ(a.rgba.samples, b.rgba.samples);
}

INSTANTIATE_TEST_SUITE_P(All, BuiltinMaterial, ::testing::ValuesIn(builtin_material_names()));
INSTANTIATE_TEST_SUITE_P(All, ContinuousBuiltinMaterial,
                         ::testing::Values("bricks", "cobbles", "spikes"));

TEST(BuiltinMaterials, NamesAndDefault) {
    EXPECT_EQ(builtin_material_names(),
              (std::vector<std::string>{"bricks", "cobbles", "spikes", "grates"}));
    EXPECT_EQ(builtin_material(kDefaultMaterial, 16).name, "bricks");
}

TEST(BuiltinMaterials, DifferFromEachOther) {
    EXPECT_NE(builtin_material("bricks", 32).hash, builtin_material("cobbles", 32).hash);
    EXPECT_NE(builtin_material("cobbles", 32).hash, builtin_material("spikes", 32).hash);
    EXPECT_NE(builtin_material("spikes", 32).hash, builtin_material("grates", 32).hash);
}

TEST(BuiltinMaterials, UnknownNameListsTheValidNames) {
    const std::string message = error_message([] { builtin_material("marble"); });
    EXPECT_NE(message.find("'marble'"), std::string::npos) << message;
    EXPECT_NE(message.find("bricks, cobbles, spikes, grates"), std::string::npos) << message;
}

TEST(BuiltinMaterials, SizeBelowEightIsAnErrorNamingTheValue) {
    EXPECT_NO_THROW(builtin_material("spikes", 8));
    const std::string message = error_message([] { builtin_material("bricks", 7); });
    EXPECT_NE(message.find("7"), std::string::npos) << message;
}

}  // namespace
}  // namespace parallax
