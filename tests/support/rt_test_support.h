// Shared by the real-time backend's tests: skip (or fail under OCULAR_REQUIRE_GPU=1)
// without EGL/OpenGL 4.5, and one renderer per test program (one context, programs
// built once).
#pragma once
#include <memory>
#include <string>

#include "gpu/compute/cl_context.h"
#include "gpu/raster/egl_context.h"
#include "gpu/raster/rt_renderer.h"
#include "tests/support/gpu_test_support.h"

#define REQUIRE_GL()                                   \
  do {                                                 \
    std::string why_;                                  \
    bool ok_ = ::ocular::gpu::EglContext::available(&why_); \
    OCULAR_REQUIRE_DEVICE(ok_, why_);                  \
  } while (0)

// OpenCL and EGL both (rt_backend with Gaussian or solvent excluded surfaces, object AO).
#define REQUIRE_CL_AND_GL()                                         \
  do {                                                              \
    std::string why_;                                               \
    bool ok_ = ::ocular::gpu::ClContext::available(&why_);          \
    if (ok_) ok_ = ::ocular::gpu::EglContext::available(&why_);     \
    OCULAR_REQUIRE_DEVICE(ok_, why_);                               \
  } while (0)

namespace ocular::test {

inline gpu::RtRenderer& shared_rt_renderer() {
  static std::unique_ptr<gpu::RtRenderer> r = std::make_unique<gpu::RtRenderer>();
  return *r;
}

}  // namespace ocular::test
