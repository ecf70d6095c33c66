#include "view_screenshot.hpp"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <vector>

#include <epoxy/gl.h>

#include "core/image_io.hpp"

namespace parallax::cli {

void save_screenshot(const std::filesystem::path& path, glm::ivec2 size) {
    std::vector<std::uint8_t> rgb(std::size_t(size.x) * size.y * 3);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);  // rows of 3-byte pixels are not 4-byte aligned
    glReadPixels(0, 0, size.x, size.y, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
    // GL's rows start at the bottom, an image's at the top; code / 255 round-trips exactly
    // through save_png's rounding.
    ImageF image(size.x, size.y, 3);
    const std::size_t row = std::size_t(size.x) * 3;
    for (int y = 0; y < size.y; ++y) {
        const std::uint8_t* source = &rgb[std::size_t(size.y - 1 - y) * row];
        for (std::size_t i = 0; i < row; ++i) {
            image.samples[std::size_t(y) * row + i] = float(source[i]) / 255.0f;
        }
    }
    save_png(path, image, 8);
}

std::filesystem::path timestamped_screenshot_path() {
    const auto now = std::chrono::system_clock::now();
    const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
    const auto milliseconds =
        std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() %
        1000;
    std::tm local{};
    localtime_r(&seconds, &local);
    char name[64];
    const std::size_t length =
        std::strftime(name, sizeof name, "parallax-view-%Y%m%d-%H%M%S", &local);
    std::snprintf(name + length, sizeof name - length, "-%03d.png", int(milliseconds));
    return name;
}

}  // namespace parallax::cli
