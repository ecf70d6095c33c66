#include "core/techniques.hpp"

#include <string_view>

#include "core/error.hpp"

namespace parallax {

std::vector<TechniqueInfo> shader_techniques() {
    std::vector<TechniqueInfo> shaders;
    for (const TechniqueInfo& info : all_techniques()) {
        if (info.shared_shader) {
            shaders.push_back(info);
        }
    }
    return shaders;
}

std::vector<TechniqueInfo> material_only_techniques() {
    std::vector<TechniqueInfo> techniques;
    for (const TechniqueInfo& info : all_techniques()) {
        if (info.shared_shader && info.baked_data == 0) {
            techniques.push_back(info);
        }
    }
    return techniques;
}

void set_technique(shader::TechniqueParams& p, Technique t) {
    const TechniqueInfo& info = technique_info(t);
    p.technique = int(t);
    p.layered = info.height_search == HeightSearch::layers;
    p.soft_shadows =
        info.shadow_method != nullptr && std::string_view(info.shadow_method) == "march";
}

const TechniqueInfo& technique_info(Technique t) {
    const std::span<const TechniqueInfo> rows = all_techniques();
    if (int(t) < 0 || std::size_t(t) >= rows.size() || rows[std::size_t(t)].id != t) {
        throw Error("internal error: the technique registry is not in Technique order");
    }
    return rows[std::size_t(t)];
}

std::string technique_names() {
    std::string names;
    for (const TechniqueInfo& info : all_techniques()) {
        names += (names.empty() ? "" : ", ") + std::string(info.name);
    }
    return names;
}

std::string technique_names_reading(DataKind k) {
    std::string names;
    for (const TechniqueInfo& info : all_techniques()) {
        if (info.reads(k)) {
            names += (names.empty() ? "" : ", ") + std::string(info.name);
        }
    }
    return names;
}

Technique technique_from_name(std::string_view name) {
    for (const TechniqueInfo& info : all_techniques()) {
        if (name == info.name) {
            return info.id;
        }
    }
    throw Error("unknown technique '" + std::string(name) +
                "' (expected one of: " + technique_names() + ")");
}

}  // namespace parallax
