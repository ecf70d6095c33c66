// Soft self-shadowing under a disk light (LightParams.angular_radius α > 0, `--light-radius`;
// docs/techniques/README.md, "Soft shadows"), one method for every technique that shadows
// itself. From the seen point (uv, height h) the field's horizon along the light's azimuth, the
// highest elevation H = max_k atan((D_k - h) s / |x_k|) over samples x_k along the azimuth (uv
// units; heights times the depth s), hides the part of the disk below it. Taken as a straight
// edge across the disk (the field's profile along the one azimuth), that part is the segment
// below a chord (e - H) / α radii from the disk's centre at elevation e:
//     (acos x - x sqrt(1 - x^2)) / pi,  x = (e - H) / α clamped to [-1, 1],
// the closed form truth is tested against (tests/truth/truth_shadow_test.cpp). It is Tatarchuk
// 2006's soft shadow (samples along the light ray, each blocker's height over its distance giving
// a penumbra that hardens where the blocker is close) with that ratio's arctangent as the
// horizon, and the disk's share below it as the light hidden.
//
// The samples are the light march's (common/light_march.glsl) for the disk's lowest ray, at
// elevation max(e - α, MIN_SOFT_SHADOW_ELEVATION): every blocker that hides part of the disk
// rises above that ray before it leaves the top of the shell, and the tangent plane itself hides
// what lies below elevation 0 (H starts at 0). A disk wholly below the tangent plane is hidden
// (1, no fetches); the march stops once the horizon hides the whole disk.
// Up to MAX_LAYERS - 1 fetches.

// The lowest ray the march follows: a disk reaching below it is marched at this elevation.
const float MIN_SOFT_SHADOW_ELEVATION = 0.0174533f;  // 1 degree, radians

// The share of a disk's area below a chord x radii from its centre (x > 0: the chord below it).
float disk_share_below(float x) {
    float c = clamp(x, -1.0f, 1.0f);
    return (acos(c) - c * sqrt(1.0f - c * c)) / 3.14159265f;
}

// The share of the disk light (centre light_ts, unit, tangent space; angular radius `radius`)
// hidden from the point seen at hit.
float soft_shadow_hidden(sampler2D material, TraceResult hit, vec3 light_ts, float radius,
                         TechniqueParams p, INOUT(int) fetches) {
    float elevation = asin(clamp(light_ts.z, -1.0f, 1.0f));
    if (elevation + radius <= 0.0f) {
        return 1.0f;
    }
    // The light's azimuth; straight overhead any azimuth serves (the disk is above every
    // horizon the shell can hold unless it is wider than the view from the bottom).
    float across = length(vec2(light_ts.x, light_ts.y));
    vec2 azimuth = across > 1e-6f ? vec2(light_ts.x, light_ts.y) / across : vec2(1.0f, 0.0f);
    float lowest = max(elevation - radius, MIN_SOFT_SHADOW_ELEVATION);
    vec3 low_ray = vec3(azimuth * cos(lowest), sin(lowest));
    vec2 step_uv;
    float step_height;
    int steps = light_march_steps(hit.height, low_ray, p, step_uv, step_height);
    float step_length = length(step_uv);
    float horizon = 0.0f;
    for (int k = 1; k < MAX_LAYERS; ++k) {
        if (k >= steps) {
            break;
        }
        float d = height_at(material, hit.uv + step_uv * float(k), p.height_lod, fetches);
        float rise = (d - hit.height) * p.depth_scale;
        if (rise > 0.0f) {
            horizon = max(horizon, atan(rise, step_length * float(k)));
            if (horizon >= elevation + radius) {
                return 1.0f;
            }
        }
    }
    return disk_share_below((elevation - horizon) / radius);
}
