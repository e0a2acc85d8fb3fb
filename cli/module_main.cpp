// The entry of each subcommand module `ocular-SUB.so` (cli/launcher.cpp loads it): the
// same command line as `ocular`, with only this module's subcommand registered
// (OCULAR_ADD_COMMAND, set per module in cli/CMakeLists.txt). Libraries throw typed
// exceptions; only here do they become one-line messages and exit codes (README, "Exit
// codes"):
//   0 success, 1 bad input (InputError, limits included), 2 usage error,
//   3 device/library/I-O failure, 4 any other failure, 5 validation bounds violated
//   (`ocular validate`), 128+N killed by signal N after removing unfinished outputs
//   (130 SIGINT, 143 SIGTERM, 129 SIGHUP).
#include <cstdio>
#include <exception>

#include "cli/cli_util.h"
#include "cli/commands.h"
#include "cli/sibling_module.h"
#include "common/base/error.h"
#include "common/base/interrupt_cleanup.h"
#include "common/base/resource_limits.h"
#include "common/base/text.h"

namespace ocular::cli {
namespace {
CommandLine g_command_line;
}
const CommandLine& module_command_line() { return g_command_line; }
}  // namespace ocular::cli

extern "C" __attribute__((visibility("default"))) int ocular_module_main(int argc, char** argv) {
  ocular::cli::g_command_line = {argc, argv};
  ocular::install_interrupt_cleanup("ocular");  // before any thread exists
  CLI::App app{"Ocular: molecular rendering with a ground-truth reference and measured approximations", "ocular"};
  app.require_subcommand(1);
  app.fallthrough();  // the limits below may also follow the subcommand
  std::string max_memory, max_input;
  app.add_option("--max-memory", max_memory,
                 "Refuse work estimated to need more memory than SIZE (e.g. 8G; default 3/4 of physical memory)");
  app.add_option("--max-input-size", max_input,
                 "Refuse input files larger than SIZE after decompression (e.g. 4G; default 1G)");
  app.set_version_flag("--version", "ocular " OCULAR_VERSION);
  const ocular::cli::Runner run = ocular::cli::OCULAR_ADD_COMMAND(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Point to the help of this module's subcommand.
    std::string help = "ocular --help";
    for (const CLI::App* sub : app.get_subcommands({})) help = "ocular " + sub->get_name() + " --help";
    std::fprintf(stderr, "ocular: error: %s (see '%s')\n", ocular::shorten(e.what(), 300).c_str(), help.c_str());
    return 2;
  }
  try {
    if (!max_memory.empty()) ocular::set_max_memory_bytes(ocular::parse_byte_size(max_memory, "--max-memory"));
    if (!max_input.empty()) ocular::set_max_input_bytes(ocular::parse_byte_size(max_input, "--max-input-size"));
    return run();
  } catch (const ocular::cli::UsageError& e) {
    std::fprintf(stderr, "ocular: error: %s\n", e.what());
    return 2;
  } catch (const ocular::InputError& e) {
    std::fprintf(stderr, "ocular: error: %s\n", e.what());
    return 1;
  } catch (const ocular::DeviceError& e) {
    std::fprintf(stderr, "ocular: device error: %s\n", e.what());
    return 3;
  } catch (const ocular::Cancelled&) {
    std::fprintf(stderr, "ocular: cancelled\n");
    return 4;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "ocular: error: out of memory\n");
    return 4;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ocular: error: %s\n", e.what());
    return 4;
  }
}
