// ClContext (device choice, OCULAR_CL_DEVICE, errors) and cl_program (embedded sources,
// options, cache, build logs). Runs on PoCL in CI (label gpu); skips where there is no
// OpenCL platform unless OCULAR_REQUIRE_GPU=1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/base/error.h"
#include "gpu/compute/cl_context.h"
#include "gpu/compute/cl_program.h"
#include "tests/support/gpu_test_support.h"

using namespace ocular;
using namespace ocular::rt;

namespace {

// Sets (or unsets, for nullptr) an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = std::string(old);
    if (value) setenv(name, value, 1);
    else unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_) setenv(name_.c_str(), old_->c_str(), 1);
    else unsetenv(name_.c_str());
  }

 private:
  std::string name_;
  std::optional<std::string> old_;
};

// Whether any OpenCL device exists, independent of OCULAR_CL_DEVICE.
bool any_device(std::string* why) {
  ScopedEnv no_override("OCULAR_CL_DEVICE", nullptr);
  return ClContext::available(why);
}

#define REQUIRE_CL()                  \
  std::string why_;                   \
  OCULAR_REQUIRE_DEVICE(any_device(&why_), why_)

std::string upper(std::string s) {
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const DeviceError& e) {
    return e.what();
  }
  return "(no DeviceError)";
}

}  // namespace

TEST(ClContext, ErrorNames) {
  EXPECT_EQ(cl_error_name(CL_OUT_OF_RESOURCES), "CL_OUT_OF_RESOURCES (-5)");
  EXPECT_EQ(cl_error_name(CL_BUILD_PROGRAM_FAILURE), "CL_BUILD_PROGRAM_FAILURE (-11)");
  EXPECT_EQ(cl_error_name(-1001), "CL_PLATFORM_NOT_FOUND_KHR (-1001)");
  EXPECT_EQ(cl_error_name(-12345), "CL error -12345");
}

TEST(ClContext, DefaultPrefersGpuElseCpu) {
  REQUIRE_CL();
  ScopedEnv no_override("OCULAR_CL_DEVICE", nullptr);
  std::vector<ClDeviceInfo> all = list_cl_devices();
  ASSERT_FALSE(all.empty());
  ClContext cl;
  const bool any_gpu = std::any_of(all.begin(), all.end(), [](const ClDeviceInfo& d) { return d.gpu; });
  EXPECT_EQ(cl.is_gpu(), any_gpu);
  const ClDeviceInfo& expected = *std::find_if(all.begin(), all.end(), [&](const ClDeviceInfo& d) {
    return any_gpu ? d.gpu : d.cpu;
  });
  EXPECT_EQ(cl.device_name(), expected.name);
  EXPECT_EQ(cl.platform_name(), expected.platform);
  EXPECT_FALSE(cl.device_vendor().empty());
  EXPECT_EQ(cl.device_version().rfind("OpenCL ", 0), 0u) << cl.device_version();
  const std::string d = cl.describe();
  EXPECT_NE(d.find(cl.device_name()), std::string::npos) << d;
  EXPECT_EQ(d.find('\n'), std::string::npos) << d;
  EXPECT_GE(cl.max_work_group_size(), 1u);
}

TEST(ClContext, EnvOverrideByTypeNameAndIndex) {
  REQUIRE_CL();
  std::vector<ClDeviceInfo> all = list_cl_devices();
  const ClDeviceInfo& first = all.front();
  {
    // A case-insensitive substring of the device name, with an explicit index 0.
    ScopedEnv env("OCULAR_CL_DEVICE", (upper(first.name.substr(0, 4)) + ":0").c_str());
    ClContext cl;
    EXPECT_EQ(cl.device_name(), first.name);
  }
  {
    // A substring of the platform name.
    ScopedEnv env("OCULAR_CL_DEVICE", upper(first.platform).c_str());
    ClContext cl;
    EXPECT_EQ(cl.platform_name(), first.platform);
  }
  for (const char* type : {"cpu", "gpu", "CPU:0"}) {
    const bool want_gpu = std::string(type) == "gpu";
    const bool exists = std::any_of(all.begin(), all.end(),
                                    [&](const ClDeviceInfo& d) { return want_gpu ? d.gpu : d.cpu; });
    ScopedEnv env("OCULAR_CL_DEVICE", type);
    if (exists) {
      ClContext cl;
      EXPECT_EQ(cl.is_gpu(), want_gpu) << type;
    } else {
      EXPECT_THROW(ClContext(), DeviceError) << type;
      EXPECT_FALSE(ClContext::available());
    }
  }
  {
    // The explicit selector ignores the environment.
    ScopedEnv env("OCULAR_CL_DEVICE", "no-such-device");
    ClContext cl(first.name);
    EXPECT_EQ(cl.device_name(), first.name);
  }
}

