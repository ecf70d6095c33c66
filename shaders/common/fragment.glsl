// The fragment stage both renderers run, once per covered pixel (DESIGN.md, "Baked data"): the
// two levels of detail, the technique's trace, the silhouette, the seen point and its depth, the
// technique's shadow method, and shading at the seen texel. The CPU renderer calls
// shade_fragment from its pixel loop (src/cpu/cpu_renderer.cpp), the GPU's glue from main
// (shaders/glsl/render.frag); what differs between them is only how the surface point is
// interpolated (the rasterizer's job) and where the result goes. Its input and output types are
// in common/fragment_types.glsl.

// The technique's trace_<name> and its shadow method, by its registry row. A GPU program runs
// one technique: its defines rename these two to that technique's functions (technique_defines
// in src/core/shader_sources.cpp), so the prototypes below re-declare those. C++ defines them
// once, dispatching on p.technique through the registry (src/core/shared_code.cpp).
TraceResult trace_technique(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                            TechniqueParams p);
bool technique_in_shadow(sampler2D material, BakedData baked, TraceResult hit, vec3 light_ts,
                         TechniqueParams p, INOUT(int) fetches);

// The shadow method of a technique that has none in shared code: always lit (validation refuses
// a scene that asks such a technique for shadows).
bool no_self_shadow(sampler2D material, BakedData baked, TraceResult hit, vec3 light_ts,
                    TechniqueParams p, INOUT(int) fetches) {
    return false;
}

vec3 surface_to_tangent(SurfacePoint f, vec3 world_direction) {
    return vec3(dot(world_direction, f.tangent), dot(world_direction, f.bitangent),
                dot(world_direction, f.normal));
}

// frame_params and frame_shading hold the frame's constants (their per-pixel members are set
// here); shadows: run the shadow method (the technique's own, or the horizon map's).
FragmentResult shade_fragment(sampler2D material, sampler2D normal_map, BakedData baked,
                              SurfacePoint f, TechniqueParams frame_params,
                              ShadingInputs frame_shading, LightParams light, bool shadows) {
    // The techniques trace in uv space; shading and the seen point's distance take the tangent
    // frame's directions (they differ only under a tiling that differs per axis).
    vec3 view_frame = surface_to_tangent(f, f.to_eye);
    vec3 view_ts = uv_space_direction(view_frame, frame_shading.uv_aspect);
    // Both levels once per pixel, before the search (docs/conventions.md, "Level of detail").
    TechniqueParams p = frame_params;
    vec2 texture_size = vec2(textureSize(material, 0));
    p.lod = footprint_lod(texture_size, f.duv_dx, f.duv_dy);
    p.shape_ts = f.shape_ts;  // before the height level: a curved shell's steps are longer
    p.height_lod = pixel_height_lod(texture_size, f.duv_dx, f.duv_dy, view_ts, p, p.layered);
    TraceResult hit = trace_technique(material, baked, f.uv, view_ts, p);

    FragmentResult r;
    r.covered = hit.hit;
    r.color = vec3(0.0f);
    r.uv = hit.uv;
    r.depth = 0.0f;
    r.fetches = hit.fetches;
    r.shadow = 0.0f;
    r.shading_fetches = 0;
    if (!hit.hit) {
        return r;
    }

    // The seen point lies depth s below the coarse surface's tangent plane along the view ray (s
    // in world units: uv_scale; depth = 1 - D but in a curved shell), i.e. that over cos(view
    // angle) further from the eye.
    float below = hit.depth * p.depth_scale * f.uv_scale / max(view_frame.z, MIN_VIEW_COSINE);
    vec3 seen = f.position - f.to_eye * below;
    ShadingInputs s = frame_shading;
    s.view_ts = view_frame;
    s.light_ts = surface_to_tangent(f, light_direction(light, seen));
    s.light_radiance = light_radiance(light, seen);
    vec3 light_uv = uv_space_direction(s.light_ts, s.uv_aspect);  // the shadow tests' space
    if (shadows) {
        // The horizon map, hard or soft, for any technique; else a disk light's soft shadows for
        // the techniques whose own method is the light march (the same samples); a point light
        // or direction, and the other techniques, their own hard test of the light's centre.
        if (p.horizon_shadows) {
            r.shadow = horizon_shadow_hidden(baked.horizon, hit, light_uv, light.angular_radius, p,
                                             r.fetches);
        } else if (light.angular_radius > 0.0f && p.soft_shadows) {
            r.shadow =
                soft_shadow_hidden(material, hit, light_uv, light.angular_radius, p, r.fetches);
        } else {
            r.shadow =
                technique_in_shadow(material, baked, hit, light_uv, p, r.fetches) ? 1.0f : 0.0f;
        }
        s.light_visibility = 1.0f - r.shadow;
    }
    r.color = shade_blinn_phong(material, normal_map, hit.uv, p.lod, s, r.shading_fetches);
    r.depth = f.eye_distance + below;
    return r;
}
