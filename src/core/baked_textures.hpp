// Baked data ready to render: one container type for every kind (core/data_kinds.hpp), which
// both renderers bind by slot without knowing the kind. A kind's baker (src/bake/) implements
// BakedTextures; the scene holds one per kind (BakedDataSet).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/data_kinds.hpp"
#include "core/shared_types.hpp"
#include "core/texture.hpp"

namespace parallax {

// One texture of a kind, in the order of its members in the kind's GLSL struct (e.g. VdmTable's
// weights, functions, silhouette): slot i takes texture unit first_texture_unit + i.
struct BakedSlot {
    const char* glsl_name;  // its member, e.g. "weights": the GPU sets u_baked.<kind>.<name>
    std::variant<const Texture2D*, const Texture2DArray*, const Texture3D*> texture;
};

// One non-texture member of a kind's GLSL struct, e.g. "params.polar_count".
struct BakedUniform {
    std::string glsl_name;
    std::variant<int, float> value;
};

// What the data cost to make: the wall time of its bake on the machine that baked it, with that
// machine's hardware threads. seconds < 0: unknown (a table file the user gave, or a cache file
// from before the cache kept the record).
struct BakeCost {
    double seconds = -1.0;
    int threads = 0;
};

class BakedTextures {
  public:
    virtual ~BakedTextures() = default;
    BakeCost cost;  // set by load_or_bake (src/bake/bake_cache.hpp)
    virtual DataKind kind() const = 0;
    // The textures, valid while this object lives.
    virtual std::vector<BakedSlot> slots() const = 0;
    virtual std::vector<BakedUniform> uniforms() const = 0;
    // Points this kind's member of `data` at its textures (the CPU's samplers) and parameters.
    virtual void attach(shader::BakedData& data) const = 0;
    // What identifies the table (enough to find or re-bake it): the frame sidecar records it
    // under the kind's sidecar_key.
    virtual nlohmann::json describe() const = 0;
};

// The scene's baked data, one slot per kind (index: DataKind); empty where not loaded.
using BakedDataSet = std::array<std::shared_ptr<const BakedTextures>, kDataKindCount>;

// The bytes `data`'s textures take on the GPU, as uploaded (TexelStorage: 16, 8 or 1 per texel;
// a mip chain counts every level).
std::uint64_t gpu_bytes(const BakedTextures& data);

// The CPU's samplers over every kind present.
shader::BakedData baked_samplers(const BakedDataSet& baked);

}  // namespace parallax
