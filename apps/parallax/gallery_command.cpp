// `parallax gallery`: the same scene rendered with every technique (or a chosen few), one
// PNG + EXR + sidecar each, and an index.html that shows them side by side with their cost.
// The README's main job runs it on the built-in default material.
#include <cstdio>
#include <memory>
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

std::string gallery_html(const Scene& scene, const std::vector<GalleryEntry>& entries) {
    const SceneDescription& d = scene.description;
    std::ostringstream h;
    h << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      << "<title>parallax gallery: " << html_escape(scene.material.name) << " on "
      << html_escape(scene.mesh.name) << "</title>\n<style>\n"
      << "body{font-family:system-ui,sans-serif;background:#16181d;color:#e6e6e6;margin:2em}\n"
      << ".grid{display:grid;grid-template-columns:repeat(auto-fill,minmax(420px,1fr));gap:1.2em}\n"
      << "figure{margin:0;background:#21242b;padding:.6em;border-radius:6px}\n"
      << "img{width:100%;display:block;image-rendering:auto}\n"
      << "figcaption{font-size:.9em;margin-top:.4em}\n.cost{color:#9ab}\n"
      << "</style></head><body>\n<h1>parallax gallery</h1>\n<p>" << html_escape(scene.material.name)
      << " on " << html_escape(scene.mesh.name) << ", " << d.width << "&times;" << d.height
      << ", camera yaw " << d.camera.yaw_deg << "&deg; pitch " << d.camera.pitch_deg
      << "&deg; distance " << d.camera.distance << ", depth scale " << d.depth_scale
      << " uv, layers " << d.min_layers << "&ndash;" << d.max_layers << ", height LOD "
      << height_lod_info(d.height_lod).name
      << ". Every image comes with an AOV EXR and a JSON sidecar of the same name.</p>\n"
      << "<p>All in one picture: <a href=\"gallery.png\">gallery.png</a>.</p>\n"
      << "<div class=\"grid\">\n";
    for (const GalleryEntry& e : entries) {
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
    h << "</div>\n</body></html>\n";
    return h.str();
}

// Every file the gallery writes, relative to --out-dir, to check them before rendering.
std::vector<std::string> gallery_files(const std::vector<const TechniqueInfo*>& techniques) {
    std::vector<std::string> files = {"index.html", "gallery.png"};
    for (const TechniqueInfo* t : techniques) {
        for (const char* extension : {".png", ".exr", ".json"}) {
            files.push_back(std::string(t->name) + extension);
        }
    }
    return files;
}

}  // namespace

Action add_gallery_command(CLI::App& app) {
    auto flags = std::make_shared<GalleryFlags>();
    CLI::App* gallery = app.add_subcommand(
        "gallery",
        "Render one scene with every technique into a folder, with an index.html "
        "that shows them side by side");
    flags->scene.add_to(*gallery, false);
    gallery
        ->add_option(
            "--out-dir", flags->out_dir,
            "Folder to write into (created if missing); only files an earlier gallery wrote there "
            "are replaced or removed")
        ->capture_default_str();
    gallery
        ->add_option("--techniques", flags->techniques,
                     "Techniques to render, each once (default: all)")
        ->delimiter(',');
    add_backend_flag(*gallery, flags->backend);
    return [flags] {
        std::vector<Technique> ids = parse_techniques(flags->techniques, "--techniques");
        if (ids.empty()) {
            for (const TechniqueInfo& t : all_techniques())
                ids.push_back(t.id);
        }
        const SceneDescription description = flags->scene.describe(ids);
        std::vector<const TechniqueInfo*> chosen;
        for (const Technique id : ids) {
            chosen.push_back(&technique_info(id));
        }
        // Checked before any rendering: the folder, every file name in it, the inputs.
        OutputFolder folder(flags->out_dir, "gallery", "--out-dir",
                            flags->scene.inputs(description));
        const std::vector<std::string> files = gallery_files(chosen);
        for (const std::string& file : files) {
            folder.check_free(file);
        }

        Scene scene = build_scene(description);
        FrameRenderer renderer(parse_backend(flags->backend), {}, flags->scene.bake_settings());
        std::vector<GalleryEntry> entries;
        for (std::size_t i = 0; i < chosen.size(); ++i) {
            const TechniqueInfo& t = *chosen[i];
            std::fprintf(stderr, "\r[%zu/%zu] %-20s", i + 1, chosen.size(), t.name);
            std::fflush(stderr);
            scene.description = with_technique(description, t.id);
            const std::string stem = t.name;
            renderer.attach_baked_data(scene);
            const Frame frame = renderer.render(scene);
            const FrameOutputs names{stem + ".png", stem + ".exr", stem + ".json"};
            folder.write(names.color, [&](const auto& path) { save_frame_color(path, frame); });
            folder.write(names.aov, [&](const auto& path) { save_frame_aovs(path, frame); });
            folder.write(names.sidecar,
                         [&](const auto& path) { save_frame_sidecar(path, scene, frame, names); });
            entries.push_back({&t, stem + ".png", frame.stats, color_for_display(frame)});
        }
        std::fprintf(stderr, "\r%-40s\r", "");
        std::vector<ContactSheetTile> tiles;
        for (const GalleryEntry& e : entries) {
            char caption[96];
            std::snprintf(caption, sizeof caption, "%s  %.1f fetches/px", e.technique->name,
                          e.stats.mean_fetches);
            tiles.push_back({&e.display, caption});
        }
        folder.write("gallery.png", [&](const auto& path) {
            save_png(path, contact_sheet(tiles, std::min<int>(4, int(tiles.size()))), 8);
        });
        folder.write("index.html", [&](const auto& path) {
            write_text_atomically(path, gallery_html(scene, entries));
        });
        folder.commit();
        for (const GalleryEntry& e : entries) {
            std::printf("%-18s %7.1f fetches/pixel  %6.0f ms\n", e.technique->name,
                        e.stats.mean_fetches, e.stats.wall_seconds * 1000.0);
        }
        const std::filesystem::path out(flags->out_dir);
        std::printf("wrote %s and %s\n", (out / "index.html").string().c_str(),
                    (out / "gallery.png").string().c_str());
    };
}

}  // namespace parallax::cli
