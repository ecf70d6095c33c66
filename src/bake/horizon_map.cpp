#include "bake/horizon_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>
#include <string>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "core/error.hpp"
#include "core/shared_types.hpp"

namespace parallax {

void check_horizon_azimuths(int azimuths, const char* flag) {
    if (azimuths < 4 || azimuths % 4 != 0 || azimuths > shader::MAX_HORIZON_AZIMUTHS) {
        throw Error(fmt::format("{}: expected a multiple of 4 in [4, {}], got {}", flag,
                                shader::MAX_HORIZON_AZIMUTHS, azimuths));
    }
}

float HeightField::at(int x, int y) const {
    const int xm = ((x % width) + width) % width;
    const int ym = ((y % height) + height) % height;
    return heights[std::size_t(ym) * std::size_t(width) + std::size_t(xm)];
}

HeightField level0_heights(const Texture2D& material) {
    const TextureLevel& level = material.levels.at(0);
    HeightField f;
    f.width = level.width;
    f.height = level.height;
    f.heights.reserve(level.texels.size());
    for (const glm::vec4& t : level.texels) {
        f.heights.push_back(t.a);
        f.highest = std::max(f.highest, t.a);
    }
    return f;
}

namespace {

// The largest slope (h(t) - h0) / t over t in [t0, t1] of the cell (i, j)'s bilinear patch,
// the ray at cell-space position origin + t dir; t0 = 0 takes the limit t -> 0 (the slope of
// the field at the origin along the ray).
double cell_slope(const HeightField& f, int i, int j, double ox, double oy, double dx, double dy,
                  double t0, double t1, double h0) {
    const double h00 = f.at(i, j);
    const double h10 = f.at(i + 1, j);
    const double h01 = f.at(i, j + 1);
    const double h11 = f.at(i + 1, j + 1);
    const double a = h10 - h00;
    const double b = h01 - h00;
    const double c = h00 - h10 - h01 + h11;
    // The cell-local position (ax + bx t, ay + by t) in the bilinear form h00 + a fx + b fy +
    // c fx fy: a quadratic c0 + c1 t + c2 t².
    const double ax = ox - i;
    const double ay = oy - j;
    const double c2 = c * dx * dy;
    const double c1 = a * dx + b * dy + c * (ax * dy + ay * dx);
    const double c0 = h00 + a * ax + b * ay + c * ax * ay;
    const auto slope = [&](double t) { return (c0 + c1 * t + c2 * t * t - h0) / t; };
    // From the origin itself (a corner, so c0 = h0) the slope is c1 + c2 t: at t -> 0, c1.
    double best = std::max(t0 > 0.0 ? slope(t0) : c1, slope(t1));
    if (c2 != 0.0) {
        const double r = (c0 - h0) / c2;
        if (r > 0.0) {
            const double t = std::sqrt(r);
            if (t > t0 && t < t1) {
                best = std::max(best, slope(t));
            }
        }
    }
    return best;
}

}  // namespace

double horizon_slope(const HeightField& f, int x, int y, double phi) {
    const double h0 = f.at(x, y);
    const double highest = f.highest;
    // The ray in cell space (texel centres at the integer points): per uv unit it moves W cos phi
    // cells along x and H sin phi along y.
    double dx = f.width * std::cos(phi);
    double dy = f.height * std::sin(phi);
    if (std::fabs(dx) < 1e-12) {
        dx = 0.0;
    }
    if (std::fabs(dy) < 1e-12) {
        dy = 0.0;
    }
    const double ox = x;
    const double oy = y;
    // Amanatides & Woo's cell walk from the corner (x, y): the first cell is the one the ray
    // enters.
    int i = dx < 0.0 ? x - 1 : x;
    int j = dy < 0.0 ? y - 1 : y;
    const int step_i = dx < 0.0 ? -1 : 1;
    const int step_j = dy < 0.0 ? -1 : 1;
    const double inf = std::numeric_limits<double>::infinity();
    const double delta_i = dx != 0.0 ? 1.0 / std::fabs(dx) : inf;
    const double delta_j = dy != 0.0 ? 1.0 / std::fabs(dy) : inf;
    double next_i = delta_i;  // t where the ray leaves the cell across x
    double next_j = delta_j;
    double best = 0.0;
    double t0 = 0.0;
    // At most one tile away: W + H cells cover t <= 1.
    for (int n = 0; n <= f.width + f.height + 2 && t0 < 1.0; ++n) {
        if (t0 > 0.0 && (highest - h0) / t0 <= best) {
            break;  // no height further on can raise the slope
        }
        const double t1 = std::min({next_i, next_j, 1.0});
        const double corners =
            std::max({f.at(i, j), f.at(i + 1, j), f.at(i, j + 1), f.at(i + 1, j + 1)});
        if (t0 <= 0.0 || (corners - h0) / t0 > best) {
            best = std::max(best, cell_slope(f, i, j, ox, oy, dx, dy, t0, t1, h0));
        }
        if (next_i < next_j) {
            i += step_i;
            next_i += delta_i;
        } else {
            j += step_j;
            next_j += delta_j;
        }
        t0 = t1;
    }
    return std::max(best, 0.0);
}

std::uint8_t horizon_code(double slope) {
    const double a = std::atan(shader::HORIZON_REFERENCE_DEPTH * std::max(slope, 0.0)) /
                     (std::numbers::pi / 2.0);
    return std::uint8_t(std::clamp(std::lround(a * 255.0), 0l, 255l));
}

HorizonMap bake_horizon_map(const Texture2D& material, int azimuths,
                            const std::function<void(double)>& progress) {
    check_horizon_azimuths(azimuths, "azimuths");
    const HeightField field = level0_heights(material);
    if (field.width < 1 || field.height < 1 || field.width > kHorizonMapSide ||
        field.height > kHorizonMapSide) {
        throw Error(
            fmt::format("horizon: the material is {} x {} texels; the horizon map takes "
                        "1 to {} per side",
                        field.width, field.height, kHorizonMapSide));
    }
    HorizonMap map;
    map.width = field.width;
    map.height = field.height;
    map.azimuths = azimuths;
    map.codes.assign(std::size_t(map.width) * std::size_t(map.height) * std::size_t(azimuths), 0);
    std::mutex progress_mutex;
    int rows_done = 0;
    tbb::parallel_for(0, map.height, [&](int y) {
        for (int x = 0; x < map.width; ++x) {
            for (int k = 0; k < azimuths; ++k) {
                const double phi = 2.0 * std::numbers::pi * k / azimuths;
                map.codes[(std::size_t(y) * std::size_t(map.width) + std::size_t(x)) *
                              std::size_t(azimuths) +
                          std::size_t(k)] = horizon_code(horizon_slope(field, x, y, phi));
            }
        }
        if (progress) {
            const std::lock_guard<std::mutex> lock(progress_mutex);
            progress(double(++rows_done) / map.height);
        }
    });
    return map;
}

}  // namespace parallax
