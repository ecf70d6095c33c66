#include "core/frame_io.hpp"

#include <cmath>

#include "core/atomic_file.hpp"
#include "core/color.hpp"
#include "core/error.hpp"
#include "core/image_io.hpp"

namespace parallax {

using nlohmann::json;

namespace {

json matrix_json(const glm::mat4& m) {
    json rows = json::array();  // row-major: rows[i][j] = m[j][i] (glm is column-major)
    for (int i = 0; i < 4; ++i) {
        rows.push_back({m[0][i], m[1][i], m[2][i], m[3][i]});
    }
    return rows;
}

json matrix_json(const glm::mat3& m) {
    json rows = json::array();
    for (int i = 0; i < 3; ++i) {
        rows.push_back({m[0][i], m[1][i], m[2][i]});
    }
    return rows;
}

// The path of the first number in `j` that is not finite ("camera.view_matrix[0][1]"), or "".
// nlohmann writes NaN and inf as `null`, which no reader takes for a number.
std::string non_finite_number(const json& j, const std::string& path) {
    if (j.is_number_float() && !std::isfinite(j.get<double>())) {
        return path.empty() ? "(top level)" : path;
    }
    if (j.is_object()) {
        for (const auto& [key, value] : j.items()) {
            const std::string found =
                non_finite_number(value, path.empty() ? key : path + "." + key);
            if (!found.empty()) {
                return found;
            }
        }
    } else if (j.is_array()) {
        for (std::size_t i = 0; i < j.size(); ++i) {
            const std::string found = non_finite_number(j[i], path + "[" + std::to_string(i) + "]");
            if (!found.empty()) {
                return found;
            }
        }
    }
    return "";
}

}  // namespace

json frame_sidecar(const Scene& scene, const Frame& frame, const FrameOutputs& outputs) {
    const TechniqueInfo& technique = technique_info(scene.description.technique);
    const glm::vec3 eye = scene.description.camera.eye();
    json technique_json = {
        {"name", technique.name}, {"paper", technique.paper}, {"data", technique.data}};
    // Which baked tables: enough to find or re-bake them (their cache keys are made of these).
    const DataKinds kinds = scene_data_kinds(scene.description);
    for (const DataKindInfo& kind : all_data_kinds()) {
        const auto& data = scene.baked[std::size_t(kind.id)];
        if ((kinds & data_kind_bit(kind.id)) != 0 && data) {
            technique_json[kind.sidecar_key] = data->describe();
        }
    }
    return {
        {"parallax_version", PARALLAX_VERSION},
        {"scene", scene_to_json(scene.description)},
        {"image", {{"width", frame.width}, {"height", frame.height}, {"color_space", "sRGB"}}},
        {"camera",
         {{"view_matrix", matrix_json(frame.view)},
          {"projection_matrix", matrix_json(frame.projection)},
          {"eye", {eye.x, eye.y, eye.z}},
          {"pixel_centres", "pixel (i, j), row 0 at the top, is sampled at (i + 0.5, j + 0.5)"}}},
        {"mesh",
         {{"name", scene.mesh.name},
          {"vertices", scene.mesh.vertices.size()},
          {"triangles", scene.mesh.triangles.size()},
          {"model_matrix", matrix_json(scene.mesh.model)},
          {"uv_transform", matrix_json(scene.uv_transform)}}},
        {"material",
         {{"name", scene.material.name},
          {"width", scene.material.rgba.width},
          {"height", scene.material.rgba.height},
          {"hash", scene.material.hash}}},
        {"technique", technique_json},
        {"stats",
         {{"covered_pixels", frame.stats.covered_pixels},
          {"mean_fetches_per_pixel", frame.stats.mean_fetches},
          {"max_fetches_per_pixel", frame.stats.max_fetches},
          {"mean_shading_fetches_per_pixel", frame.stats.mean_shading_fetches},
          {"wall_seconds", frame.stats.wall_seconds},
          {"gpu_seconds", frame.stats.gpu_seconds}}},
        {"outputs",
         {{"color", outputs.color.filename().string()},
          {"aov", outputs.aov.empty() ? "" : outputs.aov.filename().string()},
          {"aov_channels", {"u", "v", "depth", "mask", "fetches", "shadow", "part"}}}},
    };
}

ImageF color_for_display(const Frame& frame) {
    ImageF out = frame.color;
    for (float& x : out.samples) {
        x = linear_to_srgb(x);
    }
    return out;
}

void save_frame_color(const std::filesystem::path& path, const Frame& frame) {
    save_png(path, color_for_display(frame), 8);
}

void save_frame_aovs(const std::filesystem::path& path, const Frame& frame) {
    save_exr(path, frame.width, frame.height,
             {{"u", frame.u},
              {"v", frame.v},
              {"depth", frame.depth},
              {"mask", frame.mask},
              {"fetches", frame.fetches},
              {"shadow", frame.shadow},
              {"part", frame.part}});
}

void save_frame_sidecar(const std::filesystem::path& path, const Scene& scene, const Frame& frame,
                        const FrameOutputs& names) {
    const json sidecar = frame_sidecar(scene, frame, names);
    // validate() keeps scenes finite; this is the last guard that a sidecar can be read back.
    if (const std::string key = non_finite_number(sidecar, ""); !key.empty()) {
        throw Error("cannot write sidecar '" + names.sidecar.string() + "': '" + key +
                    "' is not a finite number (the scene is outside what parallax renders)");
    }
    write_text_atomically(path, sidecar.dump(2) + "\n");
}

FrameOutputs stage_frame(StagedFiles& staged, const FrameOutputs& outputs) {
    FrameOutputs temporaries;
    temporaries.color = staged.add(outputs.color, "--out");
    if (!outputs.aov.empty()) {
        temporaries.aov = staged.add(outputs.aov, "--aov");
    }
    if (!outputs.sidecar.empty()) {
        temporaries.sidecar = staged.add(outputs.sidecar, "--out (sidecar)");
    }
    return temporaries;
}

void write_staged_frame(StagedFiles& staged, const FrameOutputs& temporaries, const Scene& scene,
                        const Frame& frame, const FrameOutputs& names) {
    staged.write(temporaries.color, [&](const auto& path) { save_frame_color(path, frame); });
    if (!temporaries.aov.empty()) {
        staged.write(temporaries.aov, [&](const auto& path) { save_frame_aovs(path, frame); });
    }
    if (!temporaries.sidecar.empty()) {
        staged.write(temporaries.sidecar,
                     [&](const auto& path) { save_frame_sidecar(path, scene, frame, names); });
    }
}

}  // namespace parallax
