// OpenCL programs from the kernel sources embedded at build time (gpu/compute/kernels/*.cl,
// gpu/embedded_sources.h), built as OpenCL C 1.2 (-cl-std=CL1.2 plus the caller's
// options) and cached per (context, file, options): a second build_program() of the same
// file with the same options returns the program already built.
//
// A failed build throws ocular::DeviceError whose message is a one-line summary
// ("OpenCL build of 'x.cl' failed on <device>: CL_BUILD_PROGRAM_FAILURE (-11)") followed
// by the device's full build log on the next lines (the one exception to the one-line
// rule for messages: the log is what the user needs).
#pragma once
#include <string>

#include "gpu/compute/cl_context.h"

namespace ocular::rt {

// The embedded kernel file `kernel_file` (a name such as "ao_volume.cl"), built for the
// context's device; DeviceError if the name is unknown (the message lists the known ones)
// or the build fails. Thread-safe; cached.
cl::Program build_program(const ClContext& cl, const std::string& kernel_file, const std::string& options = "");

// The same build path for source text that is not an embedded file (tests, tools):
// `name_for_messages` stands in for the file name. Not cached.
cl::Program build_program_from_source(const ClContext& cl, const std::string& source,
                                      const std::string& name_for_messages, const std::string& options = "");

// program's kernel `name`; DeviceError naming the kernel when it does not exist.
cl::Kernel make_kernel(const cl::Program& program, const char* name);

// Sets consecutive arguments of `k` from index `first`; returns the index after the last.
template <typename... Args>
cl_uint set_args_at(cl::Kernel& k, cl_uint first, const Args&... args) {
  (k.setArg(first++, args), ...);
  return first;
}
// Sets the arguments of `k` in order, from index 0.
template <typename... Args>
void set_args(cl::Kernel& k, const Args&... args) {
  set_args_at(k, 0, args...);
}

}  // namespace ocular::rt
