#include "core/image_io.hpp"

#include <png.h>

#include <fmt/format.h>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <set>
#include <system_error>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace parallax {
namespace {

// PNG spec section 5.2 and the OpenEXR file layout's magic number (20000630, little-endian).
constexpr std::array<unsigned char, 8> kPngSignature = {0x89, 'P',  'N',  'G',
                                                        '\r', '\n', 0x1a, '\n'};
constexpr std::array<unsigned char, 4> kExrMagic = {0x76, 0x2f, 0x31, 0x01};

std::string quoted(const std::filesystem::path& path) {
    return fmt::format("'{}'", path.string());
}

// Throws the "missing / not a file / unreadable" errors shared by every reader.
void check_input_file(const std::filesystem::path& path) {
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path, error);
    if (!std::filesystem::exists(status)) {
        throw Error("image file " + quoted(path) + " does not exist");
    }
    if (!std::filesystem::is_regular_file(status)) {
        throw Error("image file " + quoted(path) +
                    " is not a regular file (expected a PNG or OpenEXR image)");
    }
}

// The first `limit` bytes of the file (all of it when it is shorter).
std::vector<unsigned char> read_bytes(const std::filesystem::path& path, std::size_t limit) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw Error("image file " + quoted(path) + " cannot be opened for reading");
    }
    std::vector<unsigned char> bytes(limit);
    in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(limit));
    if (in.bad()) {
        throw Error("image file " + quoted(path) + " could not be read");
    }
    bytes.resize(std::size_t(in.gcount()));
    return bytes;
}

template <std::size_t N>
bool starts_with(const std::vector<unsigned char>& bytes, const std::array<unsigned char, N>& sig) {
    return bytes.size() >= N && std::equal(sig.begin(), sig.end(), bytes.begin());
}

ImageFormat format_of(const std::filesystem::path& path, const std::vector<unsigned char>& head) {
    if (starts_with(head, kPngSignature)) {
        return ImageFormat::png;
    }
    if (starts_with(head, kExrMagic)) {
        return ImageFormat::exr;
    }
    if (head.empty()) {
        throw Error("image file " + quoted(path) + " is empty (expected a PNG or OpenEXR image)");
    }
    throw Error("image file " + quoted(path) +
                " is neither a PNG nor an OpenEXR image (its first bytes match neither signature)");
}

// ---- PNG, reading -----------------------------------------------------------------------------
// libpng reports errors by longjmp. The functions that call setjmp below keep no C++ object with
// a destructor alive (only plain pointers and PODs), so the jump skips no destructor; the
// libpng structs are owned by a guard in the caller, whose frame the jump never crosses.

// What the libpng callbacks share: the bytes being read, and the last error message.
struct PngState {
    const unsigned char* data;
    std::size_t size;
    std::size_t offset;
    char message[256];
};

struct PngLayout {
    png_uint_32 width;
    png_uint_32 height;
    int channels;
    int bit_depth;  // 8 or 16 after the expansions
    std::size_t row_bytes;
};

void on_png_error(png_structp png, png_const_charp message) {
    auto* state = static_cast<PngState*>(png_get_error_ptr(png));
    std::snprintf(state->message, sizeof state->message, "%s", message);
    png_longjmp(png, 1);
}

// Warnings concern ancillary data (e.g. a bad iCCP profile) that we do not use.
void on_png_warning(png_structp, png_const_charp) {}

void read_png_from_memory(png_structp png, png_bytep out, std::size_t count) {
    auto* state = static_cast<PngState*>(png_get_io_ptr(png));
    if (count > state->size - state->offset) {
        png_error(png, "unexpected end of file");
    }
    std::memcpy(out, state->data + state->offset, count);
    state->offset += count;
}

// Reads the header and sets up the expansions to 8/16-bit grey, grey+alpha, RGB or RGBA. No
// gamma transform is requested, so libpng hands the samples over as stored.
bool read_png_layout(png_structp png, png_infop info, PngLayout* layout) {
    if (setjmp(png_jmpbuf(png))) {
        return false;
    }
    png_read_info(png, info);
    const int color_type = png_get_color_type(png, info);
    if (color_type == PNG_COLOR_TYPE_PALETTE) {
        png_set_palette_to_rgb(png);
    }
    if (color_type == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8) {
        png_set_expand_gray_1_2_4_to_8(png);
    }
    if (png_get_valid(png, info, PNG_INFO_tRNS)) {
        png_set_tRNS_to_alpha(png);
    }
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    layout->width = png_get_image_width(png, info);
    layout->height = png_get_image_height(png, info);
    layout->channels = png_get_channels(png, info);
    layout->bit_depth = png_get_bit_depth(png, info);
    layout->row_bytes = png_get_rowbytes(png, info);
    return true;
}

