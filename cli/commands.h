// The subcommands of the `ocular` tool. Each registers its options on a CLI11 app and
// returns the function that runs it (returning the exit code).
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace ocular::cli {

using Runner = std::function<int()>;

Runner add_render_command(CLI::App& app);
Runner add_info_command(CLI::App& app);
Runner add_compare_command(CLI::App& app);
Runner add_validate_command(CLI::App& app);  // only with the real-time backend (OCULAR_WITH_RT)
Runner add_area_command(CLI::App& app);

}  // namespace ocular::cli
