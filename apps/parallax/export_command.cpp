// `parallax export`: one technique's shader as a self-contained file in an engine's language
// (src/export/shader_export.hpp; docs/integration.md), written atomically.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/protected_inputs.hpp"
#include "export/shader_export.hpp"

namespace parallax::cli {
namespace {

struct ExportFlags {
    std::string technique = "pom";
    std::string language = "glsl";
    std::string stage = "fragment";
    int pixel_depth_offset = 1;
    std::string out;
};

}  // namespace

Action add_export_command(CLI::App& app) {
    CLI::App* exporter = app.add_subcommand(
        "export",
        "Write one technique's GPU shader as one self-contained file for another engine: GLSL "
        "4.50, or through glslang and SPIRV-Cross GLSL ES 3.00 (WebGL2), HLSL (shader model 5.0) "
        "or Metal (MSL 2.0); docs/integration.md has its interface");
    auto flags = std::make_shared<ExportFlags>();
    exporter->add_option("--technique", flags->technique, "Technique: " + technique_names())
        ->capture_default_str();
    exporter
        ->add_option(
            "--lang", flags->language,
            "glsl (4.50), glsl-es (3.00, WebGL2), hlsl (shader model 5.0) or msl (Metal 2.0)")
        ->capture_default_str();
    exporter
        ->add_option("--stage", flags->stage,
                     "fragment (the technique) or vertex (the varyings it reads)")
        ->capture_default_str();
    exporter
        ->add_option("--pixel-depth-offset", flags->pixel_depth_offset,
                     "1: the fragment stage writes the seen point's depth; 0: it does not, "
                     "keeping early-z")
        ->capture_default_str();
    exporter
        ->add_option("--out", flags->out,
                     "Output file: .glsl (glsl, glsl-es), .hlsl (hlsl) or .metal (msl)")
        ->required();
    return [flags] {
        ShaderExportOptions o;
        const Technique technique = technique_from_name(flags->technique);
        o.language = shader_language_from_name(flags->language, "--lang");
        o.stage = shader_stage_from_name(flags->stage, "--stage");
        o.pixel_depth_offset = switch_value(flags->pixel_depth_offset, "--pixel-depth-offset");
        check_output_path(flags->out, shader_language_extension(o.language), "--out",
                          ProtectedInputs());
        const std::string source = export_shader(technique, o);
        write_text_atomically(flags->out, source);
        std::printf("%s %s shader, %s: %zu lines -> %s\n", technique_info(technique).name,
                    shader_stage_name(o.stage), shader_language_name(o.language),
                    std::size_t(std::count(source.begin(), source.end(), '\n')),
                    flags->out.c_str());
    };
}

}  // namespace parallax::cli
