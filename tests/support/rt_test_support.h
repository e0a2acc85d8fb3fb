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
    bool ok_ = ::ocular::rt::EglContext::available(&why_); \
    OCULAR_REQUIRE_DEVICE(ok_, why_);                  \
  } while (0)

// OpenCL and EGL both (rt_backend with Gaussian or solvent excluded surfaces, object AO).
#define REQUIRE_CL_AND_GL()                                         \
  do {                                                              \
    std::string why_;                                               \
    bool ok_ = ::ocular::rt::ClContext::available(&why_);          \
    if (ok_) ok_ = ::ocular::rt::EglContext::available(&why_);     \
    OCULAR_REQUIRE_DEVICE(ok_, why_);                               \
  } while (0)

namespace ocular::test {

// The scene's settings with another AO method (rt::Backend renders settings.ao.method).
inline Scene with_ao(Scene s, AoMethod m) {
  s.ao.method = m;
  return s;
}

inline rt::RtRenderer& shared_rt_renderer() {
  static std::unique_ptr<rt::RtRenderer> r = std::make_unique<rt::RtRenderer>();
  return *r;
}

}  // namespace ocular::test
