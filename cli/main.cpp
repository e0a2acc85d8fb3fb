// `ocular`: a thin main over the libraries. Libraries throw typed exceptions; only
// here do they become one-line messages and exit codes:
//   0 success, 1 bad input (InputError), 2 usage error, 3 device/library failure,
//   4 any other failure, 5 validation bounds violated (`ocular validate`).
#include <cstdio>
#include <exception>

#include "cli/commands.h"
#include "common/base/error.h"

int main(int argc, char** argv) {
  CLI::App app{"Ocular: molecular rendering with a ground-truth reference and measured approximations", "ocular"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ocular 0.1.0");
  ocular::cli::Runner render = ocular::cli::add_render_command(app);
  ocular::cli::Runner info = ocular::cli::add_info_command(app);
  ocular::cli::Runner compare = ocular::cli::add_compare_command(app);
#if OCULAR_WITH_RT
  ocular::cli::Runner validate = ocular::cli::add_validate_command(app);
#endif
  ocular::cli::Runner area = ocular::cli::add_area_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "ocular: error: %s (see 'ocular --help')\n", e.what());
    return 2;
  }
  try {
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
