// The layered marches' shell, flat or curved with the base surface
// (docs/techniques/silhouettes.md; issue 13, item 1). A flat shell (p.silhouettes = 0) is the
// tangent plane's slab: the view ray falls from height 1 to 0 while it moves the full depth
// offset F = full_depth_offset(v, s), so at depth fraction t it is at uv + t F and height 1 - t,
// and it always meets the field (D >= 0).
//
// A curved shell (p.silhouettes = 1) bends with the base surface, as Oliveira & Policarpo's
// curved relief mapping (2005) does with a quadric per vertex. Near the pixel the base lies
// 1/2 x^T II x below its tangent plane at a tangent-plane offset x (uv units; II = p.shape_ts, the
// shape operator, convex positive), and the shell's top and bottom with it. The ray is straight
// in tangent space, so at t it is at x = t F and its height over the curved shell's bottom, in
// depth fractions, is
//     H(t) = 1 - t + c t^2,   c = F^T II F / (2 s) = s (w^T II w) / 2,  w = F / s = -v.xy / v.z
// (c is written without dividing by s, so a flat shell, s = 0, has c = 0). On a convex base
// (c > 0) the ray rises back towards the top; where c > 1/4 it never reaches the bottom and comes
// out through the top at t = 1/c: a ray that meets no height before that misses the surface,
// and its pixel lies outside the silhouette. Otherwise it reaches the bottom at
// t = 2 / (1 + sqrt(1 - 4c)) (the smaller root, written without cancellation; t = 1 at c = 0,
// less than 1 on a concave base, c < 0).
//
// What is approximated: uv moves as the tangent-plane offset x (uv of the curved surface to first
// order), and heights are measured along the pixel's normal, not the local one, as in Oliveira &
// Policarpo; the base's shape is the pixel's, constant over the ray.

// The normal curvature of the base along the unit tangent-space direction w, from its shape
// operator (xx, xy, yy) in the tangent frame, 1/uv units: Euler's c = k1 cos²α + k2 sin²α written
// for any frame. For a w that is not unit it is the quadratic form w^T II w.
float normal_curvature(vec3 shape_ts, vec2 w) {
    return shape_ts.x * w.x * w.x + 2.0f * shape_ts.y * w.x * w.y + shape_ts.z * w.y * w.y;
}

// c of the ray along v (safe_view's), 0 on a flat shell: exactly 0 keeps every layered march's
// arithmetic that of the flat one, bit for bit.
float shell_bend(vec3 v, TechniqueParams p) {
    if (p.silhouettes == 0) {
        return 0.0f;
    }
    vec2 w = -vec2(v.x, v.y) / v.z;
    return 0.5f * p.depth_scale * normal_curvature(p.shape_ts, w);
}

// True where the ray leaves the shell through its top (c > 1/4): it may miss the surface.
bool shell_ray_leaves_top(float bend) {
    return bend > 0.25f;
}

// How far in t the ray stays inside the shell: to the top again at 1/c, or to the bottom.
float shell_ray_length(float bend) {
    return shell_ray_leaves_top(bend) ? 1.0f / bend : 2.0f / (1.0f + sqrt(1.0f - 4.0f * bend));
}

// H: the ray's height in the shell where the flat shell's march is at `layer` (t = 1 - layer).
float shell_ray_height(float layer, float bend) {
    float t = 1.0f - layer;
    return layer + bend * t * t;
}

// The layered marches' steps (steep, pom, relief, secant): n = layer_count samples after the
// first, spread over the ray's stay in the shell, so step_uv = F L / n and the flat layer falls
// step_height = L / n per step (L = shell_ray_length: 1 on a flat shell). Returns n.
int shell_march_steps(vec3 v, TechniqueParams p, OUT(vec2) step_uv, OUT(float) step_height,
                      OUT(float) bend) {
    int n = layer_count(v, p);
    bend = shell_bend(v, p);
    float ray_length = shell_ray_length(bend);
    step_uv = full_depth_offset(v, p.depth_scale) * ray_length / float(n);
    step_height = ray_length / float(n);
    return n;
}

// The seen point at flat layer `layer` of a march: its height is the ray's in the shell, its
// depth along the ray t = 1 - layer.
TraceResult shell_trace_result(vec2 uv, float layer, float bend, int fetches) {
    TraceResult r = trace_result(uv, clamp(shell_ray_height(layer, bend), 0.0f, 1.0f), fetches);
    r.depth = max(1.0f - layer, 0.0f);
    return r;
}

// A march that ended with its last sample above the field (`below` = H - D > 0) found nothing:
// on a flat shell that is float rounding at the bottom, and the last sample stands (as steep's);
// where the ray came out through the top, it missed the surface.
bool shell_ray_missed(float below, float bend) {
    return below > 0.0f && shell_ray_leaves_top(bend);
}

// The exact searches (maxmip, cone, relaxed-cone) follow the ray over its whole stay in the shell
// by the fraction u in [0, 1] of it: at uv + u offset, offset = F L, height
// shell_span_height(u) = 1 + u fall + u^2 curve with fall = -L, curve = c L^2 (H(u L)). On a flat
// shell u is t, offset F, fall -1 and curve 0, bit for bit. Returns offset.
vec2 shell_ray_span(vec3 v, TechniqueParams p, OUT(float) fall, OUT(float) curve,
                    OUT(float) bend) {
    bend = shell_bend(v, p);
    float ray_length = shell_ray_length(bend);
    fall = -ray_length;
    curve = bend * ray_length * ray_length;
    return full_depth_offset(v, p.depth_scale) * ray_length;
}

float shell_span_height(float u, float fall, float curve) {
    return 1.0f + u * fall + u * u * curve;
}

// An exact search's answer at u: the seen point, or no hit where it did not meet the field
// (`met` false) on a ray that comes out through the top. Elsewhere a search that did not meet it
// ended at the bottom or at its bound, and the point reached stands, as on the flat shell.
TraceResult shell_span_result(vec2 uv, vec2 offset, float u, float fall, bool met, float bend,
                              int fetches) {
    if (!met && shell_ray_leaves_top(bend)) {
        return no_hit_result(uv, fetches);
    }
    return shell_trace_result(uv + offset * u, 1.0f + u * fall, bend, fetches);
}
