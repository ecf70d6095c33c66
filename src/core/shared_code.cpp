// Compiles every function of the shared GLSL/C++ subset as C++, in the order of
// shaders/shared.list. GLSL has no way to mark a parameter unused, so that warning is off here.
#include "core/shared_code.hpp"

#include <string>

#include "core/error.hpp"

#pragma GCC diagnostic ignored "-Wunused-parameter"

namespace parallax::shader {

#include "shared_functions.inc"

TraceResult trace(Technique t, sampler2D material, vec2 uv, vec3 view_ts, TechniqueParams p,
                  const TechniqueExtras& extras) {
    switch (t) {
        case Technique::none:
            return trace_none(material, uv, view_ts, p);
        case Technique::bump:
            return trace_bump(material, uv, view_ts, p);
        case Technique::parallax:
            return trace_parallax(material, uv, view_ts, p);
        case Technique::parallax_limited:
            return trace_parallax_limited(material, uv, view_ts, p);
        case Technique::parallax_slope:
            return trace_parallax_slope(material, uv, view_ts, p);
        case Technique::steep:
            return trace_steep(material, uv, view_ts, p);
        case Technique::pom:
            return trace_pom(material, uv, view_ts, p);
        case Technique::vdm:
            if (extras.vdm == nullptr) {
                throw Error("technique 'vdm' needs its table (parallax bake vdm)");
            }
            return trace_vdm(extras.vdm->weights, extras.vdm->functions, extras.vdm->silhouette, uv,
                             view_ts, extras.shape_ts, p, extras.vdm->params);
        case Technique::truth:
            break;
    }
    throw Error(std::string("technique '") + technique_info(t).name +
                "' has no shared shader code (truth is ray traced: see src/truth/)");
}

}  // namespace parallax::shader