TEST(ClContext, BadOverrideListsDevices) {
  REQUIRE_CL();
  std::vector<ClDeviceInfo> all = list_cl_devices();
  {
    ScopedEnv env("OCULAR_CL_DEVICE", "no-such-device-xyz");
    const std::string msg = message_of([] { ClContext cl; });
    EXPECT_NE(msg.find("no OpenCL device matches OCULAR_CL_DEVICE='no-such-device-xyz'"), std::string::npos) << msg;
    EXPECT_NE(msg.find(all.front().name), std::string::npos) << "lists the devices: " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
    std::string why;
    EXPECT_FALSE(ClContext::available(&why));
    EXPECT_EQ(why, msg);
  }
  {
    // An index past the matching devices.
    ScopedEnv env("OCULAR_CL_DEVICE", "cpu:99");
    const std::string msg = message_of([] { ClContext cl; });
    EXPECT_NE(msg.find("'cpu:99'"), std::string::npos) << msg;
  }
}

TEST(ClContextProgram, TrivialKernelRoundTrip) {
  REQUIRE_CL();
  ClContext cl;
  const std::string src = R"(
    kernel void add_value(global uint* a, uint n) {
      size_t i = get_global_id(0);
      if (i < n) a[i] = a[i] * 2u + VALUE;
    })";
  cl::Program p = build_program_from_source(cl, src, "round_trip.cl", "-DVALUE=7u");
  cl::Kernel k = make_kernel(p, "add_value");
  std::vector<cl_uint> host(1000);
  for (size_t i = 0; i < host.size(); ++i) host[i] = cl_uint(i);
  cl::Buffer buf(cl.context(), CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, host.size() * sizeof(cl_uint), host.data());
  k.setArg(0, buf);
  k.setArg(1, cl_uint(host.size()));
  cl.queue().enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(1024));
  std::vector<cl_uint> back(host.size());
  cl.queue().enqueueReadBuffer(buf, CL_TRUE, 0, back.size() * sizeof(cl_uint), back.data());
  for (size_t i = 0; i < back.size(); ++i) ASSERT_EQ(back[i], 2 * i + 7) << i;
  EXPECT_THROW(make_kernel(p, "no_such_kernel"), DeviceError);
}

TEST(ClContextProgram, BrokenSourceShowsBuildLog) {
  REQUIRE_CL();
  ClContext cl;
  const std::string broken = "kernel void k(global int* a) { a[0] = undeclared_identifier_q7; }\n";
  const std::string msg = message_of([&] { build_program_from_source(cl, broken, "test_broken.cl"); });
  const std::string first_line = msg.substr(0, msg.find('\n'));
  EXPECT_NE(first_line.find("OpenCL build of 'test_broken.cl'"), std::string::npos) << msg;
  EXPECT_NE(first_line.find("CL_BUILD_PROGRAM_FAILURE"), std::string::npos) << msg;
  EXPECT_NE(first_line.find(cl.device_name()), std::string::npos) << msg;
  // The compiler's own error, from the device's build log, on the following lines.
  EXPECT_NE(msg.find("undeclared_identifier_q7", first_line.size()), std::string::npos) << msg;
}

TEST(ClContextProgram, OpenCl20FeaturesAreRejected) {
  REQUIRE_CL();
  ClContext cl;
  // Built as OpenCL C 1.2: the generic address space (2.0) does not exist.
  const std::string src = "kernel void k(global int* a) { generic int* p = a; p[0] = 1; }\n";
  EXPECT_THROW(build_program_from_source(cl, src, "cl20.cl"), DeviceError);
}

TEST(ClContextProgram, EmbeddedFilesAreCachedPerOptions) {
  REQUIRE_CL();
  ClContext cl;
  EXPECT_EQ(cl.program_builds(), 0);
  cl::Program a = build_program(cl, "ao_volume.cl");
  cl::Program b = build_program(cl, "ao_volume.cl");
  EXPECT_EQ(a(), b());
  EXPECT_EQ(cl.program_builds(), 1);
  cl::Program c = build_program(cl, "ao_volume.cl", "-DOCULAR_TEST_OPTION=1");
  EXPECT_NE(a(), c());
  EXPECT_EQ(cl.program_builds(), 2);
  make_kernel(a, "ao_splat_spheres");
  // Another context builds its own.
  ClContext other;
  build_program(other, "ao_volume.cl");
  EXPECT_EQ(other.program_builds(), 1);
  EXPECT_EQ(cl.program_builds(), 2);
}

TEST(ClContextProgram, UnknownFileNamesKnownOnes) {
  REQUIRE_CL();
  ClContext cl;
  const std::string msg = message_of([&] { build_program(cl, "no_such_kernel.cl"); });
  EXPECT_NE(msg.find("no_such_kernel.cl"), std::string::npos) << msg;
  EXPECT_NE(msg.find("ao_volume.cl"), std::string::npos) << msg;
}
