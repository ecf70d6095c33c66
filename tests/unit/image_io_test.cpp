#include "core/image_io.hpp"

#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "support/temp_dir.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;

// An image whose samples are exact codes k / max_code, varying over pixels and channels.
ImageF coded_image(int width, int height, int channels, int max_code) {
    ImageF image(width, height, channels);
    for (std::size_t i = 0; i < image.samples.size(); ++i) {
        image.samples[i] = float((i * 7919 + 13) % (max_code + 1)) / float(max_code);
    }
    return image;
}

std::vector<unsigned char> read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& path, const std::vector<unsigned char>& bytes) {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

// Expects load_image(path) to throw a parallax::Error whose message names the file and
// contains `expected`.
void expect_load_error(const fs::path& path, const std::string& expected) {
    try {
        load_image(path);
        FAIL() << "expected an Error for " << path;
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path.string()), std::string::npos) << message;
        EXPECT_NE(message.find(expected), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

void expect_same_image(const ImageF& actual, const ImageF& expected) {
    ASSERT_EQ(actual.width, expected.width);
    ASSERT_EQ(actual.height, expected.height);
    ASSERT_EQ(actual.channels, expected.channels);
    // Exact: k / 255 (or k / 65535) survives rounding to the code k and dividing back.
    EXPECT_EQ(actual.samples, expected.samples);
}

class PngRoundTrip : public ::testing::TestWithParam<int> {};

TEST_P(PngRoundTrip, EightBitIsExact) {
    testing::TempDir dir;
    const ImageF image = coded_image(13, 7, GetParam(), 255);
    save_png(dir / "image.png", image, 8);
    expect_same_image(load_image(dir / "image.png"), image);
}

TEST_P(PngRoundTrip, SixteenBitIsExact) {
    testing::TempDir dir;
    const ImageF image = coded_image(13, 7, GetParam(), 65535);
    save_png(dir / "image.png", image, 16);
    expect_same_image(load_image(dir / "image.png"), image);
}

INSTANTIATE_TEST_SUITE_P(Channels, PngRoundTrip, ::testing::Values(1, 2, 3, 4));

TEST(Png, SaveClampsAndRounds) {
    testing::TempDir dir;
    ImageF image(4, 1, 1);
    image.samples = {-0.5f, 1.5f, 0.4f / 255.0f, 0.6f / 255.0f};
    save_png(dir / "clamped.png", image);
    const ImageF loaded = load_image(dir / "clamped.png");
    EXPECT_EQ(loaded.samples, (std::vector<float>{0.0f, 1.0f, 0.0f, 1.0f / 255.0f}));
}

// Written by libpng's own simplified API, so row order and palette expansion are checked
// against an independent writer.
TEST(Png, RowZeroIsTheTopAndPalettesAreExpanded) {
    testing::TempDir dir;
    const fs::path path = dir / "palette.png";
    const std::uint8_t colormap[] = {255, 0, 0, 0, 0, 255};  // entry 0 red, entry 1 blue
    const std::uint8_t indices[] = {0, 1};                   // 1 x 2: top red, bottom blue
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    png.width = 1;
    png.height = 2;
    png.format = PNG_FORMAT_RGB_COLORMAP;
    png.colormap_entries = 2;
    ASSERT_TRUE(png_image_write_to_file(&png, path.c_str(), 0, indices, 0, colormap));

    const ImageF loaded = load_image(path);
    ASSERT_EQ(loaded.channels, 3);
    ASSERT_EQ(loaded.height, 2);
    EXPECT_EQ(loaded.at(0, 0, 0), 1.0f);
    EXPECT_EQ(loaded.at(0, 0, 2), 0.0f);
    EXPECT_EQ(loaded.at(0, 1, 0), 0.0f);
    EXPECT_EQ(loaded.at(0, 1, 2), 1.0f);
}

TEST(Png, SaveRejectsBadBitsAndChannels) {
    testing::TempDir dir;
    EXPECT_THROW(save_png(dir / "a.png", ImageF(2, 2, 3), 12), Error);
    EXPECT_THROW(save_png(dir / "a.png", ImageF(2, 2, 5)), Error);
    EXPECT_THROW(save_png(dir / "a.png", ImageF()), Error);
    EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(Png, SaveIntoAMissingFolderCreatesNothing) {
    testing::TempDir dir;
    const fs::path path = dir / "missing" / "a.png";
    try {
        save_png(path, ImageF(2, 2, 3));
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(Exr, RoundTripIsExact) {
    testing::TempDir dir;
    const int width = 5;
    const int height = 3;
    std::vector<ExrChannel> channels = {{"B", {}}, {"A", {}}, {"hit_u", {}}, {"R", {}}, {"G", {}}};
    for (std::size_t c = 0; c < channels.size(); ++c) {
        for (int i = 0; i < width * height; ++i) {
            channels[c].values.push_back(float(c) * 1.5f - 0.1f * float(i) + 1e-7f * float(i * i));
        }
    }
    save_exr(dir / "aov.exr", width, height, channels);

    int loaded_width = 0;
    int loaded_height = 0;
    const std::vector<ExrChannel> loaded =
        load_exr_channels(dir / "aov.exr", loaded_width, loaded_height);
    EXPECT_EQ(loaded_width, width);
    EXPECT_EQ(loaded_height, height);
    ASSERT_EQ(loaded.size(), channels.size());
    for (const ExrChannel& original : channels) {
        bool found = false;
        for (const ExrChannel& channel : loaded) {
            if (channel.name == original.name) {
                found = true;
                EXPECT_EQ(channel.values, original.values)
                    << channel.name;  // 32-bit float, lossless
            }
        }
        EXPECT_TRUE(found) << original.name;
    }

    const ImageF image = load_image(dir / "aov.exr");
    ASSERT_EQ(image.channels, 4);  // R, G, B, A; other channels are not part of the picture
    constexpr std::size_t kSource[4] = {3, 4, 0, 1};  // R, G, B, A in `channels`
    for (int i = 0; i < width * height; ++i) {
        for (int c = 0; c < 4; ++c) {
            EXPECT_EQ(image.samples[std::size_t(i) * 4 + c], channels[kSource[c]].values[i]);
        }
    }
}

TEST(Exr, GreyFileLoadsAsOneChannel) {
    testing::TempDir dir;
    save_exr(dir / "height.exr", 2, 2, {{"Y", {0.0f, 0.25f, 0.5f, 1.0f}}});
    const ImageF image = load_image(dir / "height.exr");
    EXPECT_EQ(image.channels, 1);
    EXPECT_EQ(image.samples, (std::vector<float>{0.0f, 0.25f, 0.5f, 1.0f}));
}

// Half channels written by OpenEXR directly; these values are exact in half precision.
TEST(Exr, HalfChannelsLoadAsFloat) {
    testing::TempDir dir;
    const fs::path path = dir / "half.exr";
    std::vector<half> r = {half(0.5f), half(-2.0f)};
    std::vector<half> g = {half(0.125f), half(1024.0f)};
    std::vector<half> b = {half(0.0f), half(3.0f)};
    Imf::Header header(2, 1);
    Imf::FrameBuffer frame;
    for (const auto& [name, values] : {std::pair{"R", &r}, {"G", &g}, {"B", &b}}) {
        header.channels().insert(name, Imf::Channel(Imf::HALF));
        frame.insert(name, Imf::Slice(Imf::HALF, reinterpret_cast<char*>(values->data()),
                                      sizeof(half), 2 * sizeof(half)));
    }
    {
        Imf::OutputFile file(path.c_str(), header);
        file.setFrameBuffer(frame);
        file.writePixels(1);
    }
    const ImageF image = load_image(path);
    ASSERT_EQ(image.channels, 3);
    EXPECT_EQ(image.samples, (std::vector<float>{0.5f, 0.125f, 0.0f, -2.0f, 1024.0f, 3.0f}));
}

TEST(Exr, WrongValueCountIsAnErrorAndWritesNothing) {
    testing::TempDir dir;
    const fs::path path = dir / "bad.exr";
    try {
        save_exr(path, 2, 2, {{"R", {1.0f, 2.0f, 3.0f}}});
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path.string()), std::string::npos) << message;
        EXPECT_NE(message.find("'R' has 3 values (expected 4"), std::string::npos) << message;
    }
    EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(LoadErrors, MissingFile) {
    testing::TempDir dir;
    expect_load_error(dir / "missing.png", "does not exist");
}

TEST(LoadErrors, EmptyFile) {
    testing::TempDir dir;
    write_bytes(dir / "empty.png", {});
    expect_load_error(dir / "empty.png", "is empty");
}

TEST(LoadErrors, GarbageWithAPngExtension) {
    testing::TempDir dir;
    write_bytes(dir / "garbage.png", {'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'});
    expect_load_error(dir / "garbage.png", "neither a PNG nor an OpenEXR");
}

TEST(LoadErrors, TruncatedPng) {
    testing::TempDir dir;
    save_png(dir / "full.png", coded_image(64, 64, 3, 255));
    std::vector<unsigned char> bytes = read_bytes(dir / "full.png");
    bytes.resize(bytes.size() / 2);
    write_bytes(dir / "half.png", bytes);
    expect_load_error(dir / "half.png", "corrupt or truncated PNG (libpng: ");
}

TEST(LoadErrors, PngMissingOnlyItsLastChunk) {
    testing::TempDir dir;
    save_png(dir / "full.png", coded_image(16, 16, 1, 255));
    std::vector<unsigned char> bytes = read_bytes(dir / "full.png");
    bytes.resize(bytes.size() - 12);  // the IEND chunk: length, type, CRC, no data
    write_bytes(dir / "no-end.png", bytes);
    expect_load_error(dir / "no-end.png", "corrupt or truncated PNG");
}

TEST(LoadErrors, CorruptPngData) {
    testing::TempDir dir;
    save_png(dir / "full.png", coded_image(32, 32, 3, 255));
    std::vector<unsigned char> bytes = read_bytes(dir / "full.png");
    for (std::size_t i = bytes.size() / 2; i < bytes.size() / 2 + 16; ++i) {
        bytes[i] ^= 0x5a;
    }
    write_bytes(dir / "corrupt.png", bytes);
    expect_load_error(dir / "corrupt.png", "corrupt or truncated PNG");
}

// libpng refuses to write such a file, so a valid one is patched: IHDR's width (bytes 16-19)
// set to 0 and the chunk's CRC (over its type and data, bytes 12-28) recomputed.
TEST(LoadErrors, ZeroWidthPng) {
    testing::TempDir dir;
    save_png(dir / "one.png", ImageF(1, 1, 1));
    std::vector<unsigned char> bytes = read_bytes(dir / "one.png");
    std::fill(bytes.begin() + 16, bytes.begin() + 20, 0);
    const uLong crc = crc32(0, bytes.data() + 12, 17);
    for (int i = 0; i < 4; ++i) {
        bytes[29 + i] = static_cast<unsigned char>(crc >> (24 - 8 * i));
    }
    write_bytes(dir / "zero.png", bytes);
    expect_load_error(dir / "zero.png", "has zero width or height");
}

TEST(LoadErrors, TruncatedExr) {
    testing::TempDir dir;
    std::vector<float> values(64 * 64);
    for (std::size_t i = 0; i < values.size(); ++i) {
        values[i] = float(i % 97) / 97.0f;
    }
    save_exr(dir / "full.exr", 64, 64, {{"R", values}, {"G", values}, {"B", values}});
    std::vector<unsigned char> bytes = read_bytes(dir / "full.exr");
    bytes.resize(bytes.size() / 2);
    write_bytes(dir / "half.exr", bytes);
    expect_load_error(dir / "half.exr", "OpenEXR");
}

TEST(LoadErrors, ExrWithoutPictureChannels) {
    testing::TempDir dir;
    save_exr(dir / "aov.exr", 1, 1, {{"depth", {1.0f}}});
    expect_load_error(dir / "aov.exr", "depth");
}

TEST(ImageFileFormat, DecidedBySignatureNotExtension) {
    testing::TempDir dir;
    save_png(dir / "actually-png.exr", ImageF(1, 1, 1));
    save_exr(dir / "actually-exr.png", 1, 1, {{"Y", {0.5f}}});
    EXPECT_EQ(image_file_format(dir / "actually-png.exr"), ImageFormat::png);
    EXPECT_EQ(image_file_format(dir / "actually-exr.png"), ImageFormat::exr);
    EXPECT_EQ(load_image(dir / "actually-exr.png").samples, std::vector<float>{0.5f});
}

}  // namespace
}  // namespace parallax
