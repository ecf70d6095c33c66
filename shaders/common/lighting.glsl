// The light's direction and radiance at a world-space point, shared by every renderer.

vec3 light_direction(LightParams light, vec3 point) {
    if (light.kind == LIGHT_DIRECTIONAL) {
        return normalize(light.vector);
    }
    vec3 offset = light.vector - point;
    float d = length(offset);
    return d < MIN_LIGHT_DISTANCE ? vec3(0.0f, 1.0f, 0.0f) : offset / d;
}

vec3 light_radiance(LightParams light, vec3 point) {
    if (light.kind == LIGHT_DIRECTIONAL) {
        return light.radiance;
    }
    float d = max(length(light.vector - point), MIN_LIGHT_DISTANCE);
    return light.radiance / (d * d);
}
