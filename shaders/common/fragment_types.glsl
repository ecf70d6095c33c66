// The input and output of the fragment pipeline (common/fragment.glsl).

// The coarse surface at the pixel centre, as the rasterizer interpolates it. World space but for
// uv; the frame is unit and right-handed up to the bitangent sign (docs/conventions.md).
struct SurfacePoint {
    vec3 position;       // on the coarse surface
    vec3 tangent;        // +u
    vec3 bitangent;      // +v
    vec3 normal;         // outward
    vec3 to_eye;         // unit
    float eye_distance;  // eye to position
    vec2 uv;             // unwrapped
    float uv_scale;      // world length of one uv unit here
    vec3 shape_ts;       // shape operator in the tangent frame, 1/uv units
    vec2 duv_dx;         // uv difference to the neighbouring pixel of the 2x2 quad, x and y
    vec2 duv_dy;
};

// What the pixel shows: covered false where the technique reports no hit (the view ray leaves
// the shell: a silhouette), and the caller shows what lies behind. fetches counts the
// technique's and its shadow method's fetches either way.
struct FragmentResult {
    bool covered;
    vec3 color;  // linear RGB
    vec2 uv;     // the seen uv, unwrapped
    float depth;  // eye distance to the seen point
    int fetches;
    float shadow;  // the share of the light hidden from the seen point (0 without shadows)
    int shading_fetches;
};
