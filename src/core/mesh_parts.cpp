#include "core/mesh_parts.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/mesh.hpp"
#include "core/mesh_import.hpp"
#include "core/parse.hpp"

namespace parallax {
namespace {

std::vector<std::string_view> split(std::string_view text, char separator) {
    std::vector<std::string_view> pieces;
    for (std::size_t start = 0;;) {
        const std::size_t end = text.find(separator, start);
        pieces.push_back(text.substr(start, end == std::string_view::npos ? end : end - start));
        if (end == std::string_view::npos) {
            return pieces;
        }
        start = end + 1;
    }
}

MeshPart parse_part(std::string_view text, const std::string& where) {
    MeshPart part;
    const std::size_t at = text.find('@');
    part.shape = std::string(text.substr(0, at));
    const std::vector<std::string> shapes = mesh_names();
    if (is_mesh_file(part.shape)) {
        if (!std::filesystem::is_regular_file(part.shape)) {
            throw Error(fmt::format("{}: no such mesh file '{}'", where, part.shape));
        }
    } else if (std::find(shapes.begin(), shapes.end(), part.shape) == shapes.end()) {
        throw Error(fmt::format("{}: unknown shape '{}' (expected {})", where, part.shape,
                                mesh_name_grammar()));
    }
    if (at == std::string_view::npos) {
        return part;
    }
    // parse.hpp's strict floats, colon-separated here.
    std::string placement(text.substr(at + 1));
    const bool commas = placement.find(',') != std::string::npos;
    std::replace(placement.begin(), placement.end(), ':', ',');
    const std::optional<std::vector<float>> numbers = try_parse_floats(placement);
    if (commas || !numbers || (numbers->size() != 3 && numbers->size() != 4)) {
        throw Error(
            fmt::format("{}: '{}' places '{}' with '{}'; expected X:Y:Z or X:Y:Z:SCALE, "
                        "finite numbers",
                        where, text, part.shape, text.substr(at + 1)));
    }
    const std::vector<float>& n = *numbers;
    part.offset = glm::vec3(n[0], n[1], n[2]);
    part.scale = n.size() == 4 ? n[3] : 1.0f;
    if (std::fabs(part.offset.x) > kMaxPartOffset || std::fabs(part.offset.y) > kMaxPartOffset ||
        std::fabs(part.offset.z) > kMaxPartOffset) {
        throw Error(fmt::format("{}: '{}' moves '{}' beyond {:g} world units", where, text,
                                part.shape, kMaxPartOffset));
    }
    if (!(part.scale >= kMinPartScale && part.scale <= kMaxPartScale)) {
        throw Error(fmt::format("{}: '{}' scales '{}' by {:g}; expected a scale in [{:g}, {:g}]",
                                where, text, part.shape, part.scale, kMinPartScale, kMaxPartScale));
    }
    return part;
}

}  // namespace

std::string mesh_name_grammar() {
    std::string shapes;
    for (const std::string& n : mesh_names()) {
        shapes += (shapes.empty() ? "" : ", ") + n;
    }
    return "one of: " + shapes +
           "; or a mesh file (.obj, .gltf, .glb); or several joined by '+', each optionally "
           "placed with @X:Y:Z or @X:Y:Z:SCALE, e.g. plane+sphere@0:0:0:0.5";
}

std::vector<MeshPart> parse_mesh_parts(std::string_view name) {
    const std::string where = fmt::format("mesh '{}'", name);
    const std::vector<std::string_view> texts = split(name, '+');
    if (int(texts.size()) > kMaxMeshParts) {
        throw Error(fmt::format("{}: {} shapes; at most {}", where, texts.size(), kMaxMeshParts));
    }
    std::vector<MeshPart> parts;
    for (const std::string_view text : texts) {
        parts.push_back(parse_part(text, where));
    }
    return parts;
}

}  // namespace parallax
