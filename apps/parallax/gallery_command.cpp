// `parallax gallery`: the same scene rendered with every technique (or a chosen few), on each
// --material given in turn, one PNG + EXR + sidecar each, and an index.html that shows them side
// by side with their cost.
// The README's main job runs it on the built-in default material.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/contact_sheet.hpp"
#include "core/error.hpp"
#include "core/frame_io.hpp"
#include "core/html.hpp"
#include "core/image_io.hpp"
#include "core/output_folder.hpp"
#include "render_flags.hpp"

namespace parallax::cli {

namespace {

struct GalleryFlags {
    SceneFlags scene;
    std::string out_dir = "out";
    std::vector<std::string> techniques;
    std::string backend = "cpu";
};

struct GalleryEntry {
    const TechniqueInfo* technique;
    std::string image;
    FrameStats stats;
    ImageF display;  // the PNG's pixels, for the contact sheet
};

// One material's renders (gallery renders each --material in turn).
struct GallerySection {
    std::string material;
    std::vector<GalleryEntry> entries;
};

std::string gallery_html(const Scene& scene, const std::vector<GallerySection>& sections) {
    const SceneDescription& d = scene.description;
    std::string materials;
    for (const GallerySection& section : sections) {
        materials += (materials.empty() ? "" : ", ") + section.material;
    }
    std::ostringstream h;
    h << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      << "<title>parallax gallery: " << html_escape(materials) << " on "
      << html_escape(scene.mesh.name) << "</title>\n<style>\n"
      << "body{font-family:system-ui,sans-serif;background:#16181d;color:#e6e6e6;margin:2em}\n"
      << ".grid{display:grid;grid-template-columns:repeat(auto-fill,minmax(420px,1fr));gap:1.2em}\n"
      << "figure{margin:0;background:#21242b;padding:.6em;border-radius:6px}\n"
      << "img{width:100%;display:block;image-rendering:auto}\n"
      << "figcaption{font-size:.9em;margin-top:.4em}\n.cost{color:#9ab}\n"
      << "</style></head><body>\n<h1>parallax gallery</h1>\n<p>" << html_escape(materials) << " on "
      << html_escape(scene.mesh.name) << ", " << d.width << "&times;" << d.height << ", camera yaw "
      << d.camera.yaw_deg << "&deg; pitch " << d.camera.pitch_deg << "&deg; distance "
      << d.camera.distance << ", depth scale " << d.depth_scale << " uv, layers " << d.min_layers
      << "&ndash;" << d.max_layers << ", height LOD " << height_lod_info(d.height_lod).name
      << ". Every image comes with an AOV EXR and a JSON sidecar of the same name.</p>\n"
      << "<p>All in one picture: <a href=\"gallery.png\">gallery.png</a>.</p>\n";
    for (const GallerySection& section : sections) {
        if (sections.size() > 1) {
            h << "<h2>" << html_escape(section.material) << "</h2>\n";
        }
        h << "<div class=\"grid\">\n";
        for (const GalleryEntry& e : section.entries) {
            char cost[160];
            std::snprintf(cost, sizeof cost,
                          "%.1f fetches/pixel (max %d) + %.0f for shading, %.0f ms on the CPU",
                          e.stats.mean_fetches, e.stats.max_fetches, e.stats.mean_shading_fetches,
                          e.stats.wall_seconds * 1000.0);
            h << "<figure><img src=\"" << html_escape(e.image) << "\" alt=\""
              << html_escape(e.technique->name) << "\"><figcaption><b>"
              << html_escape(e.technique->name) << "</b> &mdash; "
              << html_escape(e.technique->description) << " <i>(" << html_escape(e.technique->paper)
              << ")</i><br><span class=\"cost\">" << cost << "</span></figcaption></figure>\n";
        }
        h << "</div>\n";
    }
    h << "</body></html>\n";
    return h.str();
}

// The file stem of one render: the technique's name, after the material's when there are
// several ("cobbles-pom").
std::string render_stem(const std::string& material, const TechniqueInfo& t, bool several) {
    return several ? material + "-" + t.name : std::string(t.name);
}

// Every file the gallery writes, relative to --out-dir, to check them before rendering.
std::vector<std::string> gallery_files(const std::vector<std::string>& materials,
                                       const std::vector<const TechniqueInfo*>& techniques) {
    std::vector<std::string> files = {"index.html", "gallery.png"};
    for (const std::string& material : materials) {
        for (const TechniqueInfo* t : techniques) {
            for (const char* extension : {".png", ".exr", ".json"}) {
                files.push_back(render_stem(material, *t, materials.size() > 1) + extension);
            }
        }
    }
    return files;
}

}  // namespace

Action add_gallery_command(CLI::App& app) {
    auto flags = std::make_shared<GalleryFlags>();
    flags->scene.several_materials = true;
    CLI::App* gallery = app.add_subcommand(
        "gallery",
        "Render one scene with every technique (on each --material given) into a folder, with an "
        "index.html that shows them side by side");
    flags->scene.add_to(*gallery, false);
    gallery
        ->add_option(
            "--out-dir", flags->out_dir,
            "Folder to write into (created if missing); only files an earlier gallery wrote there "
            "are replaced or removed")
        ->capture_default_str();
    gallery
        ->add_option("--techniques", flags->techniques,
                     "Techniques to render, comma-separated, each once (default: all)")
        ->delimiter(',')
        ->allow_extra_args(false);  // `a,b` as compare's lists, not `a b`
    add_backend_flag(*gallery, flags->backend);
    return [flags] {
        std::vector<Technique> ids = parse_techniques(flags->techniques, "--techniques");
        if (ids.empty()) {
            for (const TechniqueInfo& t : all_techniques())
                ids.push_back(t.id);
        }
        std::vector<SceneDescription> descriptions;
        std::vector<std::string> materials;
        ProtectedInputs inputs;
        for (std::size_t m = 0; m < flags->scene.material_count(); ++m) {
            descriptions.push_back(flags->scene.describe(ids, m));
            const std::string name = material_source_name(descriptions.back().material);
            if (std::find(materials.begin(), materials.end(), name) != materials.end()) {
                throw Error("--material: two materials are named '" + name +
                            "' (a file is named by its stem); expected each once");
            }
            materials.push_back(name);
            inputs.add_all(flags->scene.inputs(descriptions.back()));
        }
        std::vector<const TechniqueInfo*> chosen;
        for (const Technique id : ids) {
            chosen.push_back(&technique_info(id));
        }
        // Checked before any rendering: the folder, every file name in it, the inputs.
        OutputFolder folder(flags->out_dir, "gallery", "--out-dir", inputs);
        for (const std::string& file : gallery_files(materials, chosen)) {
            folder.check_free(file);
        }

        FrameRenderer renderer(parse_backend(flags->backend), {}, flags->scene.bake_settings());
        const bool several = descriptions.size() > 1;
        const std::size_t total = descriptions.size() * chosen.size();
        std::vector<GallerySection> sections;
        std::optional<Scene> scene;
        for (std::size_t m = 0; m < descriptions.size(); ++m) {
            scene = build_scene(descriptions[m]);
            GallerySection section{materials[m], {}};
            for (std::size_t i = 0; i < chosen.size(); ++i) {
                const TechniqueInfo& t = *chosen[i];
                const std::string stem = render_stem(materials[m], t, several);
                std::fprintf(stderr, "\r[%zu/%zu] %-32s", m * chosen.size() + i + 1, total,
                             stem.c_str());
                std::fflush(stderr);
                scene->description = with_technique(descriptions[m], t.id);
                renderer.attach_baked_data(*scene);
                const Frame frame = renderer.render(*scene);
                const FrameOutputs names{stem + ".png", stem + ".exr", stem + ".json"};
                folder.write(names.color, [&](const auto& path) { save_frame_color(path, frame); });
                folder.write(names.aov, [&](const auto& path) { save_frame_aovs(path, frame); });
                folder.write(names.sidecar, [&](const auto& path) {
                    save_frame_sidecar(path, *scene, frame, names);
                });
                section.entries.push_back(
                    {&t, stem + ".png", frame.stats, color_for_display(frame)});
            }
            sections.push_back(std::move(section));
        }
        std::fprintf(stderr, "\r%-52s\r", "");
        std::vector<ContactSheetTile> tiles;
        for (const GallerySection& section : sections) {
            for (const GalleryEntry& e : section.entries) {
                char caption[128];
                std::snprintf(caption, sizeof caption, "%s%s%s  %.1f fetches/px",
                              several ? section.material.c_str() : "", several ? " " : "",
                              e.technique->name, e.stats.mean_fetches);
                tiles.push_back({&e.display, caption});
            }
        }
        folder.write("gallery.png", [&](const auto& path) {
            save_png(path, contact_sheet(tiles, std::min<int>(4, int(tiles.size()))), 8);
        });
        folder.write("index.html", [&](const auto& path) {
            write_text_atomically(path, gallery_html(*scene, sections));
        });
        folder.commit();
        for (const GallerySection& section : sections) {
            for (const GalleryEntry& e : section.entries) {
                std::printf("%-18s %7.1f fetches/pixel  %6.0f ms\n",
                            render_stem(section.material, *e.technique, several).c_str(),
                            e.stats.mean_fetches, e.stats.wall_seconds * 1000.0);
            }
        }
        const std::filesystem::path out(flags->out_dir);
        std::printf("wrote %s and %s\n", (out / "index.html").string().c_str(),
                    (out / "gallery.png").string().c_str());
    };
}

}  // namespace parallax::cli
