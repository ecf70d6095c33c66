#version 450 core
// Viewer glue (GLSL only, apps/parallax/view_display.cpp): shows the GPU renderer's targets in
// the window, texel for texel (the targets have the window's size): the linear colour encoded to
// sRGB, the technique's texture fetches per pixel as a heat map, or the colour beside the truth
// snapshot's (apps/parallax/view_truth.hpp). The window's framebuffer is not sRGB, so what is
// written here is what the screen and a screenshot show.
layout(binding = 0) uniform sampler2D u_color;  // linear RGB
layout(binding = 1) uniform sampler2D u_aov0;   // u, v, depth, mask
layout(binding = 2) uniform sampler2D u_aov1;   // technique fetches, shadow, shading fetches
layout(binding = 3) uniform sampler2D u_truth;  // linear RGB of the truth snapshot

// The values of ViewDisplay::Mode.
const int MODE_COLOR = 0;
const int MODE_FETCHES = 1;
const int MODE_LEGEND = 2;  // the heat map's colour bar, 0 at the left to u_heat_max at the right
const int MODE_TRUTH_SPLIT = 3;       // the technique left of the middle, the truth right of it
const int MODE_TRUTH_DIFFERENCE = 4;  // |technique - truth| of the displayed colour, as a heat map
// The display codes of colour difference at the bright end of MODE_TRUTH_DIFFERENCE's heat map:
// a quarter of full scale, so a step of a few codes shows.
const float DIFFERENCE_FULL_SCALE = 0.25f;

uniform int u_mode;
uniform float u_heat_max;   // fetches shown at the bright end of the heat map
uniform vec3 u_background;  // linear RGB where the mesh is absent
uniform float u_legend_width;

layout(location = 0) out vec4 o_color;

// IEC 61966-2-1, as src/core/color.hpp's linear_to_srgb.
vec3 linear_to_srgb(vec3 linear) {
    vec3 c = clamp(linear, 0.0f, 1.0f);
    return mix(1.055f * pow(c, vec3(1.0f / 2.4f)) - 0.055f, c * 12.92f,
               vec3(lessThanEqual(c, vec3(0.0031308f))));
}

// matplotlib's "inferno" at t = 0, 1/9, ..., 1 (sRGB), linearly interpolated: the ramp of the
// compare report's heat maps (src/eval/heatmap.cpp), so both read the same way.
vec3 inferno(float t) {
    const vec3 ramp[10] = vec3[10](vec3(0x00, 0x00, 0x04), vec3(0x1b, 0x0c, 0x41),
                                   vec3(0x4a, 0x0c, 0x6b), vec3(0x78, 0x1c, 0x6d),
                                   vec3(0xa5, 0x2c, 0x60), vec3(0xcf, 0x44, 0x46),
                                   vec3(0xed, 0x69, 0x25), vec3(0xfb, 0x9b, 0x06),
                                   vec3(0xf7, 0xd1, 0x3d), vec3(0xfc, 0xff, 0xa4));
    float x = clamp(t, 0.0f, 1.0f) * 9.0f;
    int i = min(int(x), 8);
    return mix(ramp[i], ramp[i + 1], x - float(i)) / 255.0f;
}

void main() {
    if (u_mode == MODE_LEGEND) {
        o_color = vec4(inferno(gl_FragCoord.x / u_legend_width), 1.0f);
        return;
    }
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    if (u_mode == MODE_FETCHES) {
        bool covered = texelFetch(u_aov0, pixel, 0).w > 0.5f;
        float fetches = texelFetch(u_aov1, pixel, 0).x;
        o_color = vec4(covered ? inferno(fetches / u_heat_max) : linear_to_srgb(u_background),
                       1.0f);
        return;
    }
    vec3 technique = linear_to_srgb(texelFetch(u_color, pixel, 0).rgb);
    if (u_mode == MODE_TRUTH_SPLIT) {
        int middle = textureSize(u_color, 0).x / 2;
        vec3 truth = linear_to_srgb(texelFetch(u_truth, pixel, 0).rgb);
        // One column of white between them.
        o_color = vec4(pixel.x == middle ? vec3(1.0f) : pixel.x < middle ? technique : truth,
                       1.0f);
        return;
    }
    if (u_mode == MODE_TRUTH_DIFFERENCE) {
        vec3 d = abs(technique - linear_to_srgb(texelFetch(u_truth, pixel, 0).rgb));
        o_color = vec4(inferno((d.r + d.g + d.b) / (3.0f * DIFFERENCE_FULL_SCALE)), 1.0f);
        return;
    }
    o_color = vec4(technique, 1.0f);
}
