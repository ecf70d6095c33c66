// Shared constants: every loop in shared code is bounded by one of these, and the CPU, the
// GPU and the CLI's parameter checks all read them from here.

// Layer counts of the linear searches (steep, pom): requests are clamped to [1, MAX_LAYERS].
const int MAX_LAYERS = 256;
// Refinement steps of relief's binary search and secant's iterations on the linear search's
// last segment: requests are clamped to [0, MAX_REFINEMENT_STEPS]. Relief's bracket shrinks by
// 2^-N: 16 steps leave 1.5e-5 of a layer, finer than the float rounding of the march's uv.
const int MAX_REFINEMENT_STEPS = 16;
// Tangent-plane iterations of parallax-slope: requests are clamped to [1, MAX_SLOPE_ITERATIONS].
const int MAX_SLOPE_ITERATIONS = 32;
// The smallest cosine between the view vector and the normal that techniques divide by: at
// 0.06 degrees above the surface; below it (grazing, or a back-facing interpolated normal) the
// view vector is bent up to this, so no offset is infinite.
const float MIN_VIEW_COSINE = 0.001f;
// A point light closer than this (world units) is treated as this far, so a surface point at
// the light's position still gets finite radiance and a direction (+y there).
const float MIN_LIGHT_DISTANCE = 0.0001f;
// Factor layers of the VDM table (4 components each): the rank is at most 4 * MAX_VDM_GROUPS.
const int MAX_VDM_GROUPS = 32;
