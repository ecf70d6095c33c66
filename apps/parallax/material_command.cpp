// `parallax material export`: a material as files other tools and engines read, so a user has
// sample texture sets to start from and the README's file examples run as written. Three files
// in --out-dir (written as one set, core/output_folder.hpp):
//   <name>.exr         RGBA float: linear albedo in RGB, the height D in A. `--material
//                      <name>.exr` reads it back bit for bit (the same material hash).
//   <name>-albedo.png  the albedo, 8-bit sRGB (PNG albedo is read as sRGB, core/material.hpp)
//   <name>-height.png  the height D, 16-bit grey (`--height-map`)
//   <name>-normal.png  the heights' own normals at --depth-scale, 16-bit RGB, green along +v
//                      (`--normal-map`; core/normal_map.hpp, height_normals_rgb)
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "commands.hpp"
#include "core/color.hpp"
#include "core/error.hpp"
#include "core/image_io.hpp"
#include "core/normal_map.hpp"
#include "core/output_folder.hpp"
#include "core/scene.hpp"

namespace parallax::cli {
namespace {

struct MaterialExportFlags {
    SceneFlags scene;
    std::string out_dir;
    float depth_scale = SceneDescription{}.depth_scale;
};

ImageF albedo_srgb(const ImageF& rgba) {
    ImageF out(rgba.width, rgba.height, 3);
    for (int y = 0; y < rgba.height; ++y) {
        for (int x = 0; x < rgba.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                out.at(x, y, c) = linear_to_srgb(rgba.at(x, y, c));
            }
        }
    }
    return out;
}

ImageF height_grey(const ImageF& rgba) {
    ImageF out(rgba.width, rgba.height, 1);
    for (int y = 0; y < rgba.height; ++y) {
        for (int x = 0; x < rgba.width; ++x) {
            out.at(x, y) = rgba.at(x, y, 3);
        }
    }
    return out;
}

std::vector<ExrChannel> rgba_channels(const ImageF& rgba) {
    std::vector<ExrChannel> channels{{"R", {}}, {"G", {}}, {"B", {}}, {"A", {}}};
    for (int c = 0; c < 4; ++c) {
        channels[std::size_t(c)].values.reserve(std::size_t(rgba.width) * rgba.height);
    }
    for (int y = 0; y < rgba.height; ++y) {
        for (int x = 0; x < rgba.width; ++x) {
            for (int c = 0; c < 4; ++c) {
                channels[std::size_t(c)].values.push_back(rgba.at(x, y, c));
            }
        }
    }
    return channels;
}

}  // namespace

Action add_material_command(CLI::App& app) {
    CLI::App* material = app.add_subcommand("material", "Work with materials: export");
    material->require_subcommand(1);
    CLI::App* exporter = material->add_subcommand(
        "export",
        "Write a material as files: <name>.exr (linear albedo + height in A, read back exactly), "
        "<name>-albedo.png (8-bit sRGB), <name>-height.png (16-bit) and <name>-normal.png (the "
        "heights' normals, 16-bit), for other tools and for --material FILE --height-map FILE "
        "--normal-map FILE");
    auto flags = std::make_shared<MaterialExportFlags>();
    flags->scene.add_material_to(*exporter);
    exporter->add_option("--out-dir", flags->out_dir, "Output folder (created if missing)")
        ->required();
    exporter
        ->add_option("--depth-scale", flags->depth_scale,
                     "Shell depth in uv units that <name>-normal.png's normals are for, in (0, "
                     "1]")
        ->capture_default_str();
    return [flags] {
        const SceneDescription description = flags->scene.describe();
        OutputFolder folder(flags->out_dir, "material-export", "--out-dir",
                            flags->scene.inputs(description));
        const Scene scene = build_scene(description);
        const Material& m = scene.material;
        const std::string exr = m.name + ".exr";
        const std::string albedo = m.name + "-albedo.png";
        const std::string height = m.name + "-height.png";
        const std::string normal = m.name + "-normal.png";
        if (!(flags->depth_scale > 0.0f && flags->depth_scale <= 1.0f)) {
            throw Error(fmt::format("--depth-scale: expected uv units in (0, 1], got {}",
                                    flags->depth_scale));
        }
        for (const std::string& file : {exr, albedo, height, normal}) {
            folder.check_free(file);
        }
        folder.write(exr, [&](const auto& path) {
            save_exr(path, m.rgba.width, m.rgba.height, rgba_channels(m.rgba));
        });
        folder.write(albedo, [&](const auto& path) { save_png(path, albedo_srgb(m.rgba), 8); });
        folder.write(height, [&](const auto& path) { save_png(path, height_grey(m.rgba), 16); });
        folder.write(normal, [&](const auto& path) {
            save_png(path, height_normals_rgb(m.rgba, flags->depth_scale), 16);
        });
        folder.commit();
        std::printf("%s, %d x %d texels -> %s: %s, %s, %s, %s\n", m.name.c_str(), m.rgba.width,
                    m.rgba.height, flags->out_dir.c_str(), exr.c_str(), albedo.c_str(),
                    height.c_str(), normal.c_str());
    };
}

}  // namespace parallax::cli
