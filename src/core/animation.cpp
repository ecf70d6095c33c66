#include "core/animation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include <webp/encode.h>
#include <webp/mux.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace parallax {
namespace {

constexpr float kQuality = 80.0f;  // libwebp's scale 0..100; 80 keeps texture detail legible

struct EncoderDeleter {
    void operator()(WebPAnimEncoder* encoder) const { WebPAnimEncoderDelete(encoder); }
};
struct PictureGuard {
    WebPPicture picture;
    PictureGuard() { WebPPictureInit(&picture); }
    ~PictureGuard() { WebPPictureFree(&picture); }
};
struct DataGuard {
    WebPData data;
    DataGuard() { WebPDataInit(&data); }
    ~DataGuard() { WebPDataClear(&data); }
};

std::vector<std::uint8_t> to_rgb8(const ImageF& image) {
    std::vector<std::uint8_t> rgb(image.samples.size());
    std::transform(image.samples.begin(), image.samples.end(), rgb.begin(), [](float x) {
        return std::uint8_t(std::lround(std::clamp(x, 0.0f, 1.0f) * 255.0f));
    });
    return rgb;
}

void check_frames(const std::string& name, const std::vector<ImageF>& frames, int frame_ms) {
    if (frames.empty()) {
        throw Error("animation '" + name + "': no frames to write");
    }
    if (frame_ms < 1) {
        throw Error("animation '" + name + "': frame time must be >= 1 ms, got " +
                    std::to_string(frame_ms));
    }
    const ImageF& first = frames.front();
    for (const ImageF& frame : frames) {
        if (frame.channels != 3 || frame.width != first.width || frame.height != first.height ||
            frame.width < 1 || frame.height < 1) {
            throw Error("animation '" + name +
                        "': every frame must be RGB (3 channels) of the first frame's size");
        }
    }
}

}  // namespace

void save_animated_webp(const std::filesystem::path& path, const std::vector<ImageF>& frames,
                        int frame_ms) {
    const std::string name = path.string();
    check_frames(name, frames, frame_ms);
    const int width = frames.front().width;
    const int height = frames.front().height;

    WebPAnimEncoderOptions options;
    WebPConfig config;
    if (!WebPAnimEncoderOptionsInit(&options) || !WebPConfigInit(&config)) {
        throw Error("animation '" + name + "': libwebp version mismatch");
    }
    options.anim_params.loop_count = 0;  // forever
    config.lossless = 0;
    config.quality = kQuality;
    std::unique_ptr<WebPAnimEncoder, EncoderDeleter> encoder(
        WebPAnimEncoderNew(width, height, &options));
    if (!encoder) {
        throw Error("animation '" + name + "': cannot create the WebP encoder");
    }
    const auto fail = [&](const char* what) {
        return Error("animation '" + name + "': " + what + ": " +
                     WebPAnimEncoderGetError(encoder.get()));
    };
    int timestamp = 0;
    for (const ImageF& frame : frames) {
        PictureGuard picture;
        picture.picture.width = width;
        picture.picture.height = height;
        picture.picture.use_argb = 1;
        const std::vector<std::uint8_t> rgb = to_rgb8(frame);
        if (!WebPPictureImportRGB(&picture.picture, rgb.data(), width * 3)) {
            throw Error("animation '" + name + "': out of memory importing a frame");
        }
        if (!WebPAnimEncoderAdd(encoder.get(), &picture.picture, timestamp, &config)) {
            throw fail("cannot encode a frame");
        }
        timestamp += frame_ms;
    }
    // A last, empty frame marks the end time, so the final real frame lasts frame_ms as well.
    if (!WebPAnimEncoderAdd(encoder.get(), nullptr, timestamp, nullptr)) {
        throw fail("cannot finish the animation");
    }
    DataGuard webp;
    if (!WebPAnimEncoderAssemble(encoder.get(), &webp.data)) {
        throw fail("cannot assemble the animation");
    }
    write_file_atomically(path, [&](const std::filesystem::path& temporary) {
        std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(temporary.c_str(), "wb"),
                                                             std::fclose);
        if (!file ||
            std::fwrite(webp.data.bytes, 1, webp.data.size, file.get()) != webp.data.size) {
            throw Error("cannot write animation '" + name + "'");
        }
        if (std::fclose(file.release()) != 0) {
            throw Error("cannot write animation '" + name + "'");
        }
    });
}

}  // namespace parallax
