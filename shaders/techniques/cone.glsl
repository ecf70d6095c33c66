// `cone`: cone step mapping (Dummer, "Cone Step Mapping", 2006) made robust for the bilinear
// field, after Bán, Valasek, Bálint & Vad, "Robust Cone Step Mapping" (EGSR 2024): cones bound
// the bilinear patches, not only the texels, and the trace never takes a step shorter than the
// rest of a cell. The answer is the ray's first point on the level-0 bilinear field, the field
// the truth traces, up to float rounding, as maxmip's is; it never steps over a feature, however
// thin.
//
// The ray c(t) = c0 + t dc in cell space (data/max_pyramid.glsl), height z(t) = 1 - t, runs from
// the top of the shell (t = 0) to its bottom (t = 1). Each step stands at t in one cell and reads
// the cell's cone for the ray's quadrant (data/cone_map.glsl): apex at the cell's largest corner
// m, r cells per unit of height. Where the ray is above m, every point of it up to where it leaves
// the cone (cone_exit: its max-norm distance from the cell, which grows from the cell's faces on,
// reaches r times its height above m) lies inside the cone, so it meets no field there: the ray
// jumps to that point when it lies beyond the cell (always, if the ray is still above m where it
// leaves the cell). Otherwise (the ray at or below m, or a cone too narrow to leave the cell), one
// more read gives the cell's four corners (the max pyramid's level 0) and the ray meets the cell's
// patch exactly: the quadratic of bilinear_patch_hit (techniques/maxmip.glsl); none, on to the
// next cell. A cone that did not leave its cell means the ray runs close to the field, where the
// next cells' cones are short too, so from there the trace walks: it tests cells one by one,
// reading only their corners, until it enters a cell above the cell's largest corner (10 to 13 %
// fewer reads than reading every cell's cone first, docs/techniques/cone.md). So every step
// leaves the cell it read, and the trace ends: at a hit, at t = 1, or after MAX_CONE_STEPS cells
// (a ray over more than 512 cells: views within a degree or two of grazing on large shells), at
// the point reached, which lies above the surface. `relaxed-cone` (techniques/relaxed_cone.glsl)
// runs the same trace, trace_cone_map, over relaxed cones, with one more rule for a jump that
// ends under the field.
// In a curved shell (p.silhouettes = 1, common/curved_shell.glsl) t is the fraction of the ray's
// stay in the shell (shell_ray_span) and its height z(t) = 1 + fall t + curve t^2. A cone jump
// then follows a straight lower bound of the ray from its height at t, sinking at the ray's
// steepest over the rest of it (its slope at t on a convex shell, at t = 1 on a concave one):
// every point of the bound inside the cone is below the ray's, so the ray is inside it too. The
// cell's patch hit takes the ray's curve; a ray that comes out through the top meets nothing
// (hit = false). On a flat shell fall = -1 and curve = 0, and every number is the flat trace's.
// height_lod is not read: the cones and corners are level 0's.

// The cell of the cone map that the point c (cell space, any tile) lies in: its index in the
// first tile, and the cell-space position of the first cell of c's tile.
void locate_cell(vec2 c, vec2 size, OUT(ivec2) cell, OUT(vec2) tile) {
    vec2 whole = floor(c);
    tile = floor(whole / size) * size;
    cell = clamp(ivec2(whole - tile), ivec2(0), ivec2(size) - 1);
}

// Where the ray leaves the cone of its cell (ratio r), standing at t in the cell `above` over the
// apex's height m and sinking by at most `sink` per unit of t from there on (1 on a flat shell):
// its height over m is at least above - sink (t' - t), so it is inside the cone up to the first
// of t_m = t + above / sink, where that bound reaches m, and, per axis a it moves along (|dc_a|
// cells per unit of t), where its distance beyond the cell's face, |dc_a| (t' - exit_a), reaches
// the cone's width at the bound's height, r (above - sink (t' - t)):
// t' = (|dc_a| exit_a + r (sink t + above)) / (|dc_a| + r sink). A ray that sinks no more
// (sink 0: rising in a curved shell) leaves only by the width.
float cone_exit(float t, float above, float sink, float exit_x, float exit_y, vec2 speed,
                float r) {
    float t_cone = sink > 0.0f ? t + above / sink : 2.0f;
    float reach = r * (sink * t + above);
    float widening = r * sink;
    if (speed.x > 0.0f) {
        t_cone = min(t_cone, (speed.x * exit_x + reach) / (speed.x + widening));
    }
    if (speed.y > 0.0f) {
        t_cone = min(t_cone, (speed.y * exit_y + reach) / (speed.y + widening));
    }
    return t_cone;
}

// relaxed-cone's end (techniques/relaxed_cone.glsl): the start of a piece at most a cell long
// (along each axis) of the jump [a, b] that holds its crossing: the ray is above the field at a
// and at or under it at b, and crosses it once between.
float halve_relaxed_jump(BakedData baked, vec2 c0, vec2 dc, float fall, float curve, vec2 size,
                         float a, float b, INOUT(int) fetches) {
    float cells_per_t = max(abs(dc.x), abs(dc.y));
    for (int k = 0; k < MAX_RELAXED_HALVINGS && cells_per_t * (b - a) > 1.0f; ++k) {
        float mid = 0.5f * (a + b);
        vec2 c = c0 + dc * mid;
        ivec2 cell;
        vec2 tile;
        locate_cell(c, size, cell, tile);
        vec4 corners = texelFetch(baked.maxmip.pyramid, cell, 0);
        fetches += 1;
        vec2 f = clamp(c - tile - vec2(cell), vec2(0.0f), vec2(1.0f));
        float h = mix(mix(corners.r, corners.g, f.x), mix(corners.b, corners.a, f.x), f.y);
        if (shell_span_height(mid, fall, curve) > h) {
            a = mid;
        } else {
            b = mid;
        }
    }
    return a;
}

