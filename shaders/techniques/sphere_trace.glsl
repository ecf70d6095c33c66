// `sphere-trace`: sphere tracing in a distance volume, Donnelly 2005 (GPU Gems 2, ch. 8; the
// idea is Hart 1996's). The ray runs from the top of the shell at uv (t = 0, height 1) to its
// bottom (t = 1, height 0): P(t) = (uv + t * offset, 1 - t), offset = full_depth_offset. The
// volume gives, at any point, a distance d (uv units, heights scaled by depth_scale) within which
// there is no surface, so the ray may advance by d: t += d / L, L = |(offset, depth_scale)| the
// ray's length per unit of t (Donnelly's listing 8-2 steps the same way, in texture space).
//
// What keeps a step from jumping a feature: d is a lower bound everywhere, not only at voxels.
// The baked voxel distance is exact to a hull that contains the bilinear solid
// (bake/distance_bake.hpp), each stored code is rounded down, and sample_margin (half a voxel's
// diagonal and the filter's rounding, bake/distance_textures.hpp) is subtracted from the
// trilinear sample, which exceeds the distance by at most that between voxels. So a step of d
// ends outside the solid, and a one-texel wall is never stepped over
// (tests/techniques/sphere_trace_test.cpp checks both on random fields and on `grates`).
//
// Near the surface d shrinks to nothing (it is 0 on the hull, and negative within the margin of
// it), and pure sphere tracing would crawl. So once the free distance is shorter than a layer of
// steep's linear march (1/n of the ray, n = layer_count, the `layers` axis), the trace turns into
// relief's march from there on: relief's samples t_k = k / n after the point reached, one height
// fetch each, the first at or below the surface closing the bracket [t_(k-1), t_k], then N binary
// steps that halve it (the answer is its end below the surface). Every sample relief would check
// before that point lies on a stretch a sphere step proved empty, so relief's march would pass it
// too: sphere-trace finds relief's bracket and returns relief's answer (up to float rounding),
// with the volume's reads in place of relief's fetches over open space. It spends fewer fetches
// wherever the ray crosses open space more than a layer at a time.
// Up to n + 2 + N fetches: volume reads until the first short one (at most n, each step at least
// a layer), then relief's samples after the point reached (from t = 0 when there was no step),
// then N.

// The volume's lower bound on the distance from (uv, height) to the surface of a shell of depth
// `depth_scale`, in uv units (it may be negative near the surface). One fetch. A volume baked for
// depth s0 measures heights scaled by s0; at depth s every segment is at least min(1, s / s0) times
// as long as there (only the height axis is scaled), so the bound holds at any depth, exact at s0.
float distance_bound(DistanceVolume volume, vec2 uv, float height, float depth_scale,
                     INOUT(int) fetches) {
    fetches += 1;
    float slices = float(volume.params.slices);
    float r = (clamp(height, 0.0f, 1.0f) * (slices - 1.0f) + 0.5f) / slices;
    float stored = textureLod(volume.distance, vec3(uv, r), 0.0f).r;
    float baked_depth = volume.params.depth_scale;
    float scale = baked_depth > 0.0f ? min(1.0f, depth_scale / baked_depth) : 1.0f;
    return (stored * volume.params.max_distance - volume.params.sample_margin) * scale;
}

