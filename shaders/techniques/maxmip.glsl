// `maxmip`: hierarchical traversal of a max pyramid (Tevs, Ihrke & Seidel, "Maximum Mipmaps for
// Fast, Accurate, and Scalable Dynamic Height Field Rendering", I3D 2008; Drobot's Quadtree
// Displacement Mapping, GPU Pro 2009, is the same walk), down to one bilinear cell, where the
// ray meets the cell's bilinear patch exactly: the root of a quadratic. The answer is the ray's
// first point on the level-0 bilinear field, the field the truth traces, up to float rounding;
// it never steps over a feature, however thin, because a node is only passed over where the
// ray stays above every corner under it (data/max_pyramid.glsl gives the layout and cell space).
// height_lod is not read: the walk is exact for level 0 only.
//
// One walk serves the view ray and the light ray of the shadow test: a ray c(t) = c0 + t dc in
// cell space, height z(t) = z0 + t dz + t^2 curve, t in [0, 1] (curve: the view ray's in a
// curved shell, common/curved_shell.glsl; 0 elsewhere). At each step it stands at t in one node
// of some level k:
// - k >= 1 with maximum m: where the ray is at or below m in the node (from t if it is there
//   already; else, sinking, from where it reaches m), it descends there to the child it is in.
//   Otherwise it passes over the node: on to the neighbour across the face it leaves by.
// - k = 0: one cell; the view ray's hit is the first root of z(t) - h(c(t)) over the cell, the
//   light ray's the first point more than MAXMIP_SHADOW_EPSILON below the patch. None: on to
//   the neighbour.
// After passing to a neighbour in another parent with the ray above all of the node it left, the
// walk goes up a level (to skip more at once where the field is low); within the same parent it
// stays (the walk descended into that parent, so the ray meets its maximum, and a ray that passed
// a cell closer than its highest corner runs near the field, where the parent would only send it
// down again: a read spent for nothing).
// Every step reads one texel (one fetch) and either moves the ray into the next node or changes
// the level, so the walk ends: at a hit, at t = 1, or after MAX_MAXMIP_STEPS (a ray over more
// than about MAX_MAXMIP_STEPS / 2 cells: views within a degree or two of grazing, or shells
// deeper than a few hundred texels), at the point reached, which lies above the surface.

// Along a ray entering a cell at local coordinates `enter` (in [0, 1]^2) and height z_enter,
// moving by `dc` per unit tau, its height z_enter + dz tau + curve tau^2 (curve: 0 but for the
// view ray in a curved shell, common/curved_shell.glsl), the bilinear patch with corners
// (h00, h10, h01, h11) = (r, g, b, a) is quadratic in tau too (its twist term multiplies the two
// axes' motion): f(tau) = z - h = f0 + f1 tau + f2 tau^2. Sets f1 and f2, returns f0.
float patch_gap(vec4 corners, vec2 enter, vec2 dc, float z_enter, float dz, float curve,
                OUT(float) f1, OUT(float) f2) {
    float twist = corners.r - corners.g - corners.b + corners.a;
    float h_enter = mix(mix(corners.r, corners.g, enter.x), mix(corners.b, corners.a, enter.x),
                        enter.y);
    // dh/dtau at the entry, and half its second derivative.
    float slope = (corners.g - corners.r + twist * enter.y) * dc.x +
                  (corners.b - corners.r + twist * enter.x) * dc.y;
    f1 = dz - slope;
    f2 = curve - twist * dc.x * dc.y;
    return z_enter - h_enter;
}

