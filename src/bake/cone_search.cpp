#include "bake/cone_search.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <utility>
#include <vector>

#include <tbb/parallel_for.h>

namespace parallax {
namespace {

// A node of the max pyramid in one of the tiles around C: level, index, the cell-space position
// of its tile's first cell, and per quadrant the bound on the ratios under it.
struct Node {
    int level;
    int x;
    int y;
    int tile_x;
    int tile_y;
    int quadrants;  // bit q: rays of quadrant q reach a cell of it and it may lower r_q
    std::array<double, 4> bounds;
};

class ConeSearch {
  public:
    ConeSearch(const MaxPyramid& p, const ConeBounds& bounds, ConePatchRule rule)
        : p_(p), bounds_(bounds), rule_(rule) {
        top_ = p.top_level == 0 ? cell_max(p, 0, 0) : p.maxima.back().front();
        shorter_side_ = std::min(p.width, p.height);
        queue_.reserve(64 * std::size_t(p.top_level + 1));
    }

    ConeCell cell(int i, int j) {
        ConeCell out;
        out.apex = cell_max(p_, i, j);
        if (top_ <= out.apex) {
            out.ratios = glm::vec4(kUnboundedConeRatio);
            return out;
        }
        best_.fill(double(shorter_side_ - 1) / (double(top_) - out.apex));
        i_ = i;
        j_ = j;
        apex_ = out.apex;
        queue_.clear();
        for (int ty = -1; ty <= 1; ++ty) {
            for (int tx = -1; tx <= 1; ++tx) {
                push_if_useful({p_.top_level, 0, 0, tx * p_.width, ty * p_.height, 0, {}});
            }
        }
        sort_from(0);
        while (!queue_.empty()) {
            Node n = queue_.back().second;
            queue_.pop_back();
            n.quadrants = still_lowering(n);  // the bests fell since it was pushed
            if (n.quadrants == 0) {
                continue;
            }
            if (n.level == 0) {
                const glm::vec4 corners =
                    p_.corners[std::size_t(n.y) * std::size_t(p_.width) + std::size_t(n.x)];
                rule_(corners, {n.tile_x + n.x - i, n.tile_y + n.y - j}, n.quadrants, apex_, best_);
                continue;
            }
            const std::size_t first = queue_.size();
            for (int cy = 2 * n.y; cy < std::min(2 * n.y + 2, p_.nodes_y(n.level - 1)); ++cy) {
                for (int cx = 2 * n.x; cx < std::min(2 * n.x + 2, p_.nodes_x(n.level - 1)); ++cx) {
                    push_if_useful({n.level - 1, cx, cy, n.tile_x, n.tile_y, 0, {}});
                }
            }
            sort_from(first);
        }
        // Rounded down: a float ratio never exceeds the exact one.
        for (int q = 0; q < 4; ++q) {
            const double best = best_[std::size_t(q)];
            float r = float(best);
            if (double(r) > best) {
                r = std::nextafter(r, 0.0f);
            }
            out.ratios[q] = r;
        }
        return out;
    }

  private:
    // Orders the nodes pushed since `first` so that the lowest bound is searched first.
    void sort_from(std::size_t first) {
        std::sort(queue_.begin() + std::ptrdiff_t(first), queue_.end(),
                  [](const auto& a, const auto& b) { return a.first > b.first; });
    }

    static float cell_max(const MaxPyramid& p, int x, int y) {
        const glm::vec4 c = p.corners[std::size_t(y) * std::size_t(p.width) + std::size_t(x)];
        return std::max(std::max(c.r, c.g), std::max(c.b, c.a));
    }

    static float node_max(const MaxPyramid& p, const Node& n) {
        return n.level == 0 ? cell_max(p, n.x, n.y)
                            : p.maxima[std::size_t(n.level - 1)]
                                      [std::size_t(n.y) * std::size_t(p.nodes_x(n.level)) +
                                       std::size_t(n.x)];
    }

