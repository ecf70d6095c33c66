// The GLSL side of the shared code: every technique, assembled exactly as the GPU path assembles
// it (assemble_shared_glsl) and called from a small fragment shader, must compile with the
// reference compiler glslangValidator, both as GLSL 4.50 core (what an OpenGL driver compiles)
// and to SPIR-V under OpenGL semantics (-G, a full compile through glslang's back end).
// The lists that name the shared files (shaders/shared.list, the embedded files, the files in
// shaders/techniques/ and the registry's glsl_function entries) are checked against each other.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/shader_sources.hpp"
#include "core/technique_parameters.hpp"
#include "core/techniques.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;

const fs::path kShaderDir = fs::path(PARALLAX_SOURCE_DIR) / "shaders";

using testing::ProcessResult;
using testing::run_command;

void write_file(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    ASSERT_TRUE(out.good()) << "cannot write " << path;
}

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// glslangValidator on a fragment shader source: plain GLSL validation, or with -G a compile to
// SPIR-V for OpenGL. Both read `#version 450 core` from the source.
ProcessResult validate(const testing::TempDir& dir, const std::string& name,
                       const std::string& source, bool spirv) {
    const fs::path file = dir / (name + ".frag");
    write_file(file, source);
    std::string command = std::string(GLSLANG_VALIDATOR) + " -S frag ";
    if (spirv) {
        command += "-G -o " + (dir / (name + ".spv")).string() + " ";
    }
    return run_command(command + file.string());
}

// "    p.depth_scale = 0.05f;\n" for every row of the parameter table, at the scene's defaults
// ("{:#}": a float literal keeps its point, 1.0f, as GLSL requires before the suffix).
std::string default_parameters() {
    std::string text;
    for (const TechniqueParameter& p : technique_parameters()) {
        text += is_integer(p)
                    ? fmt::format("    p.{} = {};\n", p.field.glsl_name, int(parameter_default(p)))
                    : fmt::format("    p.{} = {:#}f;\n", p.field.glsl_name,
                                  float(parameter_default(p)));
    }
    return text;
}

// A fragment shader main() that traces with `function` and shades the result, as the GPU glue
// does: a sampler uniform, the baked data (a struct uniform, which SPIR-V wants located),
// interpolated uv and texture-space vectors, TechniqueParams filled with the parameter table's
// defaults and both levels of detail from the footprint.
std::string fragment_main(const TechniqueInfo& info) {
    return std::string(R"(layout(binding = 0) uniform sampler2D u_material;
layout(location = 3) uniform BakedData u_baked;
layout(location = 0) in vec2 v_uv;
layout(location = 1) in vec3 v_view_ts;
layout(location = 2) in vec3 v_light_ts;
layout(location = 0) out vec4 o_colour;

void main() {
    TechniqueParams p;
)") + default_parameters() +
           R"(    p.height_lod_policy = HEIGHT_LOD_STEP;
    vec3 view_ts = normalize(v_view_ts);
    vec2 size = vec2(textureSize(u_material, 0));
    p.lod = footprint_lod(size, dFdx(v_uv), dFdy(v_uv));
    p.height_lod = pixel_height_lod(size, dFdx(v_uv), dFdy(v_uv), view_ts, p, true);
    TraceResult r = )" +
           info.glsl_function + R"((u_material, u_baked, v_uv, view_ts, p);
    ShadingInputs s;
    s.view_ts = view_ts;
    s.light_ts = normalize(v_light_ts);
    s.light_radiance = vec3(1.0f);
    s.ambient = vec3(0.05f);
    s.specular = 0.5f;
    s.shininess = 64.0f;
    s.depth_scale = p.depth_scale;
    s.light_visibility = 1.0f;
    s.uv_aspect = vec2(1.0f);
    s.normal_mapped = false;
    s.bump = )" +
           (info.bump_normal ? "true" : "false") +
           R"(;
    int fetches = r.fetches;
    vec3 colour = shade_blinn_phong(u_material, u_material, r.uv, p.lod, s, fetches);
    o_colour = vec4(colour, r.height + float(fetches));
}
)";
}

TEST(GlslValidation, EveryTechniqueCompilesAsGlsl450AndToSpirv) {
    const testing::TempDir dir;
    const AssembledGlsl shared = assemble_glsl();
    ASSERT_EQ(shared.source.rfind("#version 450 core\n", 0), 0u) << "the version must come first";
    for (const TechniqueInfo& info : material_only_techniques()) {
        const std::string source = shared.source + fragment_main(info);
        for (bool spirv : {false, true}) {
            const ProcessResult r = validate(dir, info.name, source, spirv);
            EXPECT_EQ(r.exit_code, 0) << info.name << (spirv ? " (-G)" : "") << ":\n"
                                      << shared.name_files_in_log(r.output);
        }
    }
}

TEST(GlslValidation, TheGpuGlueCompilesForEveryTechnique) {
    // What the GPU renderer compiles (src/gpu/gpu_renderer.cpp): the vertex glue, and the
    // fragment glue with each technique's defines, vdm's own branch included. Plain GLSL only:
    // the glue's loose uniforms are GL GLSL, which the driver compiles from text.
    const testing::TempDir dir;
    const AssembledGlsl vertex = assemble_glsl("", {"glsl/render.vert"});
    write_file(dir / "render.vert", vertex.source);
    const ProcessResult v =
        run_command(std::string(GLSLANG_VALIDATOR) + " -S vert " + (dir / "render.vert").string());
    EXPECT_EQ(v.exit_code, 0) << vertex.name_files_in_log(v.output);
    for (const TechniqueInfo& info : shader_techniques()) {
        // With and without the pixel depth offset's gl_FragDepth.
        for (const std::string depth : {"", kPixelDepthOffsetDefine}) {
            const AssembledGlsl fragment =
                assemble_glsl(technique_defines(info.id) + depth, {"glsl/render.frag"});
            const std::string name =
                std::string("glue-") + info.name + (depth.empty() ? "" : "-pdo");
            const ProcessResult r = validate(dir, name, fragment.source, false);
            EXPECT_EQ(r.exit_code, 0) << name << ":\n" << fragment.name_files_in_log(r.output);
        }
    }
}