// The first tau in [0, tau_end] where the ray meets the patch (f = 0); -1 when it passes over.
// The smaller root is taken in the form that does not cancel (Numerical Recipes 5.6).
float bilinear_patch_hit(vec4 corners, vec2 enter, vec2 dc, float z_enter, float dz, float curve,
                         float tau_end) {
    float f1;
    float f2;
    float f0 = patch_gap(corners, enter, dc, z_enter, dz, curve, f1, f2);
    if (f0 <= 0.0f) {
        return 0.0f;
    }
    float discriminant = f1 * f1 - 4.0f * f2 * f0;
    if (discriminant < 0.0f) {
        return -1.0f;  // f keeps the sign of f0 > 0: the ray stays above
    }
    float q = -0.5f * (f1 + (f1 < 0.0f ? -sqrt(discriminant) : sqrt(discriminant)));
    // The roots are q / f2 and f0 / q; with f0 > 0 the first crossing is the smaller positive.
    float tau = -1.0f;
    if (q != 0.0f) {
        float root = f0 / q;
        if (root > 0.0f) {
            tau = root;
        }
    }
    if (f2 != 0.0f) {
        float root = q / f2;
        if (root > 0.0f && (tau < 0.0f || root < tau)) {
            tau = root;
        }
    }
    return tau <= tau_end ? tau : -1.0f;
}

// Whether the ray dips more than `epsilon` below the patch for some tau in [0, tau_end]: the
// least of the quadratic there is at an end, or at its vertex when it is convex (f2 > 0).
bool bilinear_patch_below(vec4 corners, vec2 enter, vec2 dc, float z_enter, float dz,
                          float tau_end, float epsilon) {
    float f1;
    float f2;
    float f0 = patch_gap(corners, enter, dc, z_enter, dz, 0.0f, f1, f2);
    float least = min(f0, f0 + (f1 + f2 * tau_end) * tau_end);
    if (f2 > 0.0f) {
        float vertex = clamp(-f1 / (2.0f * f2), 0.0f, tau_end);
        least = min(least, f0 + (f1 + f2 * vertex) * vertex);
    }
    return least < -epsilon;
}

// The t at which the ray c0 + t dc leaves the box [lo, hi] along one axis; beyond the ray's end
// (t = 1) when it does not move on that axis.
float axis_exit(float c0, float dc, float lo, float hi) {
    if (dc > 0.0f) {
        return (hi - c0) / dc;
    }
    if (dc < 0.0f) {
        return (lo - c0) / dc;
    }
    return 2.0f;
}

// Moves node index n of `level` one node along an axis, up the axis for direction > 0, past the
// tile's edge into the next tile (tile: the cell-space position of its first cell, moved by the
// tile's `cells`). Returns whether it changed tile.
bool step_node(INOUT(int) n, INOUT(float) tile, float direction, int level, int cells) {
    if (direction > 0.0f) {
        n += 1;
        if (float(n) * float(1 << level) < float(cells)) {
            return false;
        }
        n = 0;
        tile += float(cells);
        return true;
    }
    n -= 1;
    if (n >= 0) {
        return false;
    }
    n = (cells - 1) >> level;
    tile -= float(cells);
    return true;
}

// Where the ray of height z0 + dz t + curve t^2, at t in a node whose face it leaves by at
// t_exit, is first at or below the node's maximum m: a t in [t, t_exit), or 2 (past the ray's
// end) when it stays above m across the node. A straight ray (curve = 0) gets there only
// sinking, at (m - z0) / dz. A curved one (the view ray in a curved shell) dips below m only where
// its least height over [t, t_exit] (an end, or its lowest point on a convex shell) is at or below
// m, and then reaches m at a root of the quadratic: the first on a convex ray, the second on a
// concave one (it is above m at t, so between them). A root that float rounding puts outside
// [t, t_exit) gives t: descending there is always right, if a read slower.
float ray_reaches_max(float z0, float dz, float curve, float t, float t_exit, float m) {
    float z = z0 + dz * t + curve * t * t;
    if (z <= m) {
        return t;
    }
    if (curve == 0.0f) {
        return dz < 0.0f ? (m - z0) / dz : 2.0f;
    }
    float least = min(z, z0 + dz * t_exit + curve * t_exit * t_exit);
    float lowest = -dz / (2.0f * curve);
    if (curve > 0.0f && lowest > t && lowest < t_exit) {
        least = min(least, z0 + dz * lowest + curve * lowest * lowest);
    }
    if (least > m) {
        return 2.0f;
    }
    // The roots of curve t^2 + dz t + (z0 - m) = 0, q / curve and (z0 - m) / q, in the form that
    // does not cancel (Numerical Recipes 5.6).
    float discriminant = max(dz * dz - 4.0f * curve * (z0 - m), 0.0f);
    float q = -0.5f * (dz + (dz < 0.0f ? -sqrt(discriminant) : sqrt(discriminant)));
    float a = q / curve;
    float b = q != 0.0f ? (z0 - m) / q : a;
    float reach = curve > 0.0f ? min(a, b) : max(a, b);
    return reach >= t && reach < t_exit ? reach : t;
}

