// Every kind of baked data a technique may read, one member per row of the data-kind table
// (src/core/data_kinds.cpp, which names the member). Every technique takes it, so the fragment
// pipeline (common/fragment.glsl) calls any technique the same way; a technique reads only the
// members of the kinds its registry row lists, and the renderers bind only those. The GPU has one
// `uniform BakedData u_baked` (shaders/glsl/render.frag); the CPU fills one from the scene's
// baked data (BakedTextures::attach).
struct BakedData {
    VdmTable vdm;
    DistanceVolume distance;
    MaxPyramid maxmip;
    ConeMap cone;
    ConeMap relaxed_cone;  // the same layout, relaxed cones (bake/relaxed_cone_map.hpp)
    HorizonMap horizon;    // read by the shadow method `horizon`, with any technique
};
