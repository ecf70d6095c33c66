// View-vector helpers shared by the techniques.

// A unit tangent-frame direction in uv space, where a u unit, a v unit and depth_scale of depth
// span one world length (src/core/uv_tiling.hpp): the map to world is diag(aspect, 1) there, so
// a direction maps back by its inverse, renormalised. aspect (1, 1) returns d as it is.
vec3 uv_space_direction(vec3 d, vec2 aspect) {
    if (aspect == vec2(1.0f)) {
        return d;
    }
    return normalize(vec3(d.x / aspect.x, d.y / aspect.y, d.z));
}

// A unit normal of uv space in the tangent frame: normals map by the inverse transpose of
// diag(aspect, 1), the same diag(1 / aspect, 1) as uv_space_direction's.
vec3 true_normal(vec3 n, vec2 aspect) {
    return uv_space_direction(n, aspect);
}

// The view vector with its cosine kept at or above MIN_VIEW_COSINE, renormalised.
vec3 safe_view(vec3 view_ts) {
    return normalize(vec3(view_ts.x, view_ts.y, max(view_ts.z, MIN_VIEW_COSINE)));
}

// The uv offset of the view ray from the top of the shell to its bottom (D from 1 to 0):
// -v.xy / v.z * depth_scale. Marching techniques step along it.
vec2 full_depth_offset(vec3 view, float depth_scale) {
    return -vec2(view.x, view.y) / view.z * depth_scale;
}

TraceResult trace_result(vec2 uv, float height, int fetches) {
    TraceResult r;
    r.uv = uv;
    r.height = height;
    r.depth = 1.0f - height;
    r.fetches = fetches;
    r.hit = true;
    return r;
}

// No hit: the view ray leaves the shell (a silhouette); uv and height are those of the top.
TraceResult no_hit_result(vec2 uv, int fetches) {
    TraceResult r = trace_result(uv, 1.0f, fetches);
    r.hit = false;
    return r;
}

// Layer count of the linear searches, interpolated by view angle (Tatarchuk 2006): min_layers
// looking straight down, max_layers at grazing angles, where the ray crosses more texels.
int layer_count(vec3 view, TechniqueParams p) {
    int lo = clamp(p.min_layers, 1, MAX_LAYERS);
    int hi = clamp(p.max_layers, lo, MAX_LAYERS);
    return int(mix(float(hi), float(lo), clamp(view.z, 0.0f, 1.0f)) + 0.5f);
}
