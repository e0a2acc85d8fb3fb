// A module that hands its command line to another module in its own folder: the heavy
// half of a subcommand (`ocular area --surface gaussian` needs OpenVDB and rt, its exact
// surfaces do not), loaded only when the command line asks for it.
#pragma once

namespace ocular::cli {

// The command line the launcher gave this module (cli/module_main.cpp).
struct CommandLine {
  int argc = 0;
  char** argv = nullptr;
};
const CommandLine& module_command_line();

// Loads `file` (e.g. "ocular-area-grids.so") from the folder of the calling module (it
// stays loaded); DeviceError (exit 3) naming it when it cannot be loaded.
void* load_sibling_module(const char* file);
// A symbol of a loaded module; DeviceError naming both when it is missing.
void* sibling_symbol(void* module, const char* file, const char* symbol);
// load_sibling_module(file), then its ocular_module_main(argc, argv).
int run_sibling_module(const char* file, const CommandLine& command_line);

}  // namespace ocular::cli
