// `ocular`: a thin main over the libraries. Libraries throw typed exceptions; only
// here do they become one-line messages and exit codes (README, "Exit codes"):
//   0 success, 1 bad input (InputError, limits included), 2 usage error,
//   3 device/library/I-O failure, 4 any other failure, 5 validation bounds violated
//   (`ocular validate`), 128+N killed by signal N after removing unfinished outputs
//   (130 SIGINT, 143 SIGTERM, 129 SIGHUP).
#include <cstdio>
#include <exception>

#include "cli/commands.h"
#include "common/base/error.h"
#include "common/base/interrupt_cleanup.h"
#include "common/base/resource_limits.h"
#include "common/base/text.h"

int main(int argc, char** argv) {
  ocular::install_interrupt_cleanup("ocular");  // before any thread exists
  CLI::App app{"Ocular: molecular rendering with a ground-truth reference and measured approximations", "ocular"};
  app.require_subcommand(1);
  app.fallthrough();  // the limits below may also follow the subcommand
  std::string max_memory, max_input;
  app.add_option("--max-memory", max_memory,
                 "Refuse work estimated to need more memory than SIZE (e.g. 8G; default 3/4 of physical memory)");
  app.add_option("--max-input-size", max_input,
                 "Refuse input files larger than SIZE after decompression (e.g. 4G; default 1G)");
  app.set_version_flag("--version", "ocular 0.1.0");
  ocular::cli::Runner render = ocular::cli::add_render_command(app);
  ocular::cli::Runner info = ocular::cli::add_info_command(app);
  ocular::cli::Runner compare = ocular::cli::add_compare_command(app);
#if OCULAR_WITH_RT
  ocular::cli::Runner validate = ocular::cli::add_validate_command(app);
#endif
  ocular::cli::Runner area = ocular::cli::add_area_command(app);
  // A first word that is no subcommand is named (CLI11 would only say one is required).
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands({})) known = known || sub->check_name(argv[1]);
    if (!known) {
      std::fprintf(stderr, "ocular: error: unknown subcommand '%s' (render, info, compare, validate, area; see 'ocular "
                           "--help')\n", ocular::shorten(argv[1], 40).c_str());
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "ocular: error: %s (see 'ocular --help')\n", ocular::shorten(e.what(), 300).c_str());
    return 2;
  }
  try {
    if (!max_memory.empty()) ocular::set_max_memory_bytes(ocular::parse_byte_size(max_memory, "--max-memory"));
    if (!max_input.empty()) ocular::set_max_input_bytes(ocular::parse_byte_size(max_input, "--max-input-size"));
    if (app.got_subcommand("render")) return render();
    if (app.got_subcommand("info")) return info();
    if (app.got_subcommand("compare")) return compare();
#if OCULAR_WITH_RT
    if (app.got_subcommand("validate")) return validate();
#endif
    if (app.got_subcommand("area")) return area();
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
