// The OpenCL side of the real-time backend: one platform, one device, one context and
// one in-order command queue (profiling enabled where the device supports it).
//
// Device choice. The environment variable OCULAR_CL_DEVICE overrides the default:
//   gpu | cpu            the first device of that type on any platform
//   <text>               the first device whose platform or device name contains <text>
//                        (case-insensitive), e.g. "pocl", "nvidia", "pthread"
//   <any of these>:N     the N-th (0-based) matching device instead of the first
// Default: the first GPU device on any platform, else the first CPU device.
//
// Failures are ocular::DeviceError with one-line messages (no platform, no matching
// device (listing those that exist), context or queue creation with the CL error name).
#pragma once
#include <CL/opencl.hpp>

#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace ocular::rt {

// "CL_OUT_OF_RESOURCES (-5)"; "CL error -1234" for codes it does not know.
std::string cl_error_name(cl_int code);

// One line per device: what list_cl_devices() and the selector's messages show.
struct ClDeviceInfo {
  std::string platform;   // CL_PLATFORM_NAME
  std::string name;       // CL_DEVICE_NAME
  bool gpu = false;       // CL_DEVICE_TYPE_GPU
  bool cpu = false;       // CL_DEVICE_TYPE_CPU
  std::string label() const;  // "Portable Computing Language / pthread-... (cpu)"
};

// Every device of every platform, in enumeration order; empty when there is no platform.
std::vector<ClDeviceInfo> list_cl_devices();

class ClContext {
 public:
  // The device named by OCULAR_CL_DEVICE when set (and not empty), else the default.
  ClContext();
  // The device named by `selector` (syntax above; "" = the default choice), ignoring
  // OCULAR_CL_DEVICE.
  explicit ClContext(const std::string& selector);
  ClContext(const ClContext&) = delete;
  ClContext& operator=(const ClContext&) = delete;

  // Whether ClContext() would find its device; never throws. `why` (optional) gets the
  // reason when it would not, or the device's describe()-style label when it would.
  static bool available(std::string* why = nullptr);

  const cl::Platform& platform() const { return platform_; }
  const cl::Device& device() const { return device_; }
  const cl::Context& context() const { return context_; }
  // The in-order queue. Commands on it are not const operations on the context, but the
  // queue is shared by everything that holds a const ClContext&.
  cl::CommandQueue& queue() const { return queue_; }

  const std::string& platform_name() const { return platform_name_; }
  const std::string& device_name() const { return device_name_; }
  const std::string& device_vendor() const { return device_vendor_; }
  const std::string& device_version() const { return device_version_; }  // "OpenCL 1.2 ..."
  const std::string& driver_version() const { return driver_version_; }
  bool is_gpu() const { return is_gpu_; }
  bool profiling() const { return profiling_; }   // queue has CL_QUEUE_PROFILING_ENABLE
  size_t max_work_group_size() const { return max_work_group_size_; }
  // One line for stats and logs (RtStats::cl_device): "<device> (CPU|GPU, <device
  // version>, <platform>, driver <driver version>)".
  std::string describe() const;

  // Programs built for this context, by (file, options): see gpu/compute/cl_program.h.
  int program_builds() const;

 private:
  void init(const std::string& selector, const char* source);

  cl::Platform platform_;
  cl::Device device_;
  cl::Context context_;
  mutable cl::CommandQueue queue_;
  std::string platform_name_, device_name_, device_vendor_, device_version_, driver_version_;
  bool is_gpu_ = false;
  bool profiling_ = false;
  size_t max_work_group_size_ = 1;

  // Cache of build_program(); guarded by cache_mutex_.
  friend class ClProgramCacheAccess;
  mutable std::mutex cache_mutex_;
  mutable std::map<std::string, cl::Program> program_cache_;
  mutable int program_builds_ = 0;
};

}  // namespace ocular::rt
