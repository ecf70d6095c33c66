// The command-line side of each data kind's bake: its own flags under `parallax bake <kind>`
// (bake_command.cpp gives every kind the material's flags, --depth-scale, --out and --force).
// One row per data kind, next to the kind's rows in core/data_kinds.cpp and bake/bakers.cpp.
#pragma once

#include <functional>
#include <span>

#include <CLI/CLI.hpp>

#include "bake/bakers.hpp"

namespace parallax::cli {

struct BakeKindCommand {
    DataKind kind;
    const char* help;    // the subcommand's description
    bool for_one_depth;  // the table is valid for the --depth-scale it was baked at only
    // Adds the kind's flags to `sub`; the function it returns checks them (parallax::Error
    // naming the flag) and writes them into the settings, before any work. `to_cache`: no --out
    // was given, so the table goes where render reads it.
    std::function<std::function<void(BakeSettings& settings, bool to_cache)>(CLI::App& sub)>
        add_flags;
};

std::span<const BakeKindCommand> bake_kind_commands();

}  // namespace parallax::cli
