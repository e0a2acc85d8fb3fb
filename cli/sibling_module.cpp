#include "cli/sibling_module.h"

#include <dlfcn.h>

#include <string>

#include "common/base/error.h"

namespace ocular::cli {

void* load_sibling_module(const char* file) {
  Dl_info self{};
  if (!::dladdr(reinterpret_cast<void*>(&load_sibling_module), &self) || !self.dli_fname)
    throw DeviceError(std::string("cannot find the folder of this module to load ") + file);
  std::string dir(self.dli_fname);
  const size_t slash = dir.find_last_of('/');
  dir = slash == std::string::npos ? "." : dir.substr(0, slash);
  const std::string path = dir + "/" + file;
  void* module = ::dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
  if (!module) {
    const char* why = ::dlerror();
    throw DeviceError(std::string("cannot load the module ") + file + ": " + (why ? why : path.c_str()));
  }
  return module;
}

void* sibling_symbol(void* module, const char* file, const char* symbol) {
  void* p = ::dlsym(module, symbol);
  if (!p) throw DeviceError(std::string(file) + " has no entry point " + symbol);
  return p;
}

int run_sibling_module(const char* file, const CommandLine& command_line) {
  using Entry = int (*)(int, char**);
  auto entry = reinterpret_cast<Entry>(sibling_symbol(load_sibling_module(file), file, "ocular_module_main"));
  return entry(command_line.argc, command_line.argv);
}

}  // namespace ocular::cli
