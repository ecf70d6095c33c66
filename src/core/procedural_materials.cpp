#include "core/procedural_materials.hpp"

#include "core/error.hpp"
#include "core/procedural_common.hpp"

namespace parallax {
namespace {

struct BuiltinMaterial {
    const char* name;
    ImageF (*generate)(int size);
};

constexpr BuiltinMaterial kBuiltins[] = {
    {"bricks", procedural::generate_bricks},
    {"cobbles", procedural::generate_cobbles},
    {"spikes", procedural::generate_spikes},
    {"grates", procedural::generate_grates},
};

// Keeps every cell of the finest grid (spikes: 8 x 8 cells per tile) at least a texel wide.
constexpr int kMinimumSize = 8;

std::string names_text() {
    std::string text;
    for (const BuiltinMaterial& builtin : kBuiltins) {
        text += (text.empty() ? "" : ", ") + std::string(builtin.name);
    }
    return text;
}

}  // namespace

std::vector<std::string> builtin_material_names() {
    std::vector<std::string> names;
    for (const BuiltinMaterial& builtin : kBuiltins) {
        names.emplace_back(builtin.name);
    }
    return names;
}

bool is_builtin_material(std::string_view name) {
    for (const BuiltinMaterial& builtin : kBuiltins) {
        if (name == builtin.name) {
            return true;
        }
    }
    return false;
}

Material builtin_material(std::string_view name, int size) {
    for (const BuiltinMaterial& builtin : kBuiltins) {
        if (name != builtin.name) {
            continue;
        }
        if (size < kMinimumSize) {
            throw Error("built-in material size " + std::to_string(size) +
                        " is too small (expected at least " + std::to_string(kMinimumSize) + ")");
        }
        Material material;
        material.name = builtin.name;
        material.rgba = builtin.generate(size);
        material.hash = material_hash(material.rgba);
        return material;
    }
    throw Error("unknown built-in material '" + std::string(name) +
                "' (expected one of: " + names_text() + ")");
}

}  // namespace parallax
