#include "cpu/frame_io.hpp"

#include <fstream>

#include "bake/vdm_textures.hpp"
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

}  // namespace

json frame_sidecar(const Scene& scene, const Frame& frame, const FrameOutputs& outputs) {
    const TechniqueInfo& technique = technique_info(scene.description.technique);
    const glm::vec3 eye = scene.description.camera.eye();
    json technique_json = {
        {"name", technique.name}, {"paper", technique.paper}, {"data", technique.data}};
    if (scene.description.technique == Technique::vdm && scene.vdm) {
        // Which table: enough to find or re-bake it (the cache key is made of these).
        const VdmLayout& l = scene.vdm->layout;
        technique_json["vdm_table"] = {
            {"size", l.size},
            {"polar_count", l.polar_count},
            {"azimuth_count", l.azimuth_count},
            {"curvature_count", l.curvature_count},
            {"max_polar_degrees", l.max_polar * 180.0 / 3.14159265358979},
            {"max_curvature", l.max_curvature},
            {"depth_scale", l.depth_scale},
            {"rank", scene.vdm->rank},
            {"silhouette_rank", scene.vdm->silhouette_rank},
            {"material_hash", scene.vdm->material_hash}};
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
          {"aov_channels", {"u", "v", "depth", "mask", "fetches", "shadow"}}}},
    };
}

ImageF color_for_display(const Frame& frame) {
    ImageF out = frame.color;
    for (float& x : out.samples) {
        x = linear_to_srgb(x);
    }
    return out;
}

void write_frame(const Scene& scene, const Frame& frame, const FrameOutputs& outputs) {
    // Each file appears whole or not at all; should a later one fail, the earlier ones of this
    // frame are removed again, so a failed write never leaves a partial set either.
    std::vector<std::filesystem::path> written;
    try {
        save_png(outputs.color, color_for_display(frame), 8);
        written.push_back(outputs.color);
        if (!outputs.aov.empty()) {
            save_exr(outputs.aov, frame.width, frame.height,
                     {{"u", frame.u},
                      {"v", frame.v},
                      {"depth", frame.depth},
                      {"mask", frame.mask},
                      {"fetches", frame.fetches},
                      {"shadow", frame.shadow}});
            written.push_back(outputs.aov);
        }
        if (!outputs.sidecar.empty()) {
            const std::string text = frame_sidecar(scene, frame, outputs).dump(2) + "\n";
            write_file_atomically(outputs.sidecar, [&](const std::filesystem::path& temporary) {
                std::ofstream out(temporary);
                out << text;
                if (!out) {
                    throw Error("cannot write sidecar '" + outputs.sidecar.string() + "'");
                }
            });
        }
    } catch (...) {
        for (const std::filesystem::path& path : written) {
            std::error_code ignored;
            std::filesystem::remove(path, ignored);
        }
        throw;
    }
}

}  // namespace parallax
