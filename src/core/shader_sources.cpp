#include "core/shader_sources.hpp"

#include <algorithm>
#include <regex>
#include <sstream>

#include "core/error.hpp"

namespace parallax {

std::string shader_file_text(const std::string& name) {
    for (const ShaderFile& file : embedded_shader_files()) {
        if (name == file.name) {
            return file.text;
        }
    }
    throw Error("no embedded shader file '" + name + "' (expected a path under shaders/)");
}

std::vector<std::string> shared_shader_names() {
    std::vector<std::string> names;
    std::istringstream list(shader_file_text("shared.list"));
    for (std::string line; std::getline(list, line);) {
        if (!line.empty() && line[0] != '#') {
            names.push_back(line);
        }
    }
    return names;
}

namespace {

int line_count(const std::string& text) {
    return int(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace

AssembledGlsl assemble_glsl(const std::string& defines, const std::vector<std::string>& glue_files,
                            const std::vector<std::string>& technique_files) {
    AssembledGlsl a;
    a.source = "#version 450 core\n" + defines;
    std::vector<std::string> files = {"glsl/prelude.glsl"};
    for (const std::string& name : shared_shader_names()) {
        if (name == kPipelineFile) {
            files.insert(files.end(), technique_files.begin(), technique_files.end());
        }
        files.push_back(name);
    }
    files.insert(files.end(), glue_files.begin(), glue_files.end());
    for (const std::string& name : files) {
        std::string text = shader_file_text(name);
        if (text.empty() || text.back() != '\n') {
            text += '\n';
        }
        a.files.emplace_back(line_count(a.source) + 1, name);
        a.source += text;
    }
    return a;
}

std::string assemble_shared_glsl(const std::string& defines,
                                 const std::vector<std::string>& glue_files) {
    return assemble_glsl(defines, glue_files).source;
}

std::string AssembledGlsl::location(int line) const {
    for (auto it = files.rbegin(); it != files.rend(); ++it) {
        if (line >= it->first) {
            return it->second + ":" + std::to_string(line - it->first + 1);
        }
    }
    return "line " + std::to_string(line);
}

std::string AssembledGlsl::name_files_in_log(const std::string& log) const {
    static const std::regex reference(R"(\b0(:|\()(\d+)\)?)");
    std::string out;
    std::size_t last = 0;
    for (std::sregex_iterator it(log.begin(), log.end(), reference); it != std::sregex_iterator();
         ++it) {
        const std::smatch& m = *it;
        out +=
            log.substr(last, std::size_t(m.position(0)) - last) + location(std::stoi(m[2].str()));
        last = std::size_t(m.position(0) + m.length(0));
    }
    return out + log.substr(last);
}

std::string technique_defines(Technique t, const std::string& function) {
    const TechniqueInfo& info = technique_info(t);
    const char* shadow = info.glsl_shadow_function ? info.glsl_shadow_function : "no_self_shadow";
    return "#define trace_technique " + (function.empty() ? info.glsl_function : function) +
           "\n#define technique_in_shadow " + shadow + "\n";
}

}  // namespace parallax
