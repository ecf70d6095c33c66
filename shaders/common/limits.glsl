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
// 192: rank 184, the most under 4 MB at unorm8 (docs/techniques/vdm_compression.md), fits.
const int MAX_VDM_GROUPS = 48;
// Node reads of maxmip's walk down its max pyramid (techniques/maxmip.glsl): each read moves the
// ray into the next node or changes the level, about two per cell the ray crosses where it runs
// close above the field, so 1024 covers a run of some 500 texels (a 512² material at depth 0.05
// seen from 5° runs 290 texels).
const int MAX_MAXMIP_STEPS = 1024;
// The highest level maxmip's walk starts at (nodes of 8 x 8 cells). Mean reads per pixel on
// four 512² materials at depth 0.05 from 30°, 15° and 5° (docs/techniques/maxmip.md): starting
// at the ray's run (up to level 9) costs 2 to 7 reads more than this; starting at level 0, up to
// 4 more on every material but grates, where no level above 1 is ever passed over.
const int MAXMIP_START_LEVEL = 3;
// The most steps of cone's trace (techniques/cone.glsl), each of one or two reads: a cone that
// jumps the ray out of its cell, or a cell's corners (after its cone, or walking) whose patch
// the ray meets or passes, on to the next cell. Every step leaves its cell, so 1024 steps cover
// a run of at least 1024 cells (a 512² material at depth 0.05 seen from 5° runs 290).
const int MAX_CONE_STEPS = 1024;
// The most halvings of relaxed-cone's jump that holds the crossing (techniques/relaxed_cone.glsl),
// one read each: each halves the jump until it is at most a cell long, and a jump is at most the
// ray's whole run, so 24 serve runs of up to 2^24 cells.
const int MAX_RELAXED_HALVINGS = 24;
// How far (in heights: fractions of the shell's depth) the light ray of maxmip's shadow test must
// dip below the field to count: it starts on the surface, where float rounding of its position
// (about 3e-5 of a texel on a 512² material, times slopes of up to a height per texel) puts it a
// little above or below.
const float MAXMIP_SHADOW_EPSILON = 1e-4f;
