// `parallax mesh export`: a mesh (a built-in shape, several placed ones, or a file) as a
// Wavefront OBJ (core/mesh_export.hpp), written atomically; the output may not be one of the
// inputs.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/mesh_export.hpp"
#include "core/mesh_parts.hpp"
#include "core/protected_inputs.hpp"

namespace parallax::cli {
namespace {

struct MeshExportFlags {
    std::string mesh = "sphere";
    int segments = 64;
    std::string out;
};

}  // namespace

Action add_mesh_command(CLI::App& app) {
    CLI::App* mesh = app.add_subcommand("mesh", "Work with meshes: export");
    mesh->require_subcommand(1);
    CLI::App* exporter = mesh->add_subcommand(
        "export",
        "Write a mesh as a Wavefront OBJ (positions, uvs, normals) for other tools and "
        "for --mesh FILE");
    auto flags = std::make_shared<MeshExportFlags>();
    exporter->add_option("--mesh", flags->mesh, "Mesh: " + mesh_name_grammar())
        ->capture_default_str();
    exporter->add_option("--segments", flags->segments, "Tessellation of the built-in shapes")
        ->capture_default_str();
    exporter->add_option("--out", flags->out, "Output .obj file")->required();
    return [flags] {
        std::vector<MeshPart> parts;
        try {
            parts = parse_mesh_parts(flags->mesh);
        } catch (const Error& e) {
            throw Error(std::string("--mesh: ") + e.what());
        }
        ProtectedInputs inputs;
        for (const MeshPart& part : parts) {
            inputs.add(part.shape);  // a file among them must not be overwritten
        }
        check_output_path(flags->out, ".obj", "--out", inputs);
        const Mesh m = make_mesh(flags->mesh, {.segments = flags->segments});  // checks --segments
        write_text_atomically(flags->out, mesh_to_obj(m));
        std::printf("%s: %zu vertices, %zu triangles -> %s\n", flags->mesh.c_str(),
                    m.vertices.size(), m.triangles.size(), flags->out.c_str());
    };
}

}  // namespace parallax::cli
