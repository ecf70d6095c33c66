#include "truth/exact_hit.hpp"

#include <cmath>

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

}  // namespace

std::optional<SurfacePoint> exact_surface_hit(const Varyings& a, const Varyings& b,
                                              const Varyings& c, const Texture2D& texture,
                                              double depth_scale, glm::dvec3 origin,
                                              glm::dvec3 direction, const SurfacePoint& start) {
    // Everything linear in the weights (w1, w2) on corners b and c: value at a plus edges.
    const glm::dvec3 p0(a.world_position);
    const glm::dvec3 p1 = glm::dvec3(b.world_position) - p0;
    const glm::dvec3 p2 = glm::dvec3(c.world_position) - p0;
    const glm::dvec3 n0(a.normal);
    const glm::dvec3 n1 = glm::dvec3(b.normal) - n0;
    const glm::dvec3 n2 = glm::dvec3(c.normal) - n0;
    const glm::dvec2 uv0(a.uv);
    const glm::dvec2 uv1 = glm::dvec2(b.uv) - uv0;
    const glm::dvec2 uv2 = glm::dvec2(c.uv) - uv0;
    const double k0 = double(a.uv_scale) * depth_scale;  // shell depth, world units
    const double k1 = double(b.uv_scale) * depth_scale - k0;
    const double k2 = double(c.uv_scale) * depth_scale - k0;
    const glm::dvec2 texels(texture.levels[0].width, texture.levels[0].height);
    const glm::dvec2 start_uv = uv0 + uv1 * start.weights.y + uv2 * start.weights.z;

    double w1 = start.weights.y;
    double w2 = start.weights.z;
    double t = start.t;
    constexpr int kSteps = 8;  // quadratic convergence from a start within a chord's sag
    for (int step = 0; step < kSteps; ++step) {
        const glm::dvec2 uv = uv0 + uv1 * w1 + uv2 * w2;
        const HeightSample h = bilinear_height(texture, uv);
        const glm::dvec3 normal = n0 + n1 * w1 + n2 * w2;
        const double length = glm::length(normal);
        if (!(length > 0.0)) {
            return std::nullopt;
        }
        const glm::dvec3 n = normal / length;
        const double k = k0 + k1 * w1 + k2 * w2;
        const double below = (1.0 - h.d) * k;  // world units under the coarse surface
        const glm::dvec3 residual = p0 + p1 * w1 + p2 * w2 - n * below - (origin + direction * t);
        // dS/dw_i = dP - dn below - n dbelow, with dn = (dN - n (n . dN)) / |N| and
        // dbelow = -(grad D . duv) k + (1 - D) dk.
        const auto ds = [&](glm::dvec3 dp, glm::dvec3 dn, glm::dvec2 duv, double dk) {
            const glm::dvec3 dn_unit = (dn - n * glm::dot(n, dn)) / length;
            const double dbelow = -glm::dot(h.gradient, duv) * k + (1.0 - h.d) * dk;
            return dp - dn_unit * below - n * dbelow;
        };
        const glm::dmat3 jacobian(ds(p1, n1, uv1, k1), ds(p2, n2, uv2, k2), -direction);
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
            const glm::dvec2 moved = (uv0 + uv1 * w1 + uv2 * w2 - start_uv) * texels;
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

double height_above_surface(const Varyings& a, const Varyings& b, const Varyings& c,
                            const Texture2D& texture, double depth_scale, glm::dvec3 w,
                            glm::dvec3 point) {
    const auto blend3 = [&](glm::vec3 x, glm::vec3 y, glm::vec3 z) {
        return glm::dvec3(x) * w.x + glm::dvec3(y) * w.y + glm::dvec3(z) * w.z;
    };
    const glm::dvec3 normal = blend3(a.normal, b.normal, c.normal);
    const double length = glm::length(normal);
    if (!(length > 0.0)) {
        return 0.0;
    }
    const glm::dvec3 n = normal / length;
    const glm::dvec2 uv = glm::dvec2(a.uv) * w.x + glm::dvec2(b.uv) * w.y + glm::dvec2(c.uv) * w.z;
    const double k =
        (double(a.uv_scale) * w.x + double(b.uv_scale) * w.y + double(c.uv_scale) * w.z) *
        depth_scale;
    const glm::dvec3 surface = blend3(a.world_position, b.world_position, c.world_position) -
                               n * ((1.0 - bilinear_height(texture, uv).d) * k);
    return glm::dot(point - surface, n);
}

}  // namespace parallax
