// The types shared by all techniques: the inputs every technique reads, the result every
// technique returns, and the inputs of shading. One struct each, so
// the CPU renderer, the GPU glue and the tests pass exactly the same thing.
//
// Texture space (docs/conventions.md): x along +u, y along +v, z along the outward normal, all
// in uv units. The coarse surface is the top of the shell (height D = 1); D = 0 lies
// depth_scale below it. view_ts is the unit vector from the surface point towards the eye.

// How the level of the techniques' height fetches is chosen (docs/conventions.md, "Level of
// detail"; pixel_height_lod in footprint.glsl). src/core/height_lod.cpp's table gives each its
// CLI name and documentation line.
const int HEIGHT_LOD_LEVEL0 = 0;  // always level 0: the field the truth traces
const int HEIGHT_LOD_MINOR = 1;   // the minor axis of the footprint ellipse
const int HEIGHT_LOD_STEP = 2;    // no search step longer than a texel of the level it reads
const int HEIGHT_LOD_MAJOR = 3;   // the footprint's longer axis: shading's level

struct TechniqueParams {
    float depth_scale;      // shell depth, uv units
    float lod;              // shading's mip level: the base pixel's footprint (footprint_lod)
    float height_lod;       // mip level of every height fetch of the technique, set per pixel
    int height_lod_policy;  // HEIGHT_LOD_*: how the renderers choose height_lod
    int min_layers;     // steep, pom, relief, secant: layers when looking straight down
    int max_layers;     // steep, pom, relief, secant: layers at grazing angles
    int refinement_steps;  // relief: binary-search steps; secant: secant iterations
    int iterations;     // parallax-slope: tangent-plane iterations
    int technique;      // the registry's Technique: the CPU's trace_technique dispatches on it
                        // (the GPU compiles one program per technique and never reads it)
    bool layered;       // the technique marches in layer_count layers (its registry row's
                        // height_search), which the `step` height LOD divides the ray by
    vec3 shape_ts;      // set per pixel: the base surface's shape operator (xx, xy, yy) in the
                        // tangent frame, 1/uv units (mesh.hpp); vdm's curvature and the curved
                        // shell read it
    bool soft_shadows;  // under a disk light (LightParams.angular_radius > 0) the shadows are
                        // common/soft_shadow.glsl's: the techniques whose own method is the
                        // light march (steep, pom, relief, secant); the others keep theirs
    bool horizon_shadows;  // the shadow method is `horizon` (common/horizon_shadow.glsl, with
                           // any technique), not the technique's own
    int silhouettes;    // the searches (steep to relaxed-cone, not vdm): 1 marches in a shell
                        // curved with the base (common/curved_shell.glsl), whose ray may miss:
                        // silhouettes
};

struct TraceResult {
    vec2 uv;       // the uv whose texel is seen (unwrapped: may leave [0,1])
    float height;  // height of the seen point, in [0,1]: it lies (1 - height) * depth_scale
                   // below the top. Every technique but parallax-limited puts it on the view
                   // ray (uv = uv0 + (1 - height) * full_depth_offset), so the depth AOV is
                   // the eye distance along the pixel's ray.
    float depth;   // how far along the view ray the seen point lies, as t of full_depth_offset:
                   // 1 - height but in a curved shell (common/curved_shell.glsl); the fragment's
                   // seen point and depth come from it
    int fetches;   // texture fetches spent finding it
    bool hit;      // false: the view ray leaves the shell without meeting the surface (vdm,
                   // and the layered marches in a curved shell): the pixel is outside the
                   // silhouette and is discarded
};

// Blinn-Phong inputs (shading.glsl), all in texture space.
struct ShadingInputs {
    vec3 view_ts;         // unit, towards the eye
    vec3 light_ts;        // unit, towards the light
    vec3 light_radiance;  // linear RGB arriving at the point
    vec3 ambient;         // linear RGB, multiplied by albedo
    float specular;       // Blinn-Phong specular colour (grey)
    float shininess;      // Blinn-Phong exponent
    float depth_scale;    // uv units, for the bump normal
    bool bump;            // false: the coarse normal (technique `none`)
    float light_visibility;  // 1: lit; 0: the seen point is in shadow (ambient only)
    // World length of a u and of a v unit over their geometric mean (src/core/uv_tiling.hpp):
    // (1, 1) unless the tiling differs per axis. view_ts and light_ts are in the tangent frame;
    // the techniques trace in uv space (common/view.glsl, uv_space_direction).
    vec2 uv_aspect;
    // The bump normal comes from the material's normal map (src/core/normal_map.hpp) instead of
    // the heights' gradient.
    bool normal_mapped;
};

// The scene's light in world space (src/core/light.hpp fills it in). LIGHT_DIRECTIONAL: vector
// is the unit direction towards the light; LIGHT_POINT: vector is its position, and radiance
// falls off as 1 / d^2. radiance = colour * intensity, linear RGB.
const int LIGHT_DIRECTIONAL = 0;
const int LIGHT_POINT = 1;
struct LightParams {
    int kind;
    vec3 vector;
    vec3 radiance;
    float angular_radius;  // LIGHT_DIRECTIONAL: the disk's angular radius, radians; 0: a point
                           // direction (hard shadows; common/soft_shadow.glsl)
};