    // The quadrants (bit q) whose rays can reach some cell of [lo_x, hi_x) x [lo_y, hi_y) from
    // C: a ray of quadrant q = qx + 2 qy only moves to cells at offsets >= 0 along x when qx = 1,
    // <= 0 when qx = 0, and likewise along y.
    int quadrants_meeting(int lo_x, int hi_x, int lo_y, int hi_y) const {
        const bool minus_x = lo_x <= i_;
        const bool plus_x = hi_x > i_;
        const bool minus_y = lo_y <= j_;
        const bool plus_y = hi_y > j_;
        return (minus_x && minus_y ? 1 : 0) | (plus_x && minus_y ? 2 : 0) |
               (minus_x && plus_y ? 4 : 0) | (plus_x && plus_y ? 8 : 0);
    }

    // Those of the node's quadrants whose best ratio its bound is still below.
    int still_lowering(const Node& n) const {
        int quadrants = 0;
        for (int q = 0; q < 4; ++q) {
            if ((n.quadrants & (1 << q)) != 0 && n.bounds[std::size_t(q)] < best_[std::size_t(q)]) {
                quadrants |= 1 << q;
            }
        }
        return quadrants;
    }

    // A lower bound on quadrant q's ratio over the node: its distance from C over the rise
    // above the apex of the highest point under it that bounds_[q] counts.
    void push_if_useful(Node n) {
        const int side = 1 << n.level;
        const int lo_x = n.tile_x + n.x * side;
        const int hi_x = n.tile_x + std::min((n.x + 1) * side, p_.width);
        const int lo_y = n.tile_y + n.y * side;
        const int hi_y = n.tile_y + std::min((n.y + 1) * side, p_.height);
        const int reach = quadrants_meeting(lo_x, hi_x, lo_y, hi_y);
        const int gap = std::max(std::max(std::max(lo_x - (i_ + 1), i_ - hi_x), 0),
                                 std::max(std::max(lo_y - (j_ + 1), j_ - hi_y), 0));
        double least = std::numeric_limits<double>::infinity();
        for (int q = 0; q < 4; ++q) {
            const float rise_to = node_max(*bounds_[std::size_t(q)], n);
            const double bound = rise_to > apex_ ? double(gap) / (double(rise_to) - apex_)
                                                 : std::numeric_limits<double>::infinity();
            n.bounds[std::size_t(q)] = bound;
            if ((reach & (1 << q)) != 0 && bound < best_[std::size_t(q)]) {
                n.quadrants |= 1 << q;
                least = std::min(least, bound);
            }
        }
        if (n.quadrants != 0) {
            queue_.push_back({least, n});
        }
    }

    const MaxPyramid& p_;
    ConeBounds bounds_;
    ConePatchRule rule_;
    float top_ = 0.0f;
    int shorter_side_ = 1;
    int i_ = 0;
    int j_ = 0;
    double apex_ = 0.0;
    std::array<double, 4> best_{};  // per quadrant
    std::vector<std::pair<double, Node>> queue_;
};

}  // namespace

ConeMap search_cone_map(const MaxPyramid& pyramid, const ConeBounds& bounds, ConePatchRule rule,
                        const ConeBakeOptions& options) {
    ConeMap map;
    map.width = pyramid.width;
    map.height = pyramid.height;
    map.cells.resize(std::size_t(map.width) * std::size_t(map.height));
    std::mutex progress_lock;
    int done = 0;
    tbb::parallel_for(0, map.height, [&](int j) {
        ConeSearch search(pyramid, bounds, rule);
        for (int i = 0; i < map.width; ++i) {
            map.cells[std::size_t(j) * std::size_t(map.width) + std::size_t(i)] = search.cell(i, j);
        }
        if (options.progress) {
            const std::lock_guard lock(progress_lock);
            options.progress(double(++done) / double(map.height));
        }
    });
    return map;
}

}  // namespace parallax