// Reads every row, then the chunks up to IEND, so a file cut after its pixel data still fails.
bool read_png_rows(png_structp png, png_infop info, png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) {
        return false;
    }
    png_read_image(png, rows);
    png_read_end(png, info);
    return true;
}

struct PngReadGuard {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~PngReadGuard() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

Error corrupt_png(const std::filesystem::path& path, const char* message) {
    return Error("image file " + quoted(path) +
                 " is a corrupt or truncated PNG (libpng: " + message + ")");
}

// libpng rejects a zero width or height as "Invalid IHDR data"; this names the actual problem.
// IHDR is the first chunk: after the signature come its length, its type, width and height
// (big-endian 32-bit each).
void check_png_size(const std::filesystem::path& path, const std::vector<unsigned char>& bytes) {
    const auto word = [&](std::size_t offset) {
        return (std::uint32_t(bytes[offset]) << 24) | (std::uint32_t(bytes[offset + 1]) << 16) |
               (std::uint32_t(bytes[offset + 2]) << 8) | std::uint32_t(bytes[offset + 3]);
    };
    if (bytes.size() >= 24 && std::memcmp(&bytes[12], "IHDR", 4) == 0 &&
        (word(16) == 0 || word(20) == 0)) {
        throw Error("image file " + quoted(path) + " has zero width or height (" +
                    std::to_string(word(16)) + "x" + std::to_string(word(20)) + ")");
    }
}

ImageF read_png(const std::filesystem::path& path, const std::vector<unsigned char>& bytes) {
    check_png_size(path, bytes);
    PngState state{bytes.data(), bytes.size(), 0, {}};
    PngReadGuard guard;
    guard.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, on_png_error, on_png_warning);
    if (guard.png) {
        guard.info = png_create_info_struct(guard.png);
    }
    if (!guard.png || !guard.info) {
        throw Error("out of memory while opening image file " + quoted(path));
    }
    png_set_read_fn(guard.png, &state, read_png_from_memory);

    PngLayout layout{};
    if (!read_png_layout(guard.png, guard.info, &layout)) {
        throw corrupt_png(path, state.message);
    }
    // A header may claim up to 10^6 x 10^6 pixels (libpng's default limit); refuse to allocate
    // for more samples than any image this project uses (2^30, 4 GiB as float).
    if (std::uint64_t(layout.width) * layout.height * layout.channels > (std::uint64_t(1) << 30)) {
        throw Error("image file " + quoted(path) + " is too large (" +
                    std::to_string(layout.width) + "x" + std::to_string(layout.height) +
                    " pixels)");
    }
    std::vector<unsigned char> pixels(layout.row_bytes * layout.height);
    std::vector<png_bytep> rows(layout.height);
    for (png_uint_32 y = 0; y < layout.height; ++y) {
        rows[y] = pixels.data() + y * layout.row_bytes;
    }
    if (!read_png_rows(guard.png, guard.info, rows.data())) {
        throw corrupt_png(path, state.message);
    }

    ImageF image(int(layout.width), int(layout.height), layout.channels);
    if (layout.bit_depth == 16) {
        // PNG stores 16-bit samples big-endian.
        for (std::size_t i = 0; i < image.samples.size(); ++i) {
            const unsigned value = (unsigned(pixels[2 * i]) << 8) | pixels[2 * i + 1];
            image.samples[i] = float(value) / 65535.0f;
        }
    } else {
        for (std::size_t i = 0; i < image.samples.size(); ++i) {
            image.samples[i] = float(pixels[i]) / 255.0f;
        }
    }
    return image;
}

// ---- PNG, writing -----------------------------------------------------------------------------

bool write_png_rows(png_structp png, png_infop info, std::FILE* file, const PngLayout* layout,
                    int color_type, png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) {
        return false;
    }
    png_init_io(png, file);
    png_set_IHDR(png, info, layout->width, layout->height, layout->bit_depth, color_type,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_write_image(png, rows);
    png_write_end(png, nullptr);
    return true;
}

