#include "eval/heatmap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace parallax {
namespace {

// matplotlib's "inferno" (van der Walt & Smith) at t = 0, 1/9, ..., 1, sRGB: ten control
// points are enough for linear interpolation to stay within a few codes of the full table.
const std::array<glm::vec3, 10> kInferno = {{
    {0x00 / 255.0f, 0x00 / 255.0f, 0x04 / 255.0f},
    {0x1b / 255.0f, 0x0c / 255.0f, 0x41 / 255.0f},
    {0x4a / 255.0f, 0x0c / 255.0f, 0x6b / 255.0f},
    {0x78 / 255.0f, 0x1c / 255.0f, 0x6d / 255.0f},
    {0xa5 / 255.0f, 0x2c / 255.0f, 0x60 / 255.0f},
    {0xcf / 255.0f, 0x44 / 255.0f, 0x46 / 255.0f},
    {0xed / 255.0f, 0x69 / 255.0f, 0x25 / 255.0f},
    {0xfb / 255.0f, 0x9b / 255.0f, 0x06 / 255.0f},
    {0xf7 / 255.0f, 0xd1 / 255.0f, 0x3d / 255.0f},
    {0xfc / 255.0f, 0xff / 255.0f, 0xa4 / 255.0f},
}};

glm::vec3 inferno(float t) {
    const float x = std::clamp(t, 0.0f, 1.0f) * float(kInferno.size() - 1);
    const std::size_t i = std::min<std::size_t>(std::size_t(x), kInferno.size() - 2);
    return glm::mix(kInferno[i], kInferno[i + 1], x - float(i));
}

std::string hex(glm::vec3 c) {
    char text[8];
    std::snprintf(text, sizeof text, "#%02x%02x%02x", int(std::lround(c.r * 255.0f)),
                  int(std::lround(c.g * 255.0f)), int(std::lround(c.b * 255.0f)));
    return text;
}

}  // namespace

float heat_scale_position(float texels) {
    return std::clamp(std::log2(1.0f + std::max(texels, 0.0f)) / std::log2(1.0f + kHeatMaxTexels),
                      0.0f, 1.0f);
}

glm::vec3 heat_color(float texels) {
    return inferno(heat_scale_position(texels));
}

ImageF uv_error_heatmap(const PixelErrors& errors) {
    ImageF image(errors.width, errors.height, 3);
    for (std::size_t p = 0; p < std::size_t(errors.width) * errors.height; ++p) {
        const glm::vec3 c = errors.coverage_mismatch[p] ? kHeatCoverageMismatch
                            : errors.uv_error_texels[p] < 0.0f
                                ? kHeatUncovered
                                : heat_color(errors.uv_error_texels[p]);
        image.samples[3 * p + 0] = c.r;
        image.samples[3 * p + 1] = c.g;
        image.samples[3 * p + 2] = c.b;
    }
    return image;
}

std::string heat_legend_svg(int width) {
    const int bar_x = 10, bar_y = 24, bar_h = 18;
    const int bar_w = width - 2 * bar_x;
    std::ostringstream s;
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"legend\" width=\"" << width
      << "\" height=\"104\" viewBox=\"0 0 " << width << " 104\" role=\"img\" "
      << "aria-label=\"uv error colour scale\">\n"
      << "<defs><linearGradient id=\"heat-ramp\" x1=\"0\" x2=\"1\" y1=\"0\" y2=\"0\">\n";
    // The stops are the ramp itself sampled finely, so the legend is the scale the images use.
    constexpr int kStops = 32;
    for (int i = 0; i <= kStops; ++i) {
        const float t = float(i) / kStops;
        s << "<stop offset=\"" << t << "\" stop-color=\"" << hex(inferno(t)) << "\"/>\n";
    }
    s << "</linearGradient></defs>\n"
      << "<text x=\"" << bar_x << "\" y=\"15\" class=\"legend-title\">uv error, texels "
      << "(log scale: log2(1 + e))</text>\n"
      << "<rect x=\"" << bar_x << "\" y=\"" << bar_y << "\" width=\"" << bar_w << "\" height=\""
      << bar_h << "\" fill=\"url(#heat-ramp)\"/>\n";
    for (const float tick : {0.0f, 0.25f, 0.5f, 1.0f, 2.0f, 4.0f, 8.0f, 16.0f}) {
        const float x = bar_x + heat_scale_position(tick) * bar_w;
        s << "<line x1=\"" << x << "\" x2=\"" << x << "\" y1=\"" << bar_y + bar_h << "\" y2=\""
          << bar_y + bar_h + 5 << "\" stroke=\"currentColor\"/>"
          << "<text x=\"" << x << "\" y=\"" << bar_y + bar_h + 17 << "\" text-anchor=\"middle\">"
          << tick << (tick == kHeatMaxTexels ? "+" : "") << "</text>\n";
    }
    const int swatch_y = bar_y + bar_h + 30;
    s << "<rect x=\"" << bar_x << "\" y=\"" << swatch_y << "\" width=\"14\" height=\"14\" fill=\""
      << hex(kHeatUncovered) << "\"/><text x=\"" << bar_x + 20 << "\" y=\"" << swatch_y + 12
      << "\">neither covers the pixel</text>\n"
      << "<rect x=\"" << bar_x + 220 << "\" y=\"" << swatch_y << "\" width=\"14\" height=\"14\" "
      << "fill=\"" << hex(kHeatCoverageMismatch) << "\"/><text x=\"" << bar_x + 240 << "\" y=\""
      << swatch_y + 12 << "\">only one covers it (wrong silhouette)</text>\n"
      << "</svg>\n";
    return s.str();
}

}  // namespace parallax