// The walk (above) of the ray uv + t offset (uv units) with height z0 + t dz + t^2 curve (curve:
// the view ray's bend in a curved shell, common/curved_shell.glsl; 0 for the light ray, and on a
// flat shell, where every number is the straight ray's). light_ray: the shadow test's meeting (a
// dip below the patch) instead of the view ray's first root. Returns true when the ray met the
// field, at t; false at the end of the ray or of the bound, with t the point reached.
bool maxmip_walk(BakedData baked, vec2 uv, vec2 offset, float z0, float dz, float curve,
                 bool light_ray, OUT(float) t, INOUT(int) fetches) {
    // GLSL keeps samplers out of local variables, so baked.maxmip is read in place.
    int width = baked.maxmip.params.width;
    int height = baked.maxmip.params.height;
    int top_level = baked.maxmip.params.top_level;
    vec2 size = vec2(float(width), float(height));
    // Cell space, the start moved by whole tiles into the first one, [0, W) x [0, H) (the field
    // tiles, so nothing changes; t means the same in the caller's unwrapped uv).
    vec2 start = uv * size - 0.5f;
    vec2 c0 = start - floor(start / size) * size;
    vec2 dc = offset * size;
    // The tile the walk is in, as the cell-space position of its cell (0, 0).
    float tile_x = 0.0f;
    float tile_y = 0.0f;
    // Start at the level whose nodes are about as wide as the ray's run (a steep view starts in
    // its cell), but no higher than MAXMIP_START_LEVEL: each level above the one where the walk
    // meets the field costs a read on the way down.
    float run = max(max(abs(dc.x), abs(dc.y)), 1.0f);
    int level = min(min(int(ceil(log2(run))), MAXMIP_START_LEVEL), top_level);
    int nx = clamp(int(floor(c0.x)), 0, width - 1) >> level;
    int ny = clamp(int(floor(c0.y)), 0, height - 1) >> level;
    t = 0.0f;
    for (int i = 0; i < MAX_MAXMIP_STEPS; ++i) {
        float side = float(1 << level);
        float lo_x = tile_x + float(nx) * side;
        float lo_y = tile_y + float(ny) * side;
        float hi_x = tile_x + min(float(nx + 1) * side, size.x);
        float hi_y = tile_y + min(float(ny + 1) * side, size.y);
        float exit_x = axis_exit(c0.x, dc.x, lo_x, hi_x);
        float exit_y = axis_exit(c0.y, dc.y, lo_y, hi_y);
        float t_exit = min(min(exit_x, exit_y), 1.0f);
        vec4 node = texelFetch(baked.maxmip.pyramid, ivec2(nx, ny), level);
        fetches += 1;
        float z = z0 + dz * t + curve * t * t;
        if (level == 0) {
            vec2 enter = clamp(c0 + dc * t - vec2(lo_x, lo_y), vec2(0.0f), vec2(1.0f));
            float tau_end = max(t_exit - t, 0.0f);
            if (light_ray) {
                if (bilinear_patch_below(node, enter, dc, z, dz, tau_end,
                                         MAXMIP_SHADOW_EPSILON)) {
                    return true;
                }
            } else {
                // The ray's height from here: z + (dz + 2 curve t) tau + curve tau^2.
                float tau =
                    bilinear_patch_hit(node, enter, dc, z, dz + 2.0f * curve * t, curve, tau_end);
                if (tau >= 0.0f) {
                    t = min(t + tau, 1.0f);
                    return true;
                }
            }
        } else {
            float t_reach = ray_reaches_max(z0, dz, curve, t, t_exit, node.r);
            if (t_reach < t_exit) {
                t = max(t, t_reach);
                level -= 1;
                float half_side = float(1 << level);
                vec2 c = c0 + dc * t;
                int child_x = 2 * nx;
                int child_y = 2 * ny;
                float mid_x = tile_x + float(child_x + 1) * half_side;
                float mid_y = tile_y + float(child_y + 1) * half_side;
                // On a boundary, the child the ray moves into; a child beyond the tile's cut (the
                // last node of an odd level) does not exist.
                if ((c.x > mid_x || (c.x == mid_x && dc.x > 0.0f)) &&
                    float(child_x + 1) * half_side < size.x) {
                    child_x += 1;
                }
                if ((c.y > mid_y || (c.y == mid_y && dc.y > 0.0f)) &&
                    float(child_y + 1) * half_side < size.y) {
                    child_y += 1;
                }
                nx = child_x;
                ny = child_y;
                continue;
            }
        }
        // The ray passes over the node: on to the neighbour across the face it leaves by (both,
        // at a corner).
        if (t_exit >= 1.0f) {
            t = 1.0f;
            return false;
        }
        t = max(t, t_exit);  // never back, whatever the rounding of a node's faces
        int parent_x = nx >> 1;
        int parent_y = ny >> 1;
        bool new_tile = false;
        if (exit_x <= t_exit) {
            new_tile = step_node(nx, tile_x, dc.x, level, width) || new_tile;
        }
        if (exit_y <= t_exit) {
            new_tile = step_node(ny, tile_y, dc.y, level, height) || new_tile;
        }
        float node_max = level == 0 ? max(max(node.r, node.g), max(node.b, node.a)) : node.r;
        if (level < top_level && z0 + dz * t + curve * t * t > node_max &&
            (new_tile || (nx >> 1) != parent_x || (ny >> 1) != parent_y)) {
            level += 1;
            nx = nx >> 1;
            ny = ny >> 1;
        }
    }
    return false;
}

