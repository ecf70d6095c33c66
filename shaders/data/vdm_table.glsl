// The data kind `vdm` (src/core/data_kinds.cpp): a VDM table as the shared code samples it.
// Its sampling and factorization (src/bake/vdm_table.hpp owns the axes, docs/techniques/vdm.md
// the texture layout; shaders/techniques/vdm.glsl reads it).
struct VdmParams {
    int polar_count;        // θ_k = k / (polar_count - 1) * max_polar
    int azimuth_count;      // φ_j = j * 2π / azimuth_count
    int curvature_count;    // c_i = (i - (count/2 - 1)) / (count/2) * max_curvature
    int groups;             // components of t / 4: weight layers [0, groups)
    int silhouette_groups;  // components of the max-polar map / 4: the next weight layers
    float max_polar;        // radians
    float max_curvature;    // 1/uv units
    float shadow_bias;      // depth fraction the light ray's hit may fall short of the point
};

// The three array textures (their texture slots, in this order, are the data kind's) and the
// parameters. GLSL allows samplers as struct members of a uniform and of an `in` parameter,
// not as locals: pass the struct, never copy it into a variable.
struct VdmTable {
    sampler2DArray weights;
    sampler2DArray functions;
    sampler2DArray silhouette;
    VdmParams params;
};
