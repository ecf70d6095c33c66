// The data kind `distance` (src/core/data_kinds.cpp): sphere tracing's distance volume
// (src/bake/distance_bake.hpp bakes it; shaders/techniques/sphere_trace.glsl reads it).
struct DistanceParams {
    int slices;           // voxel layers: slice k holds height k / (slices - 1)
    float depth_scale;    // uv units: the shell depth it was baked for (heights scaled by it)
    float max_distance;   // uv units: a texel value of 1 (code 255) decodes to this
    float sample_margin;  // uv units subtracted from every trilinear sample so that it bounds
                          // the distance from below between voxels too (sphere-trace.md)
};

// One 3D texture (its one texture slot) over (u, v, r): texel (x, y) at the material's texel
// centres, wrapping; r = (height * (slices - 1) + 0.5) / slices, clamped. Red holds the
// distance / max_distance, rounded down to k / 255.
struct DistanceVolume {
    sampler3D distance;
    DistanceParams params;
};
