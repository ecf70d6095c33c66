#include "cpu/screen_triangle.hpp"

#include <cmath>

namespace parallax {

Varyings mix(const Varyings& a, const Varyings& b, float t) {
    Varyings r;
    r.world_position = glm::mix(a.world_position, b.world_position, t);
    r.normal = glm::mix(a.normal, b.normal, t);
    r.tangent = glm::mix(a.tangent, b.tangent, t);
    r.uv = glm::mix(a.uv, b.uv, t);
    r.bitangent_sign = glm::mix(a.bitangent_sign, b.bitangent_sign, t);
    r.uv_scale = glm::mix(a.uv_scale, b.uv_scale, t);
    r.shape = glm::mix(a.shape, b.shape, t);
    return r;
}

Varyings blend(const Varyings& a, const Varyings& b, const Varyings& c, glm::vec3 w) {
    Varyings r;
    r.world_position = a.world_position * w.x + b.world_position * w.y + c.world_position * w.z;
    r.normal = a.normal * w.x + b.normal * w.y + c.normal * w.z;
    r.tangent = a.tangent * w.x + b.tangent * w.y + c.tangent * w.z;
    r.uv = a.uv * w.x + b.uv * w.y + c.uv * w.z;
    r.bitangent_sign = a.bitangent_sign * w.x + b.bitangent_sign * w.y + c.bitangent_sign * w.z;
    r.uv_scale = a.uv_scale * w.x + b.uv_scale * w.y + c.uv_scale * w.z;
    r.shape = a.shape * w.x + b.shape * w.y + c.shape * w.z;
    return r;
}

namespace {

struct ClipVertex {
    glm::vec4 clip;
    Varyings varyings;
};

// Signed distance to the near plane in clip space (GL: visible where z >= -w). The small
// margin keeps 1/w finite for vertices that land exactly on the plane.
float near_distance(const glm::vec4& c) {
    return c.z + c.w - 1e-6f;
}

// Sutherland-Hodgman against the one plane: a triangle becomes 0, 3 or 4 vertices.
int clip_near(const ClipVertex in[3], ClipVertex out[4]) {
    int n = 0;
    for (int i = 0; i < 3; ++i) {
        const ClipVertex& a = in[i];
        const ClipVertex& b = in[(i + 1) % 3];
        const float da = near_distance(a.clip);
        const float db = near_distance(b.clip);
        if (da >= 0.0f) {
            out[n++] = a;
        }
        if ((da >= 0.0f) != (db >= 0.0f)) {
            const float t = da / (da - db);
            out[n++] = {glm::mix(a.clip, b.clip, t), mix(a.varyings, b.varyings, t)};
        }
    }
    return n;
}

void emit(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, int width, int height,
          int source_triangle, std::vector<ScreenTriangle>& out) {
    ScreenTriangle t;
    const ClipVertex* v[3] = {&a, &b, &c};
    glm::vec2 ndc[3];
    constexpr double kSubpixels = double(1 << kSubpixelBits);
    for (int i = 0; i < 3; ++i) {
        const glm::vec4& p = v[i]->clip;
        t.inv_w[i] = 1.0f / p.w;
        ndc[i] = glm::vec2(p.x, p.y) * t.inv_w[i];
        t.ndc_depth[i] = p.z * t.inv_w[i];
        const glm::dvec2 screen((double(ndc[i].x) * 0.5 + 0.5) * width,
                                (0.5 - double(ndc[i].y) * 0.5) * height);
        // Beyond 2^40 pixels (a vertex a hair in front of the near plane) the triangle is not
        // drawable in float anyway; finite coordinates below that snap exactly.
        if (!(std::fabs(screen.x) < 0x1p40 && std::fabs(screen.y) < 0x1p40)) {
            return;
        }
        for (int axis = 0; axis < 2; ++axis) {
            t.fixed[i][axis] = std::llround(screen[axis] * kSubpixels);
        }
        t.screen[i] = glm::vec2(screen);
        t.varyings[i] = v[i]->varyings;
    }
    const glm::vec2 e1 = ndc[1] - ndc[0];
    const glm::vec2 e2 = ndc[2] - ndc[0];
    if (e1.x * e2.y - e1.y * e2.x <= 0.0f) {
        return;  // back-facing or degenerate
    }
    const glm::vec2 s1 = t.screen[1] - t.screen[0];
    const glm::vec2 s2 = t.screen[2] - t.screen[0];
    const float area2 = s1.x * s2.y - s1.y * s2.x;  // negative: y points down on the screen
    const Int128 fixed_area2 =
        Int128(t.fixed[1][0] - t.fixed[0][0]) * (t.fixed[2][1] - t.fixed[0][1]) -
        Int128(t.fixed[1][1] - t.fixed[0][1]) * (t.fixed[2][0] - t.fixed[0][0]);
    if (fixed_area2 == 0 || !(std::fabs(area2) > 1e-12f) || !std::isfinite(area2)) {
        return;
    }
    t.inv_area2 = 1.0f / area2;
    t.source_triangle = source_triangle;
    out.push_back(t);
}

}  // namespace

void setup_triangle(const glm::vec4 clip[3], const Varyings varyings[3], int width, int height,
                    int source_triangle, std::vector<ScreenTriangle>& out) {
    const ClipVertex in[3] = {
        {clip[0], varyings[0]}, {clip[1], varyings[1]}, {clip[2], varyings[2]}};
    ClipVertex poly[4];
    const int n = clip_near(in, poly);
    for (int i = 1; i + 1 < n; ++i) {
        emit(poly[0], poly[i], poly[i + 1], width, height, source_triangle, out);
    }
}

}  // namespace parallax
