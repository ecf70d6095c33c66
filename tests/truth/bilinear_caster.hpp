// An exact ray caster for the displaced plane, written apart from src/truth/: the oracle the
// truth itself is measured against. On the plane (2 x 2 at y = 0, u = x + 1, v = 1 - z,
// uv_scale 1, normal +y: docs/meshes.md) the displaced surface is the height field
// y = -(1 - D(u, v)) s, with D the bilinear interpolation of level 0 between texel centres,
// so inside one cell of four texel centres it is a bilinear patch and along a ray it is a
// quadratic in the ray parameter: every hit is a root of a quadratic, found in double.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/scene.hpp"
#include "truth/truth_scenes.hpp"

namespace parallax::testing {

struct ExactHit {
    double t = 0.0;  // distance along the ray (unit direction)
    glm::dvec2 uv{0.0};
    // The ray enters the column over the uv square through its open side, below the surface:
    // where it meets the sheet from below is a property of the open border, not of the field
    // (docs/truth.md, "The open border"), so t and uv are those of the entry; compare skips it.
    bool through_side = false;
};

class BilinearPlaneCaster {
  public:
    explicit BilinearPlaneCaster(const Scene& scene)
        : level_(scene.texture.levels.at(0)),
          repeat_(scene.texture.wrap == Wrap::repeat),
          depth_scale_(scene.description.depth_scale) {}

    // Level-0 height of texel (i, j), j counted from the bottom (GL's rows), wrapped as the
    // texture's sampler wraps.
    double texel(int i, int j) const {
        const int w = level_.width;
        const int h = level_.height;
        if (repeat_) {
            i = ((i % w) + w) % w;
            j = ((j % h) + h) % h;
        } else {
            i = std::clamp(i, 0, w - 1);
            j = std::clamp(j, 0, h - 1);
        }
        return level_.texels[std::size_t(j) * w + i].a;
    }

    // The first point where the ray meets the height field over the plane's uv square, or
    // nothing; a ray that enters the square's column below the surface (through the open side
    // of the shell) is marked `through_side`.
    std::optional<ExactHit> cast(const Ray& ray) const {
        const double s = depth_scale_;
        // The slab y in [-s, 0] and the column x, z in [-1, 1], as an interval of t.
        double t0 = 0.0;
        double t1 = 1e30;
        const auto clip = [&](double origin, double direction, double lo, double hi) {
            if (direction == 0.0) {
                return origin >= lo && origin <= hi;
            }
            double a = (lo - origin) / direction;
            double b = (hi - origin) / direction;
            if (a > b) {
                std::swap(a, b);
            }
            t0 = std::max(t0, a);
            t1 = std::min(t1, b);
            return t0 <= t1;
        };
        if (!clip(ray.origin.y, ray.direction.y, -s, 0.0) ||
            !clip(ray.origin.x, ray.direction.x, -1.0, 1.0) ||
            !clip(ray.origin.z, ray.direction.z, -1.0, 1.0)) {
            return std::nullopt;
        }
        // Texel coordinates with the centres on integers: U = u W - 1/2, V = v H - 1/2.
        const double w = level_.width;
        const double h = level_.height;
        const auto at = [&](double t) { return ray.origin + t * ray.direction; };
        const auto cell_coords = [&](glm::dvec3 p) {
            return glm::dvec2((p.x + 1.0) * w - 0.5, (1.0 - p.z) * h - 0.5);
        };
        const glm::dvec2 c0 = cell_coords(at(t0));
        const glm::dvec2 dc = cell_coords(at(t1)) - c0;  // over [t0, t1]
        const auto height_gap = [&](double t) {          // ray height above the surface
            const glm::dvec3 p = at(t);
            const glm::dvec2 c = cell_coords(p);
            const int i = int(std::floor(c.x));
            const int j = int(std::floor(c.y));
            const double fu = c.x - i;
            const double fv = c.y - j;
            const double d = (texel(i, j) * (1 - fu) + texel(i + 1, j) * fu) * (1 - fv) +
                             (texel(i, j + 1) * (1 - fu) + texel(i + 1, j + 1) * fu) * fv;
            return p.y + (1.0 - d) * s;
        };
        if (height_gap(t0) <= 0.0) {
            // At or below the surface where the ray enters: a hit on the top (D = 1 there),
            // or an entry through the open side, below the surface.
            const bool through_top = ray.direction.y < 0.0 && t0 == -ray.origin.y / ray.direction.y;
            return ExactHit{t0, plane_uv(at(t0)), !through_top};
        }
        // Walk the cells the ray crosses: fractions f in [0, 1] of [t0, t1] where U or V
        // crosses a whole number, in order.
        double f = 0.0;
        for (int guard = 0; guard < 1 << 20 && f < 1.0; ++guard) {
            const glm::dvec2 c = c0 + dc * f;
            double next = 1.0;
            for (int axis = 0; axis < 2; ++axis) {
                if (dc[axis] != 0.0) {
                    const double bound =
                        dc[axis] > 0.0 ? std::floor(c[axis]) + 1.0 : std::ceil(c[axis]) - 1.0;
                    next = std::min(next, (bound - c0[axis]) / dc[axis]);
                }
            }
            next = std::max(next, f + 1e-12);
            const double ta = t0 + (t1 - t0) * f;
            const double tb = t0 + (t1 - t0) * std::min(next, 1.0);
            if (const std::optional<double> t = first_root(ta, tb, height_gap)) {
                const glm::dvec3 p = at(*t);
                return ExactHit{*t, plane_uv(p)};
            }
            f = next;
        }
        return std::nullopt;
    }

  private:
    // Inside one cell the gap g(t) is exactly quadratic: fitted from three samples, its first
    // root in [ta, tb] where it falls from >= 0 to <= 0.
    template <class Gap>
    static std::optional<double> first_root(double ta, double tb, const Gap& gap) {
        const double len = tb - ta;
        const double g0 = gap(ta);
        const double gm = gap(ta + 0.5 * len);
        const double g1 = gap(tb);
        if (g0 <= 0.0) {
            return ta;
        }
        // g(x) = a x^2 + b x + g0 with x in [0, 1].
        const double a = 2.0 * g1 - 4.0 * gm + 2.0 * g0;
        const double b = 4.0 * gm - g1 - 3.0 * g0;
        double best = 2.0;
        const auto consider = [&](double x) {
            if (x >= 0.0 && x <= 1.0) {
                best = std::min(best, x);
            }
        };
        if (std::fabs(a) < 1e-14 * (std::fabs(b) + std::fabs(g0))) {
            if (b != 0.0) {
                consider(-g0 / b);
            }
        } else {
            const double disc = b * b - 4.0 * a * g0;
            if (disc >= 0.0) {
                const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
                consider(q / a);
                if (q != 0.0) {
                    consider(g0 / q);
                }
            }
        }
        if (best > 1.0) {
            return std::nullopt;
        }
        return ta + best * len;
    }

    const TextureLevel& level_;
    bool repeat_;
    double depth_scale_;
};

}  // namespace parallax::testing
