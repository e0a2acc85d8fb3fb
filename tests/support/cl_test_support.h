// Shared by the OpenCL tests: skip (or fail under OCULAR_REQUIRE_GPU=1) without an OpenCL
// device, and one context per test program.
#pragma once
#include <memory>
#include <string>

#include "gpu/compute/cl_context.h"
#include "tests/support/gpu_test_support.h"

#define REQUIRE_CL()                                         \
  do {                                                       \
    std::string why_;                                        \
    bool ok_ = ::ocular::rt::ClContext::available(&why_);   \
    OCULAR_REQUIRE_DEVICE(ok_, why_);                        \
  } while (0)

namespace ocular::test {

inline rt::ClContext& shared_cl_context() {
  static std::unique_ptr<rt::ClContext> c = std::make_unique<rt::ClContext>();
  return *c;
}

}  // namespace ocular::test