TEST(GlslValidation, BrokenSourcesFail) {
    // The validator really runs and really rejects: a type error in main, a call with a wrong
    // argument list, and a C++-only construct.
    const testing::TempDir dir;
    const std::string shared = assemble_shared_glsl();
    const std::string broken_mains[] = {
        "void main() { float x = vec3(1.0f); }\n",
        "void main() { TraceResult r = trace_pom(1.0f); }\n",
        "void main() { auto x = 1.0f; }\n",
    };
    int index = 0;
    for (const std::string& main : broken_mains) {
        for (bool spirv : {false, true}) {
            const ProcessResult r =
                validate(dir, "broken" + std::to_string(index), shared + main, spirv);
            EXPECT_NE(r.exit_code, 0) << main << r.output;
            EXPECT_NE(r.output.find("ERROR"), std::string::npos) << main << r.output;
        }
        ++index;
    }
}

TEST(GlslValidation, ErrorsMapBackToTheSharedFileAndLine) {
    // An error on the first line of techniques/pom.glsl: the validator reports a line of the
    // assembled source ("ERROR: 0:<line>:"), which AssembledGlsl maps back to pom.glsl:1.
    AssembledGlsl a = assemble_glsl();
    const auto file = std::find_if(a.files.begin(), a.files.end(),
                                   [](const auto& f) { return f.second == "techniques/pom.glsl"; });
    ASSERT_NE(file, a.files.end());
    std::size_t at = 0;
    for (int line = 1; line < file->first; ++line) {
        at = a.source.find('\n', at) + 1;
    }
    a.source.insert(at, "this is not glsl; ");
    const testing::TempDir dir;
    const ProcessResult r = validate(dir, "located", a.source + "void main() {}\n", false);
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(a.name_files_in_log(r.output).find("techniques/pom.glsl:1:"), std::string::npos)
        << a.name_files_in_log(r.output);
}

TEST(GlslValidation, SharedListFilesAreEmbeddedAndUpToDate) {
    const std::vector<std::string> names = shared_shader_names();
    ASSERT_FALSE(names.empty());
    for (const std::string& name : names) {
        ASSERT_TRUE(fs::exists(kShaderDir / name)) << "shared.list names a missing file: " << name;
        std::string embedded;
        ASSERT_NO_THROW(embedded = shader_file_text(name)) << name << " is not embedded";
        // The embedded bytes are the file's bytes (the build re-embeds on every change).
        EXPECT_EQ(embedded, read_file(kShaderDir / name)) << name << " is embedded stale";
    }
    // Nothing is listed twice.
    EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
}

TEST(GlslValidation, EveryShaderFileIsEmbedded) {
    std::set<std::string> embedded;
    for (const ShaderFile& file : embedded_shader_files()) {
        embedded.insert(file.name);
    }
    int count = 0;
    for (const auto& entry : fs::recursive_directory_iterator(kShaderDir)) {
        const std::string ext = entry.path().extension().string();
        if (entry.is_regular_file() &&
            (ext == ".glsl" || ext == ".vert" || ext == ".frag" || ext == ".list")) {
            const std::string name = fs::relative(entry.path(), kShaderDir).generic_string();
            EXPECT_TRUE(embedded.count(name)) << name << " is not embedded";
            ++count;
        }
    }
    EXPECT_EQ(std::size_t(count), embedded.size()) << "embedded files that are not on disk";
}

TEST(GlslValidation, TechniqueFilesListAndRegistryAgree) {
    const std::vector<std::string> names = shared_shader_names();
    const std::set<std::string> listed(names.begin(), names.end());
    // Each registry entry's function is defined in exactly one listed techniques/ file.
    std::vector<std::string> defined_in(shader_techniques().size());
    std::set<std::string> technique_files;
    for (const auto& entry : fs::directory_iterator(kShaderDir / "techniques")) {
        if (entry.path().extension() != ".glsl") {
            continue;
        }
        const std::string name = "techniques/" + entry.path().filename().string();
        technique_files.insert(name);
        EXPECT_TRUE(listed.count(name)) << name << " is not in shaders/shared.list";
        const std::string text = read_file(entry.path());
        int entries = 0;
        for (std::size_t i = 0; i < shader_techniques().size(); ++i) {
            const std::string definition =
                std::string("TraceResult ") + shader_techniques()[i].glsl_function + "(";
            if (text.find(definition) != std::string::npos) {
                EXPECT_TRUE(defined_in[i].empty())
                    << shader_techniques()[i].glsl_function << " is defined in both "
                    << defined_in[i] << " and " << name;
                defined_in[i] = name;
                ++entries;
            }
        }
        EXPECT_EQ(entries, 1) << name << " should define exactly one registry glsl_function";
    }
    for (std::size_t i = 0; i < shader_techniques().size(); ++i) {
        EXPECT_FALSE(defined_in[i].empty())
            << shader_techniques()[i].name << ": " << shader_techniques()[i].glsl_function
            << " is defined in no shaders/techniques/ file";
    }
    // And the list names no techniques/ file that is not on disk.
    for (const std::string& name : names) {
        if (name.rfind("techniques/", 0) == 0) {
            EXPECT_TRUE(technique_files.count(name)) << name;
        }
    }
    EXPECT_EQ(technique_files.size(), shader_techniques().size());
}

}  // namespace
}  // namespace parallax
