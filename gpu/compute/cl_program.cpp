#include "gpu/compute/cl_program.h"

#include "common/base/error.h"
#include "gpu/embedded_sources.h"

namespace ocular::rt {

namespace {

std::string full_options(const std::string& options) {
  return options.empty() ? std::string("-cl-std=CL1.2") : "-cl-std=CL1.2 " + options;
}

std::string build_log(const cl::Program& program, const cl::Device& device) {
  try {
    std::string log = program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(device);
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n' || log.back() == ' ')) log.pop_back();
    return log.empty() ? std::string("(the build log is empty)") : log;
  } catch (const cl::Error& e) {
    return "(no build log: " + cl_error_name(e.err()) + ")";
  }
}

}  // namespace

// Friend of ClContext: the only code that touches its program cache.
class ClProgramCacheAccess {
 public:
  static cl::Program build(const ClContext& cl, const std::string& kernel_file, const std::string& options) {
    const std::string key = kernel_file + '\n' + options;
    std::lock_guard<std::mutex> lock(cl.cache_mutex_);
    auto it = cl.program_cache_.find(key);
    if (it != cl.program_cache_.end()) return it->second;
    const std::string* source = kernel_source(kernel_file);
    if (!source) {
      std::string known;
      for (const auto& n : kernel_source_names()) known += (known.empty() ? "" : ", ") + n;
      throw DeviceError("unknown OpenCL kernel file '" + kernel_file + "' (embedded: " + known + ")");
    }
    cl::Program p = build_program_from_source(cl, *source, kernel_file, options);
    cl.program_cache_.emplace(key, p);
    ++cl.program_builds_;
    return p;
  }
};

cl::Program build_program(const ClContext& cl, const std::string& kernel_file, const std::string& options) {
  return ClProgramCacheAccess::build(cl, kernel_file, options);
}

cl::Program build_program_from_source(const ClContext& cl, const std::string& source,
                                      const std::string& name_for_messages, const std::string& options) {
  cl::Program program;
  try {
    program = cl::Program(cl.context(), source, false);
  } catch (const cl::Error& e) {
    throw DeviceError("OpenCL: creating program '" + name_for_messages + "' failed: " + cl_error_name(e.err()));
  }
  const std::string opts = full_options(options);
  cl_int err = CL_SUCCESS;
  try {
    err = program.build(std::vector<cl::Device>{cl.device()}, opts.c_str());
  } catch (const cl::Error& e) {
    err = e.err();
  }
  if (err != CL_SUCCESS)
    throw DeviceError("OpenCL build of '" + name_for_messages + "' (options: " + opts + ") failed on " +
                      cl.device_name() + ": " + cl_error_name(err) + "\n--- build log ---\n" +
                      build_log(program, cl.device()));
  return program;
}

cl::Kernel make_kernel(const cl::Program& program, const char* name) {
  try {
    return cl::Kernel(program, name);
  } catch (const cl::Error& e) {
    throw DeviceError(std::string("OpenCL: kernel '") + name + "' not available: " + cl_error_name(e.err()));
  }
}

}  // namespace ocular::rt
