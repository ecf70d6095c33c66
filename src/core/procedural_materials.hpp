// The built-in procedural materials (docs/materials.md describes each shape): deterministic,
// seamlessly tileable RGBA materials, so every command works without input files and every
// test and benchmark sees the same data.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/material.hpp"

namespace parallax {

constexpr const char* kDefaultMaterial = "bricks";

// A size x size material. Throws parallax::Error listing the valid names for an unknown name,
// and naming the value for a size below 8.
Material builtin_material(std::string_view name, int size = 512);

// "bricks", "cobbles", "spikes", "grates", in that order.
std::vector<std::string> builtin_material_names();
// Whether `name` is one of builtin_material_names().
bool is_builtin_material(std::string_view name);

}  // namespace parallax
