#include "truth/exact_hit.hpp"

#include <cmath>
#include <limits>

#include "core/glsl_compat.hpp"

namespace parallax {
namespace {

// D and its gradient (per uv unit) at uv: level 0, bilinear between texel centres, wrapped as
// the sampler wraps (GL 4.5 eq. 8.7-8.10, as glsl_compat's sample_level), in double.
struct HeightSample {
    double d;
    glm::dvec2 gradient;
};

HeightSample bilinear_height(const Texture2D& texture, glm::dvec2 uv) {
    const TextureLevel& level = texture.levels[0];
    const double x = uv.x * level.width - 0.5;
    const double y = uv.y * level.height - 0.5;
    const double x0 = std::floor(x);
    const double y0 = std::floor(y);
    const double ax = x - x0;
    const double ay = y - y0;
    // Wrap in double first: an unwrapped uv of a tiling mesh may exceed int's range only far
    // beyond any real mesh, but the remainder keeps the index small either way.
    const auto index = [&](double i, int size) {
        const double wrapped = i - std::floor(i / size) * size;
        return shader::detail::wrap_coordinate(texture.wrap == Wrap::repeat ? int(wrapped) : int(i),
                                               size, texture.wrap);
    };
    const auto at = [&](double i, double j) {
        return double(
            level.texels[std::size_t(index(j, level.height)) * level.width + index(i, level.width)]
                .a);
    };
    const double d00 = at(x0, y0);
    const double d10 = at(x0 + 1, y0);
    const double d01 = at(x0, y0 + 1);
    const double d11 = at(x0 + 1, y0 + 1);
    const double bottom = d00 + (d10 - d00) * ax;
    const double top = d01 + (d11 - d01) * ax;
    const double d_dx = (d10 - d00) * (1 - ay) + (d11 - d01) * ay;  // per texel
    const double d_dy = top - bottom;
    return {bottom + (top - bottom) * ay, glm::dvec2(d_dx * level.width, d_dy * level.height)};
}

// The base triangle's interpolants, everything linear in the weights (w1, w2) on corners b and
// c: the value at a plus the edges.
struct BaseInterpolants {
    glm::dvec3 p0, p1, p2;     // position
    glm::dvec3 n0, n1, n2;     // normal, not unit
    glm::dvec2 uv0, uv1, uv2;  // uv
    double k0, k1, k2;         // shell depth, world units: uv_scale * depth_scale

