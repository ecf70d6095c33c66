// The linear search of steep, pom, relief and secant: steep's march (docs/techniques/steep.md)
// through n layers of height 1/n, the ray moving step_uv per layer, stopping at the first
// sample at or below the surface. Returns true when it bracketed a crossing: then the sample
// before the last was above the field by `above` = layer - D > 0 and the last one
// (uv_below, layer_below) is at or below it by `below` = layer - D <= 0, so the ray meets the
// field between them (the ray's height over the field is continuous along the ray). False
// when the very first sample is already at or below the surface, or when the march reached
// the bottom without one at or below (float rounding of the layer above D = 0): then
// (uv_below, layer_below) is the last sample, as steep returns it. Up to n + 1 fetches.
bool march_to_bracket(sampler2D material, vec2 uv, vec2 step_uv, float step_height, int n,
                      float lod, OUT(vec2) uv_below, OUT(float) layer_below, OUT(float) above,
                      OUT(float) below, INOUT(int) fetches) {
    uv_below = uv;
    layer_below = 1.0f;
    float d = height_at(material, uv_below, lod, fetches);
    above = layer_below - d;
    int marched = 0;
    for (int i = 0; i < MAX_LAYERS; ++i) {
        if (i >= n || layer_below <= d) {
            break;
        }
        above = layer_below - d;
        uv_below += step_uv;
        layer_below -= step_height;
        d = height_at(material, uv_below, lod, fetches);
        marched += 1;
    }
    below = layer_below - d;
    return marched > 0 && below <= 0.0f;
}