// The trace of both: `cones` is baked.cone or baked.relaxed_cone, `relaxed` says which (a relaxed
// jump may end under the field, then halve_relaxed_jump finds its crossing).
TraceResult trace_cone_map(BakedData baked, ConeMap cones, bool relaxed, vec2 uv, vec3 view_ts,
                           TechniqueParams p) {
    int fetches = 0;
    float fall;
    float curve;
    float bend;
    vec2 offset = shell_ray_span(safe_view(view_ts), p, fall, curve, bend);
    // The most the ray sinks per unit of t from t on: its slope fall + 2 curve t is least at t on
    // a convex shell and at the end on a concave one (1 at every t on a flat shell).
    float end_sink = -(fall + 2.0f * curve);
    int width = baked.maxmip.params.width;
    int height = baked.maxmip.params.height;
    vec2 size = vec2(float(width), float(height));
    vec2 c0 = uv * size - 0.5f;
    vec2 dc = offset * size;
    // The ray's quadrant picks its cones (data/cone_map.glsl): a block of rows, and a channel.
    ivec2 cone_rows = ivec2(0, dc.y >= 0.0f ? height : 0);
    bool towards_plus_x = dc.x >= 0.0f;
    ivec2 cell;
    vec2 tile;
    locate_cell(c0, size, cell, tile);
    float t = 0.0f;
    float jump_start = -1.0f;  // relaxed: where the jump that brought the ray here began; -1: none
    bool walking = false;  // testing cells one by one, without reading their cones
    bool halved = false;  // relaxed: the crossing was found; walk to it, no more cones
    bool met = false;
    for (int i = 0; i < MAX_CONE_STEPS; ++i) {
        float z = shell_span_height(t, fall, curve);
        float slope = fall + 2.0f * curve * t;
        vec2 lo = tile + vec2(cell);
        float exit_x = axis_exit(c0.x, dc.x, lo.x, lo.x + 1.0f);
        float exit_y = axis_exit(c0.y, dc.y, lo.y, lo.y + 1.0f);
        float t_exit = min(min(exit_x, exit_y), 1.0f);
        bool jumped = false;
        if (!walking) {
            vec4 cone = texelFetch(cones.cones, cell + cone_rows, 0);
            fetches += 1;
            float above = z - cone.r;
            if (above > 0.0f) {
                float ratio = towards_plus_x ? cone.b : cone.g;
                float sink = max(max(-slope, end_sink), 0.0f);
                float t_cone = cone_exit(t, above, sink, exit_x, exit_y, abs(dc), ratio);
                if (t_cone > 1.0f && shell_ray_leaves_top(bend)) {
                    t = 1.0f;  // the ray comes out through the top inside the cone: a miss
                    break;
                }
                if (t_cone > t_exit) {
                    float from = t;
                    t = t_cone;
                    ivec2 from_cell = cell;
                    vec2 from_tile = tile;
                    locate_cell(c0 + dc * t, size, cell, tile);
                    if (cell != from_cell || tile != from_tile) {
                        jump_start = relaxed ? from : -1.0f;
                        continue;
                    }
                    // Float rounding left the landing point on the cell's own face (it would
                    // read this cone again and again): cross the face by index, as the walk does.
                    jumped = true;
                }
            }
        }
        if (!jumped) {
            vec4 corners = texelFetch(baked.maxmip.pyramid, cell, 0);
            fetches += 1;
            vec2 enter = clamp(c0 + dc * t - lo, vec2(0.0f), vec2(1.0f));
            // A relaxed jump that ended here, at or below this cell's largest corner, and under
            // the field: the one crossing lies on the jump.
            float f1;
            float f2;
            bool under = jump_start >= 0.0f &&
                         patch_gap(corners, enter, dc, z, slope, curve, f1, f2) <= 0.0f;
            if (under) {
                t = halve_relaxed_jump(baked, c0, dc, fall, curve, size, jump_start, t, fetches);
                locate_cell(c0 + dc * t, size, cell, tile);
                jump_start = -1.0f;
                walking = true;
                halved = true;
                continue;
            }
            // After a cone read that did not leave its cell, walk; a walk ends in a cell the ray
            // entered above its largest corner, where a cone may reach far again (not after a
            // halving: the hit is a cell or two ahead).
            bool clear = z > max(max(corners.r, corners.g), max(corners.b, corners.a));
            walking = halved || !(walking && clear);
            float tau =
                bilinear_patch_hit(corners, enter, dc, z, slope, curve, max(t_exit - t, 0.0f));
            if (tau >= 0.0f) {
                t = min(t + tau, 1.0f);
                met = true;
                break;
            }
        }
        jump_start = -1.0f;
        if (t_exit >= 1.0f) {
            t = 1.0f;
            break;
        }
        // On to the neighbour across the face the ray leaves by (both, at a corner).
        t = max(t, t_exit);
        if (exit_x <= t_exit) {
            step_node(cell.x, tile.x, dc.x, 0, width);
        }
        if (exit_y <= t_exit) {
            step_node(cell.y, tile.y, dc.y, 0, height);
        }
    }
    return shell_span_result(uv, offset, t, fall, met, bend, fetches);
}

TraceResult trace_cone(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                       TechniqueParams p) {
    return trace_cone_map(baked, baked.cone, false, uv, view_ts, p);
}
