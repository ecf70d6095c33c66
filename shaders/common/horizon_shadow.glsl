// The shadow method `horizon` (`--shadows horizon`), usable with every technique in shared code:
// the seen point is shadowed where the light is below the height field's horizon in the light's
// azimuth, read from the horizon map (data/horizon_map.glsl) at the seen uv. One or two fetches,
// whatever the technique: the horizon at a uv between texel centres is the bilinear blend of
// theirs (the blend the map's texture filter does), in azimuth the linear blend of the two
// azimuths around the light's (Sloan & Cohen 2000, section 3). The seen point's own height is
// not read: a point between a low and a high texel takes their horizons' blend (the method's
// approximation; docs/techniques/horizon.md measures it against truth's shadow rays).
//
// Under a disk light (angular radius α > 0) the share hidden is the disk's segment below the
// horizon, disk_share_below((e - H) / α) as the light march's soft shadow has it
// (common/soft_shadow.glsl): the horizon map gives soft shadows at no extra fetch. A light whose
// whole disk is below the tangent plane is hidden (no fetch).

// The horizon's elevation (radians, >= 0) at uv in the azimuth of the tangent-space direction
// `toward` (its x, y; straight up any azimuth serves), at depth scale `depth_scale`.
float horizon_elevation(HorizonMap map, vec2 uv, vec3 toward, float depth_scale,
                        INOUT(int) fetches) {
    int count = clamp(map.params.azimuths, 4, MAX_HORIZON_AZIMUTHS);
    float across = length(vec2(toward.x, toward.y));
    float phi = across > 1e-6f ? atan(toward.y, toward.x) : 0.0f;  // (-π, π]
    float x = phi * (float(count) / 6.28318531f);
    x -= float(count) * floor(x / float(count));  // [0, K): the azimuth as a sample index
    int k0 = min(int(x), count - 1);
    int k1 = k0 + 1 < count ? k0 + 1 : 0;
    float w = clamp(x - float(k0), 0.0f, 1.0f);
    vec4 first = textureLod(map.angles, vec3(uv, float(k0 / 4)), 0.0f);
    fetches += 1;
    float a0 = first[k0 % 4];
    float a1 = first[k1 % 4];
    if (k1 / 4 != k0 / 4) {
        vec4 second = textureLod(map.angles, vec3(uv, float(k1 / 4)), 0.0f);
        fetches += 1;
        a1 = second[k1 % 4];
    }
    // The stored elevation at the reference depth, then the same slope at this depth:
    // atan(tan(A) d / d_ref), written with sin and cos so that A = π/2 stays finite.
    float stored = mix(a0, a1, w) * 1.57079633f;
    return atan(sin(stored) * (depth_scale / HORIZON_REFERENCE_DEPTH), cos(stored));
}

// The share of the light (centre light_ts, unit, tangent space; a disk of angular radius
// `radius`, 0: a point direction) hidden from the point seen at hit: 0 or 1 for a point
// direction, the disk's segment below the horizon for a disk.
float horizon_shadow_hidden(HorizonMap map, TraceResult hit, vec3 light_ts, float radius,
                            TechniqueParams p, INOUT(int) fetches) {
    float elevation = asin(clamp(light_ts.z, -1.0f, 1.0f));
    if (elevation + radius <= 0.0f) {
        return 1.0f;
    }
    float horizon = horizon_elevation(map, hit.uv, light_ts, p.depth_scale, fetches);
    if (radius <= 0.0f) {
        return elevation < horizon ? 1.0f : 0.0f;
    }
    return disk_share_below((elevation - horizon) / radius);
}
