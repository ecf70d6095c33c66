// parallax: render per-pixel displacement techniques on the CPU and GPU from their shared GLSL/C++
// source. `parallax --help` and `parallax <command> --help` list everything.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "core/error.hpp"

int main(int argc, char** argv) {
    CLI::App app{
        "parallax: per-pixel displacement mapping (parallax, POM, ...) on CPU and GPU "
        "from one GLSL/C++ source"};
    app.set_version_flag("--version", std::string("parallax ") + PARALLAX_VERSION);
    app.require_subcommand(1);
    // One line per error, as for the library's own errors below.
    app.failure_message([](const CLI::App*, const CLI::Error& e) {
        return std::string("parallax: error: ") + e.what() + " (see --help)\n";
    });
    const parallax::cli::Action render = parallax::cli::add_render_command(app);
    const parallax::cli::Action gallery = parallax::cli::add_gallery_command(app);
    const parallax::cli::Action compare = parallax::cli::add_compare_command(app);
    const parallax::cli::Action techniques = parallax::cli::add_techniques_command(app);
    const parallax::cli::Action view = parallax::cli::add_view_command(app);
    const parallax::cli::Action bench = parallax::cli::add_bench_command(app);
    const parallax::cli::Action bake = parallax::cli::add_bake_command(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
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
