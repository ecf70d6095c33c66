// The linear search of steep, pom, relief and secant: steep's march (docs/techniques/steep.md)
// through n layers, the ray moving step_uv and the flat shell's layer falling step_height per
// step (common/curved_shell.glsl's shell_march_steps: 1/n on a flat shell), stopping at the first
// sample at or below the surface. The ray's height at a sample is shell_ray_height(layer, bend):
// the layer itself on a flat shell (bend = 0). Returns true when it bracketed a crossing: then
// the sample before the last was above the field by `above` = height - D > 0 and the last one
// (uv_below, layer_below) is at or below it by `below` = height - D <= 0, so the ray meets the
// field between them (the ray's height over the field is continuous along the ray). False
// when the very first sample is already at or below the surface, or when the march reached
// its end without one at or below: the bottom (float rounding of the layer above D = 0), or the
// top of a curved shell, where the ray missed; then (uv_below, layer_below) is the last sample
// (unbracketed_result below answers both). Up to n + 1 fetches.
bool march_to_bracket(sampler2D material, vec2 uv, vec2 step_uv, float step_height, float bend,
                      int n, float lod, OUT(vec2) uv_below, OUT(float) layer_below,
                      OUT(float) above, OUT(float) below, INOUT(int) fetches) {
    uv_below = uv;
    layer_below = 1.0f;
    float d = height_at(material, uv_below, lod, fetches);
    float ray_height = shell_ray_height(layer_below, bend);
    above = ray_height - d;
    int marched = 0;
    for (int i = 0; i < MAX_LAYERS; ++i) {
        if (i >= n || ray_height <= d) {
            break;
        }
        above = ray_height - d;
        uv_below += step_uv;
        layer_below -= step_height;
        ray_height = shell_ray_height(layer_below, bend);
        d = height_at(material, uv_below, lod, fetches);
        marched += 1;
    }
    below = ray_height - d;
    return marched > 0 && below <= 0.0f;
}

// The answer of a march that bracketed nothing: no hit where the ray came out through the top of
// a curved shell, else its last sample (uv_below, layer_below), as steep returns it.
TraceResult unbracketed_result(vec2 uv, vec2 uv_below, float layer_below, float below, float bend,
                               int fetches) {
    return shell_ray_missed(below, bend) ? no_hit_result(uv, fetches)
                                         : shell_trace_result(uv_below, layer_below, bend, fetches);
}