struct PngWriteGuard {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~PngWriteGuard() { png_destroy_write_struct(&png, info ? &info : nullptr); }
};

// Samples as PNG stores them: clamped (NaN as 0), rounded to the nearest code, 16-bit
// big-endian.
std::vector<unsigned char> png_samples(const ImageF& image, int bits) {
    const float max_code = bits == 16 ? 65535.0f : 255.0f;
    std::vector<unsigned char> bytes(image.samples.size() * (bits / 8));
    for (std::size_t i = 0; i < image.samples.size(); ++i) {
        const float sample = image.samples[i];
        const float v = std::isnan(sample) ? 0.0f : std::clamp(sample, 0.0f, 1.0f);
        const auto code = static_cast<unsigned>(std::lround(v * max_code));
        if (bits == 16) {
            bytes[2 * i] = static_cast<unsigned char>(code >> 8);
            bytes[2 * i + 1] = static_cast<unsigned char>(code & 0xff);
        } else {
            bytes[i] = static_cast<unsigned char>(code);
        }
    }
    return bytes;
}

void write_png_file(const std::filesystem::path& target, const std::filesystem::path& temporary,
                    const ImageF& image, int bits) {
    constexpr int kColorTypes[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                                   PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
    std::vector<unsigned char> bytes = png_samples(image, bits);
    const std::size_t row_bytes = std::size_t(image.width) * image.channels * (bits / 8);
    std::vector<png_bytep> rows(image.height);
    for (int y = 0; y < image.height; ++y) {
        rows[y] = bytes.data() + y * row_bytes;
    }

    PngState state{nullptr, 0, 0, {}};  // writing uses only its message buffer
    PngWriteGuard guard;
    guard.png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, on_png_error, on_png_warning);
    if (guard.png) {
        guard.info = png_create_info_struct(guard.png);
    }
    if (!guard.png || !guard.info) {
        throw Error("out of memory while writing image file " + quoted(target));
    }
    std::FILE* file = std::fopen(temporary.c_str(), "wb");
    if (!file) {
        throw Error("cannot create output file " + quoted(target) + ": " + std::strerror(errno));
    }
    const PngLayout layout{png_uint_32(image.width), png_uint_32(image.height), image.channels,
                           bits, row_bytes};
    const bool written = write_png_rows(guard.png, guard.info, file, &layout,
                                        kColorTypes[image.channels - 1], rows.data());
    const bool closed = std::fclose(file) == 0;
    if (!written) {
        throw Error("cannot write output file " + quoted(target) + " (libpng: " + state.message +
                    ")");
    }
    if (!closed) {
        throw Error("cannot write output file " + quoted(target) + ": " + std::strerror(errno));
    }
}

// ---- OpenEXR ----------------------------------------------------------------------------------

struct ExrSize {
    int width;
    int height;
};

ExrSize exr_size(const std::filesystem::path& path, const Imf::Header& header) {
    const Imath::Box2i window = header.dataWindow();
    const std::int64_t width = std::int64_t(window.max.x) - window.min.x + 1;
    const std::int64_t height = std::int64_t(window.max.y) - window.min.y + 1;
    if (width <= 0 || height <= 0) {
        throw Error("image file " + quoted(path) + " has zero width or height");
    }
    // The same limit as for PNG: at most 2^30 float samples of 4 channels.
    if (width * height > (std::int64_t(1) << 28)) {
        throw Error("image file " + quoted(path) + " is too large (" + std::to_string(width) + "x" +
                    std::to_string(height) + " pixels)");
    }
    return {int(width), int(height)};
}

// Reads the named channels as float into one interleaved buffer (names.size() floats per
// pixel, channel i at offset i). OpenEXR converts half and uint samples to float itself.
void read_exr_channels(const std::filesystem::path& path, Imf::InputFile& file, ExrSize size,
                       const std::vector<std::string>& names, float* data) {
    const Imath::Box2i window = file.header().dataWindow();
    const std::size_t stride = names.size() * sizeof(float);
    Imf::FrameBuffer frame;
    for (std::size_t i = 0; i < names.size(); ++i) {
        const Imf::Channel* channel = file.header().channels().findChannel(names[i]);
        if (channel->xSampling != 1 || channel->ySampling != 1) {
            throw Error("image file " + quoted(path) + " has a subsampled channel '" + names[i] +
                        "' (expected every channel at full resolution)");
        }
        frame.insert(names[i], Imf::Slice::Make(Imf::FLOAT, data + i, window, stride,
                                                stride * std::size_t(size.width)));
    }
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
}

