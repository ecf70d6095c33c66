// `parallax bake <kind>`: one subcommand per data kind (core/data_kinds.cpp), each with the
// material's flags, --depth-scale, the kind's own flags (bake_kinds.cpp), --out and --force.
// The table is baked (bake/bakers.cpp's row for the kind) and written as a table file, or into
// the cache that the commands that render read.
#include <cstdio>
#include <memory>
#include <vector>

#include "bake_kinds.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "core/staged_files.hpp"

namespace parallax::cli {
namespace {

struct BakeFlags {
    const BakeKindCommand* command = nullptr;
    CLI::App* app = nullptr;
    SceneFlags scene;
    std::function<void(BakeSettings&, bool)> apply_kind_flags;
    std::string out;
    bool force = false;
};

void run_bake(BakeFlags& flags) {
    const DataKindInfo& kind = data_kind_info(flags.command->kind);
    const SceneDescription description = flags.scene.describe();
    const std::filesystem::path out(flags.out);
    BakeSettings settings;
    flags.apply_kind_flags(settings, out.empty());
    ProtectedInputs inputs = flags.scene.inputs(description);
    if (!out.empty()) {
        check_output_path(flags.out, kind.file_extension, "--out", inputs);
    }
    const Scene scene = build_scene(description);
    const BakerInfo& baker = baker_info(kind.id);
    const std::filesystem::path target = out.empty() ? baker.cache_file(scene, settings) : out;
    if (out.empty()) {
        std::filesystem::create_directories(target.parent_path());
    }
    // Existence (without --force) and writability are checked here, before the bake, and
    // again by the commit, which never replaces a file that appeared during the bake.
    StagedFiles staged(out.empty() || flags.force ? Replace::existing : Replace::never, inputs);
    const std::filesystem::path temporary = staged.add(target, out.empty() ? "cache" : "--out");
    const std::string summary = baker.bake_to_file(scene, settings, temporary);
    staged.commit();
    std::printf("%s -> %s\n", summary.c_str(), target.string().c_str());
}

}  // namespace

Action add_bake_command(CLI::App& app) {
    CLI::App* bake =
        app.add_subcommand("bake", "Precompute a technique's baked data: " + data_kind_names());
    bake->require_subcommand(1);
    auto all = std::make_shared<std::vector<std::unique_ptr<BakeFlags>>>();
    for (const BakeKindCommand& command : bake_kind_commands()) {
        const DataKindInfo& kind = data_kind_info(command.kind);
        auto flags = std::make_unique<BakeFlags>();
        flags->command = &command;
        flags->app = bake->add_subcommand(kind.name, command.help);
        CLI::App& sub = *flags->app;
        flags->scene.add_material_to(sub);
        if (command.for_one_depth) {
            flags->scene.options.push_back(
                sub.add_option("--depth-scale", flags->scene.parameters.depth_scale,
                               "Shell depth in uv units: the table is valid for this depth only")
                    ->capture_default_str());
        }
        flags->apply_kind_flags = command.add_flags(sub);
        sub.add_option("--out", flags->out,
                       std::string("Table file (") + kind.file_extension +
                           "); default: the cache that the commands that render read");
        sub.add_flag("--force", flags->force,
                     "Replace --out if it exists (also one that appears during the bake)");
        all->push_back(std::move(flags));
    }
    return [all] {
        for (const std::unique_ptr<BakeFlags>& flags : *all) {
            if (flags->app->parsed()) {
                run_bake(*flags);
            }
        }
    };
}

}  // namespace parallax::cli
