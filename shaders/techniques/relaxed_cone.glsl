// `relaxed-cone`: relaxed cone stepping (Policarpo & Oliveira, "Relaxed Cone Stepping for Relief
// Mapping", GPU Gems 3, ch. 18, 2007), with cones exact for the bilinear field (bake/
// relaxed_cone_map.hpp) and an exact end: the answer is the ray's first point on the level-0
// bilinear field, as cone's and maxmip's are, up to float rounding.
//
// The trace is cone's (trace_cone_map, techniques/cone.glsl: the same cell space, quadrants,
// cone_exit, walk and bound), with wider cones: a relaxed cone may hold points of the field, but
// no ray from above its cell comes out of the field inside it, so a jump crosses the field at
// most once. Where a jump ends above its new cell's largest corner, it crossed nothing (the ray
// is above the field at both ends, so it crossed an even number of times: none), and the trace
// goes on. Where it ends at or below, the cell's corners tell whether the ray is under the field
// there; if so, the one crossing lies on the jump: halving it (halve_relaxed_jump, one read of
// corners per half) down to a piece at most a cell long, then walking cell by cell with the
// exact patch hit (bilinear_patch_hit, techniques/maxmip.glsl) from the piece's start, gives the
// first hit; the walk then goes on without cones to the end, so a rounding that misses the hit
// cannot start a second halving. Bounded: MAX_CONE_STEPS steps of at most two reads, plus one
// halving of at most MAX_RELAXED_HALVINGS reads.
// In a curved shell the trace is cone's there (techniques/cone.glsl). The relaxed cones are baked
// for straight rays; that the shell's parabola, too, crosses the field at most once inside one is
// measured (tests/techniques/curved_shell_exact_test.cpp), not proven.
// height_lod is not read: the cones and corners are level 0's.

TraceResult trace_relaxed_cone(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                               TechniqueParams p) {
    return trace_cone_map(baked, baked.relaxed_cone, true, uv, view_ts, p);
}