// The channels load_image reads, in order: R,G,B[,A], or Y[,A], or R[,A] alone.
std::vector<std::string> image_channel_names(const std::filesystem::path& path,
                                             const Imf::ChannelList& list) {
    const auto has = [&](const char* name) { return list.findChannel(name) != nullptr; };
    std::vector<std::string> names;
    if (has("R") && has("G") && has("B")) {
        names = {"R", "G", "B"};
    } else if (has("Y")) {
        names = {"Y"};
    } else if (has("R") && !has("G") && !has("B")) {
        names = {"R"};
    } else {
        std::string found;
        for (auto it = list.begin(); it != list.end(); ++it) {
            found += (found.empty() ? "" : ", ") + std::string(it.name());
        }
        throw Error("image file " + quoted(path) + " has the OpenEXR channels " + found +
                    " (expected R,G,B or Y, each optionally with A)");
    }
    if (has("A")) {
        names.push_back("A");
    }
    return names;
}

// Runs `read` on the opened file; OpenEXR's exceptions become parallax::Error naming the file.
// A file whose chunks are not all present is refused before `read` allocates for the size its
// header claims (up to 2^28 pixels). docs/reliability.md says what this does not catch.
template <class Read>
auto with_exr_file(const std::filesystem::path& path, Read read) {
    try {
        Imf::InputFile file(path.c_str());
        if (!file.isComplete()) {
            throw Error("image file " + quoted(path) +
                        " is a truncated OpenEXR file (not every pixel is present)");
        }
        return read(file);
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error("image file " + quoted(path) +
                    " is a corrupt or unreadable OpenEXR file (OpenEXR: " + e.what() + ")");
    }
}

ImageF read_exr_image(const std::filesystem::path& path) {
    return with_exr_file(path, [&](Imf::InputFile& file) {
        const std::vector<std::string> names = image_channel_names(path, file.header().channels());
        const ExrSize size = exr_size(path, file.header());
        ImageF image(size.width, size.height, int(names.size()));
        read_exr_channels(path, file, size, names, image.samples.data());
        return image;
    });
}

}  // namespace

ImageFormat image_file_format(const std::filesystem::path& path) {
    check_input_file(path);
    return format_of(path, read_bytes(path, kPngSignature.size()));
}

ImageF load_image(const std::filesystem::path& path) {
    if (image_file_format(path) == ImageFormat::exr) {
        return read_exr_image(path);
    }
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (error) {
        throw Error("image file " + quoted(path) + " could not be read: " + error.message());
    }
    return read_png(path, read_bytes(path, std::size_t(size)));
}

void save_png(const std::filesystem::path& path, const ImageF& image, int bits) {
    if (bits != 8 && bits != 16) {
        throw Error("cannot write PNG file " + quoted(path) + " with " + std::to_string(bits) +
                    " bits per sample (expected 8 or 16)");
    }
    if (image.channels < 1 || image.channels > 4) {
        throw Error("cannot write PNG file " + quoted(path) + " from an image with " +
                    std::to_string(image.channels) + " channels (expected 1 to 4)");
    }
    if (image.width <= 0 || image.height <= 0 ||
        image.samples.size() != std::size_t(image.width) * image.height * image.channels) {
        throw Error("cannot write PNG file " + quoted(path) +
                    " from an empty or inconsistent image (" + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + ")");
    }
    write_file_atomically(path, [&](const std::filesystem::path& temporary) {
        write_png_file(path, temporary, image, bits);
    });
}

