#include "core/shader_sources.hpp"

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

std::string assemble_shared_glsl() {
    std::string source = "#version 450 core\n" + shader_file_text("glsl/prelude.glsl");
    int number = 1;
    for (const std::string& name : shared_shader_names()) {
        source += "#line 1 " + std::to_string(number++) + "\n" + shader_file_text(name) + "\n";
    }
    return source;
}

}  // namespace parallax
