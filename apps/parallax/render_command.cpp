// `parallax render`: one frame of one technique, written as PNG + AOV EXR + JSON sidecar.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/frame_io.hpp"
#include "core/staged_files.hpp"
#include "render_flags.hpp"

namespace parallax::cli {

namespace {

struct RenderFlags {
    SceneFlags scene;
    std::string out = "parallax.png";
    std::string aov;
    bool no_aov = false;
    bool quiet = false;
    std::string backend = "cpu";
    float truth_density = TruthOptions{}.vertices_per_texel;
    std::string truth_spp = "1";
};

std::filesystem::path with_extension(const std::string& path, const char* extension) {
    return std::filesystem::path(path).replace_extension(extension);
}

}  // namespace

Action add_render_command(CLI::App& app) {
    auto flags = std::make_shared<RenderFlags>();
    CLI::App* render =
        app.add_subcommand("render",
                           "Render one frame on the CPU: colour PNG, AOV EXR (u, v, depth, mask, "
                           "fetches) and a JSON sidecar that reproduces it");
    flags->scene.add_to(*render, true);
    render->add_option("--out", flags->out, "Colour PNG; the sidecar is written beside it as .json")
        ->capture_default_str();
    CLI::Option* aov =
        render->add_option("--aov", flags->aov, "AOV EXR (default: --out with .exr)");
    // Together they would ask for a file and for none: an error rather than one ignored.
    render->add_flag("--no-aov", flags->no_aov, "Do not write the AOV EXR (not with --aov)")
        ->excludes(aov);
    render->add_flag("--quiet,-q", flags->quiet, "Print nothing on success");
    add_backend_flag(*render, flags->backend);
    render
        ->add_option("--truth-density", flags->truth_density,
                     "truth: micro-mesh vertices per texel along u and v (>= 1)")
        ->capture_default_str();
    add_truth_spp_flag(*render, flags->truth_spp, " (default: 1)");
    return [flags] {
        const SceneDescription description = flags->scene.describe();
        const ProtectedInputs inputs = flags->scene.inputs(description);
        FrameOutputs outputs;
        outputs.color = flags->out;
        check_output_path(flags->out, ".png", "--out", inputs);
        if (!flags->no_aov) {
            outputs.aov = flags->aov.empty() ? with_extension(flags->out, ".exr")
                                             : std::filesystem::path(flags->aov);
            check_output_path(outputs.aov.string(), ".exr", "--aov", inputs);
        }
        outputs.sidecar = with_extension(flags->out, ".json");
        check_output_path(outputs.sidecar.string(), ".json", "--out (sidecar)", inputs);

        if (!(flags->truth_density >= 1.0f && flags->truth_density <= 8.0f)) {
            throw Error("--truth-density: expected a number in [1, 8], got " +
                        std::to_string(flags->truth_density));
        }
        const TruthRenderOptions truth_render{parse_truth_spp(flags->truth_spp)};
        // The three files are one set, staged before the work so that an unwritable folder
        // fails first, and committed together: a failure keeps the previous frame's set whole.
        StagedFiles staged(Replace::existing, inputs);
        const FrameOutputs temporaries = stage_frame(staged, outputs);
        Scene scene = build_scene(description);
        FrameRenderer renderer(parse_backend(flags->backend), TruthOptions{flags->truth_density},
                               flags->scene.bake_settings(), truth_render);
        renderer.attach_baked_data(scene);
        const Frame frame = renderer.render(scene);
        write_staged_frame(staged, temporaries, scene, frame, outputs);
        staged.commit();
        if (!flags->quiet) {
            std::printf("%s: %s on %s, %dx%d, %s, %.1f fetches/pixel (max %d), %.3f s -> %s\n",
                        technique_info(description.technique).name, scene.material.name.c_str(),
                        scene.mesh.name.c_str(), frame.width, frame.height,
                        renderer.describe().c_str(), frame.stats.mean_fetches,
                        frame.stats.max_fetches, frame.stats.wall_seconds,
                        outputs.color.string().c_str());
        }
    };
}

Action add_techniques_command(CLI::App& app) {
    CLI::App* list =
        app.add_subcommand("techniques", "List the techniques: name, paper, data, idea");
    (void)list;
    return [] {
        std::printf("%-18s %-24s %-16s %s\n", "name", "paper", "data", "idea");
        for (const TechniqueInfo& t : all_techniques()) {
            std::printf("%-18s %-24s %-16s %s\n", t.name, t.paper, t.data, t.description);
        }
    };
}

}  // namespace parallax::cli
