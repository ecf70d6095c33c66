// HLSL and Metal allow no textures inside structs, and the shared code's baked data is a
// uniform struct of structs holding samplers (`uniform BakedData u_baked`,
// shaders/data/baked_data.glsl). This rewrites a SPIR-V module so that every such uniform
// becomes one variable per member path, down to the first member that holds no sampler:
//     u_baked.cone.cones    -> u_baked_cone_cones    (a sampler)
//     u_baked.maxmip.params -> u_baked_maxmip_params (a plain uniform struct)
// A sampler's binding is the struct's plus its index among the struct's samplers in member
// order, so `u_baked`'s samplers keep the data kinds' texture units (src/core/data_kinds.cpp).
// Only the members the shader reads get a variable.
//
// It needs every use of such a uniform to be an access chain from the variable itself, which is
// what SPIRV-Tools' legalization passes leave once they have inlined every function (struct
// parameters gone); any other use is an Error. Types, constants and the rest pass unchanged.
#pragma once

#include <cstdint>
#include <vector>

namespace parallax {

std::vector<std::uint32_t> split_opaque_struct_uniforms(const std::vector<std::uint32_t>& spirv);

}  // namespace parallax
