// For tests that need OpenCL or EGL/OpenGL: skip with a message where the machine has
// none, but fail where OCULAR_REQUIRE_GPU=1 (CI sets it: PoCL and Mesa are installed
// there, so the real-time tests must run, not skip).
#pragma once
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace ocular::test {

inline bool gpu_tests_required() {
  const char* v = std::getenv("OCULAR_REQUIRE_GPU");
  return v && std::string(v) == "1";
}

}  // namespace ocular::test

// Use at the start of a test: OCULAR_REQUIRE_DEVICE(bool available, std::string why).
#define OCULAR_REQUIRE_DEVICE(available, why)                                        \
  do {                                                                               \
    if (!(available)) {                                                              \
      if (::ocular::test::gpu_tests_required()) FAIL() << "required device missing: " << (why); \
      GTEST_SKIP() << "skipped, no device: " << (why);                               \
    }                                                                                \
  } while (0)