// The view ray from the top of the shell at uv (t = 0, height 1) to its bottom (t = 1, height
// 0), as in the other searches: uv + t F, F = full_depth_offset. In a curved shell (p.silhouettes
// = 1) the walk follows the ray over its stay in the shell (shell_ray_span), exactly too: the
// parabola's height against each node's maximum and each cell's patch; a ray that comes out
// through the top without meeting the field misses (hit = false).
TraceResult trace_maxmip(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                         TechniqueParams p) {
    int fetches = 0;
    float fall;
    float curve;
    float bend;
    vec2 offset = shell_ray_span(safe_view(view_ts), p, fall, curve, bend);
    float u;
    bool met = maxmip_walk(baked, uv, offset, 1.0f, fall, curve, false, u, fetches);
    return shell_span_result(uv, offset, u, fall, met, bend, fetches);
}

// maxmip's self-shadowing: the same walk up the light ray from the seen point (uv, h) to the top
// of the shell, uv + t (1 - h) L, height h + t (1 - h), L = l.xy / l.z * s (the march's ray,
// common/light_march.glsl, without its samples): shadowed where the ray dips more than
// MAXMIP_SHADOW_EPSILON below the field, which is exact for the bilinear field up to that
// tolerance (the ray starts on the surface, where float rounding puts it a little above or
// below). A light below the tangent plane shadows, as for the march. Up to MAX_MAXMIP_STEPS
// fetches; a walk that reaches that bound is lit.
bool maxmip_in_shadow(sampler2D material, BakedData baked, TraceResult hit, vec3 light_ts,
                      TechniqueParams p, INOUT(int) fetches) {
    if (light_ts.z <= 0.0f) {
        return true;
    }
    float above = shell_above(hit.height);
    if (above <= 0.0f) {
        return false;  // at the top of the shell nothing rises above the light ray
    }
    vec2 climb = -full_depth_offset(safe_view(light_ts), p.depth_scale) * above;
    float t;
    return maxmip_walk(baked, hit.uv, climb, 1.0f - above, above, 0.0f, true, t, fetches);
}
