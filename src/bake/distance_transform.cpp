#include "bake/distance_transform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace parallax {

void periodic_distance_transform_1d(std::span<const double> f, double spacing,
                                    std::span<double> out, DistanceTransformScratch& scratch) {
    const int n = int(f.size());
    // The nearest copy of a sample lies within n / 2 of p, so the samples from -m to n - 1 + m
    // (m = n / 2 + 1) hold every parabola that can be lowest at some p in [0, n).
    const int m = n / 2 + 1;
    const int extended = n + 2 * m;
    scratch.values.resize(std::size_t(extended));
    scratch.roots.resize(std::size_t(extended));
    scratch.boundaries.resize(std::size_t(extended) + 1);
    for (int i = 0; i < extended; ++i) {
        scratch.values[std::size_t(i)] = f[std::size_t(((i - m) % n + n) % n)];
    }
    const double s2 = spacing * spacing;
    const double infinity = std::numeric_limits<double>::infinity();
    const auto root_value = [&](int q) {
        return scratch.values[std::size_t(q)] + s2 * double(q) * double(q);
    };
    // Where the parabolas rooted at q and at v (< q) cross (the paper's s, eq. before Alg. 1).
    const auto crossing = [&](int q, int v) {
        return (root_value(q) - root_value(v)) / (2.0 * s2 * double(q - v));
    };

    int k = 0;
    scratch.roots[0] = 0;
    scratch.boundaries[0] = -infinity;
    scratch.boundaries[1] = infinity;
    for (int q = 1; q < extended; ++q) {
        double s = crossing(q, scratch.roots[std::size_t(k)]);
        // Each parabola is pushed and popped at most once: linear time. k >= 0 always holds,
        // since boundaries[0] is -infinity.
        while (s <= scratch.boundaries[std::size_t(k)]) {
            --k;
            s = crossing(q, scratch.roots[std::size_t(k)]);
        }
        ++k;
        scratch.roots[std::size_t(k)] = q;
        scratch.boundaries[std::size_t(k)] = s;
        scratch.boundaries[std::size_t(k) + 1] = infinity;
    }

    k = 0;
    for (int p = 0; p < n; ++p) {
        const double x = double(p + m);
        while (scratch.boundaries[std::size_t(k) + 1] < x) {
            ++k;
        }
        const int v = scratch.roots[std::size_t(k)];
        const double d = x - double(v);
        out[std::size_t(p)] = s2 * d * d + scratch.values[std::size_t(v)];
    }
}

void periodic_distance_transform_2d(std::span<double> grid, int width, int height, double sx,
                                    double sy, DistanceTransformScratch& scratch) {
    std::vector<double> line(std::size_t(std::max(width, height)));
    for (int y = 0; y < height; ++y) {
        const std::span<double> row =
            grid.subspan(std::size_t(y) * std::size_t(width), std::size_t(width));
        std::copy(row.begin(), row.end(), line.begin());
        periodic_distance_transform_1d(std::span(line).first(std::size_t(width)), sx, row, scratch);
    }
    // Columns in blocks of kBlock, gathered and scattered row by row, so that each row's cache
    // line is read once per block rather than once per column (a column walks memory with a
    // stride of a whole row).
    constexpr int kBlock = 16;
    const auto h = std::size_t(height);
    std::vector<double> columns(kBlock * h);
    std::vector<double> result(h);
    for (int x0 = 0; x0 < width; x0 += kBlock) {
        const int count = std::min(kBlock, width - x0);
        for (std::size_t y = 0; y < h; ++y) {
            const double* row = &grid[y * std::size_t(width) + std::size_t(x0)];
            for (int c = 0; c < count; ++c) {
                columns[std::size_t(c) * h + y] = row[c];
            }
        }
        for (int c = 0; c < count; ++c) {
            const std::span<double> column = std::span(columns).subspan(std::size_t(c) * h, h);
            periodic_distance_transform_1d(column, sy, result, scratch);
            std::copy(result.begin(), result.end(), column.begin());
        }
        for (std::size_t y = 0; y < h; ++y) {
            double* row = &grid[y * std::size_t(width) + std::size_t(x0)];
            for (int c = 0; c < count; ++c) {
                row[c] = columns[std::size_t(c) * h + y];
            }
        }
    }
}

}  // namespace parallax