void save_exr(const std::filesystem::path& path, int width, int height,
              const std::vector<ExrChannel>& channels) {
    const std::string what = "cannot write OpenEXR file " + quoted(path);
    if (width <= 0 || height <= 0) {
        throw Error(what + " of size " + std::to_string(width) + "x" + std::to_string(height) +
                    " (expected a positive width and height)");
    }
    if (channels.empty()) {
        throw Error(what + " without channels (expected at least one)");
    }
    std::set<std::string> names;
    for (const ExrChannel& channel : channels) {
        if (channel.name.empty() || !names.insert(channel.name).second) {
            throw Error(what + ": channel name '" + channel.name + "' is empty or repeated");
        }
        if (channel.values.size() != std::size_t(width) * height) {
            throw Error(what + ": channel '" + channel.name + "' has " +
                        std::to_string(channel.values.size()) + " values (expected " +
                        std::to_string(std::size_t(width) * height) + " for " +
                        std::to_string(width) + "x" + std::to_string(height) + ")");
        }
    }
    write_file_atomically(path, [&](const std::filesystem::path& temporary) {
        try {
            Imf::Header header(width, height);
            header.compression() = Imf::ZIP_COMPRESSION;
            Imf::FrameBuffer frame;
            for (const ExrChannel& channel : channels) {
                header.channels().insert(channel.name, Imf::Channel(Imf::FLOAT));
                // OpenEXR's slices take non-const pointers, but writing only reads them.
                char* base = reinterpret_cast<char*>(const_cast<float*>(channel.values.data()));
                frame.insert(channel.name, Imf::Slice(Imf::FLOAT, base, sizeof(float),
                                                      sizeof(float) * std::size_t(width)));
            }
            Imf::OutputFile file(temporary.c_str(), header);
            file.setFrameBuffer(frame);
            file.writePixels(height);
        } catch (const std::exception& e) {
            throw Error(what + " (OpenEXR: " + e.what() + ")");
        }
    });
}

std::vector<ExrChannel> load_exr_channels(const std::filesystem::path& path, int& width,
                                          int& height) {
    if (image_file_format(path) != ImageFormat::exr) {
        throw Error("image file " + quoted(path) + " is not an OpenEXR file");
    }
    return with_exr_file(path, [&](Imf::InputFile& file) {
        std::vector<std::string> names;
        for (auto it = file.header().channels().begin(); it != file.header().channels().end();
             ++it) {
            names.push_back(it.name());
        }
        const ExrSize size = exr_size(path, file.header());
        std::vector<float> interleaved(std::size_t(size.width) * size.height * names.size());
        read_exr_channels(path, file, size, names, interleaved.data());
        std::vector<ExrChannel> channels(names.size());
        for (std::size_t c = 0; c < names.size(); ++c) {
            channels[c].name = names[c];
            channels[c].values.resize(std::size_t(size.width) * size.height);
            for (std::size_t i = 0; i < channels[c].values.size(); ++i) {
                channels[c].values[i] = interleaved[i * names.size() + c];
            }
        }
        width = size.width;
        height = size.height;
        return channels;
    });
}

namespace {

std::string joined(const std::vector<std::string>& names) {
    std::string list;
    for (const std::string& name : names) {
        list += (list.empty() ? "" : ", ") + name;
    }
    return list;
}

// The names load_image_channel takes for a PNG's channels, by channel count.
std::vector<std::string> png_channel_names(int channels) {
    switch (channels) {
        case 1:
            return {"Y"};
        case 2:
            return {"Y", "A"};
        case 3:
            return {"R", "G", "B"};
        default:
            return {"R", "G", "B", "A"};
    }
}

}  // namespace

ImageF load_image_channel(const std::filesystem::path& path, const std::string& name) {
    if (image_file_format(path) == ImageFormat::exr) {
        return with_exr_file(path, [&](Imf::InputFile& file) {
            const Imf::ChannelList& list = file.header().channels();
            if (list.findChannel(name) == nullptr) {
                std::vector<std::string> names;
                for (auto it = list.begin(); it != list.end(); ++it) {
                    names.push_back(it.name());
                }
                throw Error("image file " + quoted(path) + " has no channel '" + name +
                            "' (its OpenEXR channels: " + joined(names) + ")");
            }
            const ExrSize size = exr_size(path, file.header());
            ImageF image(size.width, size.height, 1);
            read_exr_channels(path, file, size, {name}, image.samples.data());
            return image;
        });
    }
    const ImageF image = load_image(path);
    const std::vector<std::string> names = png_channel_names(image.channels);
    const auto found = std::find(names.begin(), names.end(), name);
    if (found == names.end()) {
        throw Error("image file " + quoted(path) + " has no channel '" + name +
                    "' (a PNG's channels are named " + joined(names) + " here)");
    }
    const int channel = int(found - names.begin());
    ImageF grey(image.width, image.height, 1);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            grey.at(x, y) = image.at(x, y, channel);
        }
    }
    return grey;
}

}  // namespace parallax
