// `ocular`: the launcher. It links no library of its own (no OpenImageIO, Embree,
// OpenVDB, OpenCL, EGL): it finds the subcommand in argv and hands the whole command line
// to that subcommand's module, `ocular-SUB.so` (cli/module_main.cpp), loaded with dlopen
// from the launcher's folder, or from ../lib/ocular beside an installed bin/ocular. So
// `ocular --help` and `ocular --version` cost a few milliseconds and MiB, and each
// subcommand loads only the libraries its module needs (README, "Start-up").
#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

struct Subcommand {
  const char* name;
  const char* summary;
};
// In the order of `ocular --help`; each summary repeats its module's CLI11 description.
const Subcommand kSubcommands[] = {
    {"render", "Render a scene (or a structure file) to a multi-layer EXR and a PNG"},
    {"info", "Print atoms, residues, chains, bonds and the bounding box of a structure"},
    {"compare", "Validation metrics between two EXR images (A = reference)"},
    {"validate", "Render scenes with both backends and measure rt against ref (exit 5 if a bound is violated)"},
    {"area", "Surface area of a structure: exact VdW, SAS and SES, or the Gaussian surface's mesh"},
};

// Options of the launcher itself, accepted before the subcommand (the modules accept them
// anywhere); those that take a value.
bool takes_value(const char* arg) { return !std::strcmp(arg, "--max-memory") || !std::strcmp(arg, "--max-input-size"); }

void print_help() {
  std::printf(
      "Ocular: molecular rendering with a ground-truth reference and measured approximations\n"
      "Usage: ocular [OPTIONS] SUBCOMMAND ...\n\n"
      "Options:\n"
      "  -h,--help                   Print this help message and exit\n"
      "  --version                   Display program version information and exit\n"
      "  --max-memory SIZE           Refuse work estimated to need more memory than SIZE (e.g. 8G; default 3/4 of "
      "physical memory)\n"
      "  --max-input-size SIZE       Refuse input files larger than SIZE after decompression (e.g. 4G; default 1G)\n\n"
      "Subcommands:\n");
  for (const Subcommand& s : kSubcommands) std::printf("  %-10s %s\n", s.name, s.summary);
  std::printf("\nSee 'ocular SUBCOMMAND --help' for a subcommand's options.\n");
}

// The folder of the running executable (no trailing slash), or "" when unknown.
std::string executable_dir() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  buf[n] = '\0';
  std::string path(buf);
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

}  // namespace

int main(int argc, char** argv) {
  const char* sub = nullptr;
  for (int i = 1; i < argc && !sub; ++i) {
    const char* a = argv[i];
    if (a[0] != '-') {
      sub = a;
    } else if (!std::strcmp(a, "-h") || !std::strcmp(a, "--help")) {
      print_help();
      return 0;
    } else if (!std::strcmp(a, "--version")) {
      std::printf("ocular " OCULAR_VERSION "\n");
      return 0;
    } else if (takes_value(a)) {
      ++i;  // its value
    } else if (std::strncmp(a, "--max-memory=", 13) && std::strncmp(a, "--max-input-size=", 17)) {
      std::fprintf(stderr, "ocular: error: The following argument was not expected: %s (see 'ocular --help')\n", a);
      return 2;
    }
  }
  if (!sub) {
    std::fprintf(stderr, "ocular: error: a subcommand is required (render, info, compare, validate, area; see 'ocular "
                         "--help')\n");
    return 2;
  }
  bool known = false;
  for (const Subcommand& s : kSubcommands) known = known || !std::strcmp(s.name, sub);
  if (!known) {
    std::string shown(sub);
    if (shown.size() > 40) shown = shown.substr(0, 37) + "...";
    std::fprintf(stderr, "ocular: error: unknown subcommand '%s' (render, info, compare, validate, area; see 'ocular "
                         "--help')\n", shown.c_str());
    return 2;
  }
  const std::string dir = executable_dir();
  const std::string file = std::string("ocular-") + sub + ".so";
  std::string tried;
  void* module = nullptr;
  for (const std::string& candidate : {dir + "/" + file, dir + "/../lib/ocular/" + file}) {
    module = ::dlopen(candidate.c_str(), RTLD_LAZY | RTLD_LOCAL);  // lazy: bind only what runs
    if (module) break;
    const char* why = ::dlerror();
    tried += (tried.empty() ? "" : "; ") + std::string(why ? why : candidate.c_str());
  }
  if (!module) {
    std::fprintf(stderr, "ocular: device error: cannot load the '%s' module (%s): %s\n", sub, file.c_str(),
                 tried.c_str());
    return 3;
  }
  using Entry = int (*)(int, char**);
  auto entry = reinterpret_cast<Entry>(::dlsym(module, "ocular_module_main"));
  if (!entry) {
    std::fprintf(stderr, "ocular: device error: %s has no entry point ocular_module_main\n", file.c_str());
    return 3;
  }
  // The module's exit code; its libraries' static destructors run at exit as they would
  // in one executable (the module stays loaded).
  return entry(argc, argv);
}
