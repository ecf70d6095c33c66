// The self-shadowing of the search techniques (steep, pom, relief, secant, sphere-trace): from
// the seen point, the ray toward the light is marched up through the same height field in
// layers, as steep marches the view ray down (McGuire & McGuire 2005, "Steep Parallax Mapping",
// its shadow test; Tatarchuk 2006's hard shadows). The point is shadowed when the field rises
// above the light ray at a sample.
//
// The light ray from the seen point (uv, height h) climbs the 1 - h of the shell above it:
// uv(k) = uv + k (1 - h) / m * L,  height(k) = h + k (1 - h) / m,  L = l.xy / l.z * s
// (the offset of full_depth_offset with the direction reversed), with m = ceil((1 - h) n) steps
// of the shell's layer 1/n, n = layer_count(l, p) by the light's elevation as the view's march
// has it. Samples k = 1 .. m - 1 (k = m is the top, where no height reaches above the ray). A
// light below the tangent plane (l.z <= 0) shadows, as vdm's test has it.
// Up to MAX_LAYERS - 1 fetches (m - 1 <= n - 1).

// The shell above a point at `height`: none at or above the top, or for NaN (shared with maxmip's
// shadow walk).
float shell_above(float height) {
    return height < 1.0f ? 1.0f - max(height, 0.0f) : 0.0f;
}

// The light ray's samples for a point at `height` and a light l above the tangent plane: returns
// m, and the step of uv and of height between samples (shared with sphere-trace's shadow test).
int light_march_steps(float height, vec3 l, TechniqueParams p, OUT(vec2) step_uv,
                      OUT(float) step_height) {
    float above = shell_above(height);
    int steps = int(ceil(above * float(layer_count(l, p))));
    step_height = above / float(max(steps, 1));
    step_uv = -full_depth_offset(l, p.depth_scale) * step_height;
    return steps;
}

bool height_march_in_shadow(sampler2D material, BakedData baked, TraceResult hit, vec3 light_ts,
                            TechniqueParams p, INOUT(int) fetches) {
    if (light_ts.z <= 0.0f) {
        return true;
    }
    vec2 step_uv;
    float step_height;
    int steps = light_march_steps(hit.height, safe_view(light_ts), p, step_uv, step_height);
    for (int k = 1; k < MAX_LAYERS; ++k) {
        if (k >= steps) {
            break;
        }
        float d = height_at(material, hit.uv + step_uv * float(k), p.height_lod, fetches);
        if (d > hit.height + step_height * float(k)) {
            return true;
        }
    }
    return false;
}
