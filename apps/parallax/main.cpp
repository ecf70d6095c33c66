// parallax: render per-pixel displacement techniques on the CPU and GPU from their shared GLSL/C++
// source. `parallax --help` and `parallax <command> --help` list everything.
#include <cctype>
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "core/error.hpp"

namespace {

// What the parser refuses is bad usage, as a bad flag value is: one line in parallax's wording,
// naming the command whose --help lists what it takes, and exit status 1, as for every other
// bad input (README.md, "Using the CLI"). --help and --version keep CLI11's output.
int refuse_usage(CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
    if (e.get_exit_code() == 0) {
        return app.exit(e);  // --help, --help-all, --version
    }
    std::string commands;
    bool known = false;
    const std::string first = argc >= 2 ? argv[1] : "";
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
        commands += (commands.empty() ? "" : ", ") + sub->get_name();
        known = known || sub->check_name(first);
    }
    if (argc < 2) {
        std::fprintf(stderr,
                     "parallax: error: a command is required, one of: %s (see parallax --help)\n",
                     commands.c_str());
        return 1;
    }
    if (first.empty() || (first[0] != '-' && !known)) {
        std::fprintf(
            stderr,
            "parallax: error: unknown command '%s', expected one of: %s (see parallax --help)\n",
            first.c_str(), commands.c_str());
        return 1;
    }
    // The deepest command given (e.g. `bake cone`), whose --help answers.
    std::string where = "parallax";
    for (const CLI::App* at = &app;;) {
        const std::vector<CLI::App*> given = at->get_subcommands();
        if (given.empty()) {
            break;
        }
        at = given.front();
        where += " " + at->get_name();
    }
    std::string what = e.what();
    if (!what.empty()) {
        what[0] = char(std::tolower(static_cast<unsigned char>(what[0])));
    }
    std::fprintf(stderr, "parallax: error: %s (see %s --help)\n", what.c_str(), where.c_str());
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "parallax: per-pixel displacement mapping (parallax, POM, ...) on CPU and GPU "
        "from one GLSL/C++ source"};
    app.set_version_flag("--version", std::string("parallax ") + PARALLAX_VERSION);
    app.require_subcommand(1);
    const parallax::cli::Action render = parallax::cli::add_render_command(app);
    const parallax::cli::Action gallery = parallax::cli::add_gallery_command(app);
    const parallax::cli::Action compare = parallax::cli::add_compare_command(app);
    const parallax::cli::Action techniques = parallax::cli::add_techniques_command(app);
    const parallax::cli::Action view = parallax::cli::add_view_command(app);
    const parallax::cli::Action bench = parallax::cli::add_bench_command(app);
    const parallax::cli::Action bake = parallax::cli::add_bake_command(app);
    const parallax::cli::Action material = parallax::cli::add_material_command(app);
    const parallax::cli::Action mesh = parallax::cli::add_mesh_command(app);
    const parallax::cli::Action shader_export = parallax::cli::add_export_command(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return refuse_usage(app, e, argc, argv);
    }
    try {
        if (app.got_subcommand("render")) {
            render();
        } else if (app.got_subcommand("gallery")) {
            gallery();
        } else if (app.got_subcommand("compare")) {
            compare();
        } else if (app.got_subcommand("view")) {
            view();
        } else if (app.got_subcommand("bench")) {
            bench();
        } else if (app.got_subcommand("bake")) {
            bake();
        } else if (app.got_subcommand("material")) {
            material();
        } else if (app.got_subcommand("mesh")) {
            mesh();
        } else if (app.got_subcommand("export")) {
            shader_export();
        } else {
            techniques();
        }
    } catch (const parallax::Error& e) {
        std::fprintf(stderr, "parallax: error: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "parallax: internal error: %s\n", e.what());
        return 2;
    }
    return 0;
}
