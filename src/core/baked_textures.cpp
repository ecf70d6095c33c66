#include "core/baked_textures.hpp"

#include <variant>

namespace parallax {
namespace {

std::uint64_t bytes_per_texel(TexelStorage storage) {
    switch (storage) {
        case TexelStorage::rgba32f:
            return 16;
        case TexelStorage::rgba16f:
            return 8;
        case TexelStorage::r8_unorm:
            return 1;
    }
    return 16;
}

struct SlotBytes {
    std::uint64_t operator()(const Texture2D* t) const {
        std::uint64_t texels = 0;
        for (const TextureLevel& level : t->levels) {
            texels += std::uint64_t(level.width) * std::uint64_t(level.height);
        }
        return texels * bytes_per_texel(t->storage);
    }
    std::uint64_t operator()(const Texture2DArray* t) const {
        return std::uint64_t(t->width) * std::uint64_t(t->height) * std::uint64_t(t->layers) *
               bytes_per_texel(t->storage);
    }
    std::uint64_t operator()(const Texture3D* t) const {
        return std::uint64_t(t->width) * std::uint64_t(t->height) * std::uint64_t(t->depth) *
               bytes_per_texel(t->storage);
    }
};

}  // namespace

std::uint64_t gpu_bytes(const BakedTextures& data) {
    std::uint64_t bytes = 0;
    for (const BakedSlot& slot : data.slots()) {
        bytes += std::visit(SlotBytes{}, slot.texture);
    }
    return bytes;
}

shader::BakedData baked_samplers(const BakedDataSet& baked) {
    shader::BakedData data{};
    for (const std::shared_ptr<const BakedTextures>& kind : baked) {
        if (kind) {
            kind->attach(data);
        }
    }
    return data;
}

}  // namespace parallax
