#include "core/contact_sheet.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

// stb_easy_font builds text from axis-aligned quads, which is all a caption needs; its
// functions are static, so including it here keeps them private to this file.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb/stb_easy_font.h>
#pragma GCC diagnostic pop

namespace parallax {
namespace {

constexpr int kGap = 6;          // pixels between tiles
constexpr int kCaption = 24;     // caption strip height, pixels
constexpr int kFontScale = 2;    // stb_easy_font glyphs are ~7 px tall; doubled they read well
constexpr float kSheet = 0.09f;  // background grey (display-encoded)

void fill(ImageF& image, int x0, int y0, int x1, int y1, float value) {
    for (int y = std::max(y0, 0); y < std::min(y1, image.height); ++y) {
        for (int x = std::max(x0, 0); x < std::min(x1, image.width); ++x) {
            for (int c = 0; c < image.channels; ++c) {
                image.at(x, y, c) = value;
            }
        }
    }
}

void draw_text(ImageF& image, int x, int y, const std::string& text) {
    struct QuadVertex {
        float x, y, z;
        unsigned char color[4];
    };
    static thread_local QuadVertex buffer[6000];  // 1500 quads: ~ 120 characters
    std::string copy = text.substr(0, 120);
    const int quads =
        stb_easy_font_print(0.0f, 0.0f, copy.data(), nullptr, buffer, int(sizeof buffer));
    for (int q = 0; q < quads; ++q) {
        const QuadVertex* v = &buffer[q * 4];
        fill(image, x + int(v[0].x) * kFontScale, y + int(v[0].y) * kFontScale,
             x + int(v[2].x) * kFontScale, y + int(v[2].y) * kFontScale, 0.92f);
    }
}

}  // namespace

ImageF contact_sheet(const std::vector<ContactSheetTile>& tiles, int columns) {
    if (tiles.empty() || columns < 1) {
        throw Error("a contact sheet needs at least one image and one column");
    }
    const ImageF& first = *tiles.front().image;
    const int rows = (int(tiles.size()) + columns - 1) / columns;
    const int cell_w = first.width + kGap;
    const int cell_h = first.height + kCaption + kGap;
    ImageF sheet(columns * cell_w + kGap, rows * cell_h + kGap, first.channels, kSheet);
    for (std::size_t i = 0; i < tiles.size(); ++i) {
        const ImageF& tile = *tiles[i].image;
        if (tile.width != first.width || tile.height != first.height ||
            tile.channels != first.channels) {
            throw Error("contact sheet: image '" + tiles[i].caption +
                        "' differs in size from the first");
        }
        const int x0 = kGap + int(i % columns) * cell_w;
        const int y0 = kGap + int(i / columns) * cell_h;
        draw_text(sheet, x0 + 2, y0 + 4, tiles[i].caption);
        for (int y = 0; y < tile.height; ++y) {
            std::copy_n(&tile.at(0, y), std::size_t(tile.width) * tile.channels,
                        &sheet.at(x0, y0 + kCaption + y));
        }
    }
    return sheet;
}

}  // namespace parallax