    BaseInterpolants(const Varyings& a, const Varyings& b, const Varyings& c, double depth_scale)
        : p0(a.world_position),
          p1(glm::dvec3(b.world_position) - p0),
          p2(glm::dvec3(c.world_position) - p0),
          n0(a.normal),
          n1(glm::dvec3(b.normal) - n0),
          n2(glm::dvec3(c.normal) - n0),
          uv0(a.uv),
          uv1(glm::dvec2(b.uv) - uv0),
          uv2(glm::dvec2(c.uv) - uv0),
          k0(double(a.uv_scale) * depth_scale),
          k1(double(b.uv_scale) * depth_scale - k0),
          k2(double(c.uv_scale) * depth_scale - k0) {}
};

// S(w) and what Newton's Jacobian needs there. `length` 0 (a degenerate normal) leaves the rest
// unset.
struct SurfaceSample {
    HeightSample h;
    double length = 0.0;  // |N(w)|
    glm::dvec3 n{0.0};    // N / |N|
    double k = 0.0;       // shell depth, world units
    double below = 0.0;   // world units under the coarse surface: (1 - D) k
    glm::dvec3 point{0.0};
};

SurfaceSample surface_at(const BaseInterpolants& b, const Texture2D& texture, double w1,
                         double w2) {
    SurfaceSample s;
    const glm::dvec3 normal = b.n0 + b.n1 * w1 + b.n2 * w2;
    s.length = glm::length(normal);
    if (!(s.length > 0.0)) {
        s.length = 0.0;
        return s;
    }
    s.h = bilinear_height(texture, b.uv0 + b.uv1 * w1 + b.uv2 * w2);
    s.n = normal / s.length;
    s.k = b.k0 + b.k1 * w1 + b.k2 * w2;
    s.below = (1.0 - s.h.d) * s.k;
    s.point = b.p0 + b.p1 * w1 + b.p2 * w2 - s.n * s.below;
    return s;
}

}  // namespace

std::optional<SurfacePoint> exact_surface_hit(const Varyings& a, const Varyings& b,
                                              const Varyings& c, const Texture2D& texture,
                                              double depth_scale, glm::dvec3 origin,
                                              glm::dvec3 direction, const SurfacePoint& start) {
    const BaseInterpolants base(a, b, c, depth_scale);
    const glm::dvec2 texels(texture.levels[0].width, texture.levels[0].height);
    const glm::dvec2 start_uv = base.uv0 + base.uv1 * start.weights.y + base.uv2 * start.weights.z;

    double w1 = start.weights.y;
    double w2 = start.weights.z;
    double t = start.t;
    constexpr int kSteps = 8;  // quadratic convergence from a start within a chord's sag
    for (int step = 0; step < kSteps; ++step) {
        const SurfaceSample s = surface_at(base, texture, w1, w2);
        if (s.length == 0.0) {
            return std::nullopt;
        }
        const glm::dvec3 residual = s.point - (origin + direction * t);
        // dS/dw_i = dP - dn below - n dbelow, with dn = (dN - n (n . dN)) / |N| and
        // dbelow = -(grad D . duv) k + (1 - D) dk.
        const auto ds = [&](glm::dvec3 dp, glm::dvec3 dn, glm::dvec2 duv, double dk) {
            const glm::dvec3 dn_unit = (dn - s.n * glm::dot(s.n, dn)) / s.length;
            const double dbelow = -glm::dot(s.h.gradient, duv) * s.k + (1.0 - s.h.d) * dk;
            return dp - dn_unit * s.below - s.n * dbelow;
        };
        const glm::dmat3 jacobian(ds(base.p1, base.n1, base.uv1, base.k1),
                                  ds(base.p2, base.n2, base.uv2, base.k2), -direction);
        if (std::fabs(glm::determinant(jacobian)) < 1e-300) {
            return std::nullopt;
        }
        const glm::dvec3 delta = glm::inverse(jacobian) * residual;
        w1 -= delta.x;
        w2 -= delta.y;
        t -= delta.z;
        if (!std::isfinite(w1) || !std::isfinite(w2) || !std::isfinite(t)) {
            return std::nullopt;
        }
        if (std::fabs(delta.x) + std::fabs(delta.y) < 1e-12 &&
            std::fabs(delta.z) < 1e-12 * (1.0 + std::fabs(t))) {
            const glm::dvec2 moved = (base.uv0 + base.uv1 * w1 + base.uv2 * w2 - start_uv) * texels;
            const double w0 = 1.0 - w1 - w2;
            constexpr double kInside = -1e-6;  // a hit on the shared edge may round across it
            if (std::fabs(moved.x) > 0.5 || std::fabs(moved.y) > 0.5 || w0 < kInside ||
                w1 < kInside || w2 < kInside) {
                return std::nullopt;
            }
            return SurfacePoint{glm::dvec3(w0, w1, w2), t};
        }
    }
    return std::nullopt;
}

double shell_fraction_above_surface(const Varyings& a, const Varyings& b, const Varyings& c,
                                    const Texture2D& texture, double depth_scale, glm::dvec3 w,
                                    glm::dvec3 point) {
    const BaseInterpolants base(a, b, c, depth_scale);
    const double k = base.k0 + base.k1 * w.y + base.k2 * w.z;
    if (!(k > 0.0)) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    const SurfaceSample s = surface_at(base, texture, w.y, w.z);
    if (s.length == 0.0) {
        return 0.0;
    }
    return glm::dot(point - s.point, s.n) / k;
}

}  // namespace parallax