// With p.silhouettes = 1 the ray runs in a shell curved with the mesh (common/curved_shell.glsl):
// it is the parabola (uv + t offset, H(t)) in the volume's coordinates, for t up to the length L
// it stays in the shell, relief's samples are t_k = k L / n, and a step of the free distance d
// advances t by d over the most the curve can move per unit of t, |(offset, s (2 c t - 1))|,
// at most |(offset, s m)| with m = sqrt(max(1, 1 - 4c)) over [0, L] (1 where c >= 0): so the arc
// it covers stays inside the ball the volume proved empty. A ray that leaves through the top
// with no sample at or below the surface misses (hit = false). On a flat shell (c = 0, L = 1,
// m = 1) every number is the flat trace's, bit for bit.
TraceResult trace_sphere_trace(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                               TechniqueParams p) {
    int fetches = 0;
    vec3 v = safe_view(view_ts);
    int n = layer_count(v, p);
    vec2 offset = full_depth_offset(v, p.depth_scale);
    float bend = shell_bend(v, p);
    float ray_length = shell_ray_length(bend);
    float most_climb = sqrt(max(1.0f, 1.0f - 4.0f * bend));
    // Kept above 0, so a flat shell (depth 0) steps to its bottom at once instead of dividing 0/0.
    float length_per_t = max(length(vec3(offset, p.depth_scale * most_climb)), 1e-12f);
    float linear_step = ray_length / float(n);
    float t_above = 0.0f;  // the last point known to be above the surface
    for (int i = 0; i < MAX_LAYERS; ++i) {
        if (i >= n) {
            break;
        }
        float free_t = distance_bound(baked.distance, uv + offset * t_above,
                                      shell_ray_height(1.0f - t_above, bend), p.depth_scale,
                                      fetches) /
                       length_per_t;
        if (free_t < linear_step || t_above + free_t >= ray_length) {
            break;
        }
        t_above += free_t;
    }
    // Relief's samples from there: the first is k = floor(t_above n / L) + 1, or k = 0 when the
    // volume gave no step at all (t_above = 0 is not known to be above: the ray may start inside,
    // on top of a wall, where relief answers uv itself); a sample at t_above itself when rounding
    // puts t_above n / L just below an integer is above, so it only costs a fetch. On a flat or
    // concave shell t = L (k = n) is at or below every height, so the march ends by k = n; a ray
    // that leaves a convex shell through the top may find none.
    float t_below = ray_length;
    bool found = false;
    int k = t_above > 0.0f ? int(floor(t_above / ray_length * float(n))) + 1 : 0;
    for (int i = 0; i <= MAX_LAYERS; ++i) {
        if (k > n) {
            break;
        }
        float t = float(k) * ray_length / float(n);
        float d = height_at(material, uv + offset * t, p.height_lod, fetches);
        if (shell_ray_height(1.0f - t, bend) <= d) {
            t_below = t;
            found = true;
            break;
        }
        k += 1;
    }
    if (k == 0) {
        return trace_result(uv, 1.0f, fetches);  // at or below the surface where it enters
    }
    if (!found && shell_ray_leaves_top(bend)) {
        return no_hit_result(uv, fetches);
    }
    // The sample before: t_above itself, or a sample on a stretch stepped over as empty.
    t_above = float(k - 1) * ray_length / float(n);
    int steps = clamp(p.refinement_steps, 0, MAX_REFINEMENT_STEPS);
    for (int i = 0; i < MAX_REFINEMENT_STEPS; ++i) {
        if (i >= steps) {
            break;
        }
        float t = 0.5f * (t_above + t_below);
        float d = height_at(material, uv + offset * t, p.height_lod, fetches);
        if (shell_ray_height(1.0f - t, bend) <= d) {
            t_below = t;
        } else {
            t_above = t;
        }
    }
    return shell_trace_result(uv + offset * t_below, 1.0f - t_below, bend, fetches);
}

// sphere-trace's self-shadowing: the search techniques' light march (common/light_march.glsl)
// with the volume's free distance skipping samples. The march's samples are
// uv_k = uv + k (1 - h)/m * L, height_k = h + k (1 - h)/m, k = 1 .. m - 1. Where the volume is
// read at sample k, a free distance f > 0 means the sample and every one within f along the ray
// lie outside the solid, so they need no fetch: the march goes on floor(f / |step|) + 1 samples
// later. Elsewhere the height is fetched as the march does. The decision is the march's (no
// sample passed over could have been inside), with volume reads in place of height fetches over
// open space. The volume is read only where it may pay: after a step it gave, or after a height
// fetch found the ray more than a step and the volume's margin above the field (f is at most
// that clearance, the distance to the surface point straight below, less the margin). The light
// ray leaves the surface where the volume gives nothing, so it starts with height fetches.
// Up to 2 (MAX_LAYERS - 1) fetches.
bool sphere_trace_in_shadow(sampler2D material, BakedData baked, TraceResult hit, vec3 light_ts,
                            TechniqueParams p, INOUT(int) fetches) {
    if (light_ts.z <= 0.0f) {
        return true;
    }
    vec2 step_uv;
    float step_height;
    int steps = light_march_steps(hit.height, safe_view(light_ts), p, step_uv, step_height);
    // One step's length in the volume's metric (uv units, heights scaled by the depth), kept
    // above 0 so that a flat shell divides by something.
    float step_length = max(length(vec3(step_uv, step_height * p.depth_scale)), 1e-12f);
    bool read_volume = false;
    int k = 1;
    for (int i = 0; i < MAX_LAYERS; ++i) {
        if (k >= steps) {
            break;
        }
        vec2 uv_k = hit.uv + step_uv * float(k);
        float height_k = hit.height + step_height * float(k);
        if (read_volume) {
            float free = distance_bound(baked.distance, uv_k, height_k, p.depth_scale, fetches);
            if (free > 0.0f) {
                int passed = int(min(floor(free / step_length), float(MAX_LAYERS)));
                read_volume = passed > 0;
                k += 1 + passed;
                continue;
            }
        }
        float d = height_at(material, uv_k, p.height_lod, fetches);
        if (d > height_k) {
            return true;
        }
        read_volume = (height_k - d) * p.depth_scale >=
                      step_length + baked.distance.params.sample_margin;
        k += 1;
    }
    return false;
}
