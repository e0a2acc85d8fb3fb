#include "gpu/compute/cl_context.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "common/base/error.h"

namespace ocular::rt {

std::string cl_error_name(cl_int code) {
  const char* n = nullptr;
  switch (code) {
#define OCULAR_CL_CODE(c) case c: n = #c; break;
    OCULAR_CL_CODE(CL_SUCCESS)
    OCULAR_CL_CODE(CL_DEVICE_NOT_FOUND)
    OCULAR_CL_CODE(CL_DEVICE_NOT_AVAILABLE)
    OCULAR_CL_CODE(CL_COMPILER_NOT_AVAILABLE)
    OCULAR_CL_CODE(CL_MEM_OBJECT_ALLOCATION_FAILURE)
    OCULAR_CL_CODE(CL_OUT_OF_RESOURCES)
    OCULAR_CL_CODE(CL_OUT_OF_HOST_MEMORY)
    OCULAR_CL_CODE(CL_PROFILING_INFO_NOT_AVAILABLE)
    OCULAR_CL_CODE(CL_MEM_COPY_OVERLAP)
    OCULAR_CL_CODE(CL_IMAGE_FORMAT_MISMATCH)
    OCULAR_CL_CODE(CL_IMAGE_FORMAT_NOT_SUPPORTED)
    OCULAR_CL_CODE(CL_BUILD_PROGRAM_FAILURE)
    OCULAR_CL_CODE(CL_MAP_FAILURE)
    OCULAR_CL_CODE(CL_MISALIGNED_SUB_BUFFER_OFFSET)
    OCULAR_CL_CODE(CL_EXEC_STATUS_ERROR_FOR_EVENTS_IN_WAIT_LIST)
    OCULAR_CL_CODE(CL_COMPILE_PROGRAM_FAILURE)
    OCULAR_CL_CODE(CL_LINKER_NOT_AVAILABLE)
    OCULAR_CL_CODE(CL_LINK_PROGRAM_FAILURE)
    OCULAR_CL_CODE(CL_DEVICE_PARTITION_FAILED)
    OCULAR_CL_CODE(CL_KERNEL_ARG_INFO_NOT_AVAILABLE)
    OCULAR_CL_CODE(CL_INVALID_VALUE)
    OCULAR_CL_CODE(CL_INVALID_DEVICE_TYPE)
    OCULAR_CL_CODE(CL_INVALID_PLATFORM)
    OCULAR_CL_CODE(CL_INVALID_DEVICE)
    OCULAR_CL_CODE(CL_INVALID_CONTEXT)
    OCULAR_CL_CODE(CL_INVALID_QUEUE_PROPERTIES)
    OCULAR_CL_CODE(CL_INVALID_COMMAND_QUEUE)
    OCULAR_CL_CODE(CL_INVALID_HOST_PTR)
    OCULAR_CL_CODE(CL_INVALID_MEM_OBJECT)
    OCULAR_CL_CODE(CL_INVALID_IMAGE_FORMAT_DESCRIPTOR)
    OCULAR_CL_CODE(CL_INVALID_IMAGE_SIZE)
    OCULAR_CL_CODE(CL_INVALID_SAMPLER)
    OCULAR_CL_CODE(CL_INVALID_BINARY)
    OCULAR_CL_CODE(CL_INVALID_BUILD_OPTIONS)
    OCULAR_CL_CODE(CL_INVALID_PROGRAM)
    OCULAR_CL_CODE(CL_INVALID_PROGRAM_EXECUTABLE)
    OCULAR_CL_CODE(CL_INVALID_KERNEL_NAME)
    OCULAR_CL_CODE(CL_INVALID_KERNEL_DEFINITION)
    OCULAR_CL_CODE(CL_INVALID_KERNEL)
    OCULAR_CL_CODE(CL_INVALID_ARG_INDEX)
    OCULAR_CL_CODE(CL_INVALID_ARG_VALUE)
    OCULAR_CL_CODE(CL_INVALID_ARG_SIZE)
    OCULAR_CL_CODE(CL_INVALID_KERNEL_ARGS)
    OCULAR_CL_CODE(CL_INVALID_WORK_DIMENSION)
    OCULAR_CL_CODE(CL_INVALID_WORK_GROUP_SIZE)
    OCULAR_CL_CODE(CL_INVALID_WORK_ITEM_SIZE)
    OCULAR_CL_CODE(CL_INVALID_GLOBAL_OFFSET)
    OCULAR_CL_CODE(CL_INVALID_EVENT_WAIT_LIST)
    OCULAR_CL_CODE(CL_INVALID_EVENT)
    OCULAR_CL_CODE(CL_INVALID_OPERATION)
    OCULAR_CL_CODE(CL_INVALID_GL_OBJECT)
    OCULAR_CL_CODE(CL_INVALID_BUFFER_SIZE)
    OCULAR_CL_CODE(CL_INVALID_MIP_LEVEL)
    OCULAR_CL_CODE(CL_INVALID_GLOBAL_WORK_SIZE)
    OCULAR_CL_CODE(CL_INVALID_PROPERTY)
    OCULAR_CL_CODE(CL_INVALID_IMAGE_DESCRIPTOR)
    OCULAR_CL_CODE(CL_INVALID_COMPILER_OPTIONS)
    OCULAR_CL_CODE(CL_INVALID_LINKER_OPTIONS)
    OCULAR_CL_CODE(CL_INVALID_DEVICE_PARTITION_COUNT)
#undef OCULAR_CL_CODE
    case -1001: n = "CL_PLATFORM_NOT_FOUND_KHR"; break;
    default: break;
  }
  if (!n) return "CL error " + std::to_string(code);
  return std::string(n) + " (" + std::to_string(code) + ")";
}

std::string ClDeviceInfo::label() const {
  return platform + " / " + name + (gpu ? " (gpu)" : cpu ? " (cpu)" : " (other)");
}

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// Strings from clGet*Info may carry a trailing NUL or blanks.
std::string clean(std::string s) {
  while (!s.empty() && (s.back() == '\0' || std::isspace(static_cast<unsigned char>(s.back()))))
    s.pop_back();
  return s;
}

struct Candidate {
  cl::Platform platform;
  cl::Device device;
  ClDeviceInfo info;
};

// Throws DeviceError when there is no platform at all.
std::vector<Candidate> enumerate() {
  std::vector<cl::Platform> platforms;
  try {
    cl::Platform::get(&platforms);
  } catch (const cl::Error&) {
    platforms.clear();  // CL_PLATFORM_NOT_FOUND_KHR from the ICD loader
  }
  if (platforms.empty())
    throw DeviceError("no OpenCL platform found (is an ICD such as pocl-opencl-icd installed?)");
  std::vector<Candidate> out;
  for (const auto& p : platforms) {
    std::vector<cl::Device> devices;
    try {
      p.getDevices(CL_DEVICE_TYPE_ALL, &devices);
    } catch (const cl::Error&) {
      continue;  // CL_DEVICE_NOT_FOUND: a platform without devices
    }
    std::string pname = clean(p.getInfo<CL_PLATFORM_NAME>());
    for (const auto& d : devices) {
      Candidate c{p, d, {}};
      c.info.platform = pname;
      c.info.name = clean(d.getInfo<CL_DEVICE_NAME>());
      c.info.gpu = (d.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_GPU) != 0;
      c.info.cpu = (d.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_CPU) != 0;
      out.push_back(std::move(c));
    }
  }
  return out;
}

std::string device_list(const std::vector<Candidate>& all) {
  if (all.empty()) return "no devices on any platform";
  std::string s = "devices: ";
  for (size_t i = 0; i < all.size(); ++i) s += (i ? "; " : "") + all[i].info.label();
  return s;
}

// The device `selector` names (syntax in cl_context.h); throws DeviceError. `source`
// names where the selector came from, for the message.
Candidate select(const std::string& selector_in, const char* source) {
  std::vector<Candidate> all = enumerate();
  std::string selector = lower(trim(selector_in));
  if (selector.empty()) {
    for (const auto& c : all)
      if (c.info.gpu) return c;
    for (const auto& c : all)
      if (c.info.cpu) return c;
    throw DeviceError("no OpenCL GPU or CPU device (" + device_list(all) + ")");
  }
  std::string what = selector;
  long index = 0;
  size_t colon = selector.rfind(':');
  if (colon != std::string::npos && colon + 1 < selector.size() &&
      std::all_of(selector.begin() + long(colon) + 1, selector.end(), ::isdigit)) {
    index = std::strtol(selector.c_str() + colon + 1, nullptr, 10);
    what = trim(selector.substr(0, colon));
  }
  std::vector<const Candidate*> matches;
  for (const auto& c : all) {
    bool m = what == "gpu"   ? c.info.gpu
             : what == "cpu" ? c.info.cpu
                             : (lower(c.info.platform).find(what) != std::string::npos ||
                                lower(c.info.name).find(what) != std::string::npos);
    if (m) matches.push_back(&c);
  }
  if (index >= long(matches.size())) {
    std::string count = what == selector ? std::string()
                                         : std::to_string(matches.size()) + " match '" + what + "'; ";
    throw DeviceError(std::string("no OpenCL device matches ") + source + "='" + trim(selector_in) + "' (" + count +
                      device_list(all) + ")");
  }
  return *matches[size_t(index)];
}

std::string env_selector() {
  const char* v = std::getenv("OCULAR_CL_DEVICE");
  return v ? std::string(v) : std::string();
}

}  // namespace

std::vector<ClDeviceInfo> list_cl_devices() {
  std::vector<ClDeviceInfo> out;
  try {
    for (auto& c : enumerate()) out.push_back(c.info);
  } catch (const DeviceError&) {
  }
  return out;
}

ClContext::ClContext() { init(env_selector(), "OCULAR_CL_DEVICE"); }
ClContext::ClContext(const std::string& selector) { init(selector, "device selector"); }

bool ClContext::available(std::string* why) {
  try {
    Candidate c = select(env_selector(), "OCULAR_CL_DEVICE");
    if (why) *why = c.info.label();
    return true;
  } catch (const std::exception& e) {
    if (why) *why = e.what();
    return false;
  }
}

void ClContext::init(const std::string& selector, const char* source) {
  Candidate c = select(selector, source);
  platform_ = c.platform;
  device_ = c.device;
  is_gpu_ = c.info.gpu;
  platform_name_ = c.info.platform;
  device_name_ = c.info.name;
  try {
    device_vendor_ = clean(device_.getInfo<CL_DEVICE_VENDOR>());
    device_version_ = clean(device_.getInfo<CL_DEVICE_VERSION>());
    driver_version_ = clean(device_.getInfo<CL_DRIVER_VERSION>());
    max_work_group_size_ = device_.getInfo<CL_DEVICE_MAX_WORK_GROUP_SIZE>();
    profiling_ = (device_.getInfo<CL_DEVICE_QUEUE_PROPERTIES>() & CL_QUEUE_PROFILING_ENABLE) != 0;
  } catch (const cl::Error& e) {
    throw DeviceError("OpenCL: querying device '" + device_name_ + "' failed: " + cl_error_name(e.err()));
  }
  try {
    cl_context_properties props[] = {CL_CONTEXT_PLATFORM,
                                     reinterpret_cast<cl_context_properties>(platform_()), 0};
    context_ = cl::Context(device_, props);
  } catch (const cl::Error& e) {
    throw DeviceError("OpenCL: creating a context on '" + device_name_ + "' failed: " + cl_error_name(e.err()));
  }
  try {
    queue_ = cl::CommandQueue(context_, device_, profiling_ ? CL_QUEUE_PROFILING_ENABLE : 0);
  } catch (const cl::Error& e) {
    throw DeviceError("OpenCL: creating a command queue on '" + device_name_ + "' failed: " +
                      cl_error_name(e.err()));
  }
}

std::string ClContext::describe() const {
  return device_name_ + " (" + (is_gpu_ ? "GPU" : "CPU") + ", " + device_version_ + ", " + platform_name_ +
         ", driver " + driver_version_ + ")";
}

int ClContext::program_builds() const {
  std::lock_guard<std::mutex> lock(cache_mutex_);
  return program_builds_;
}

}  // namespace ocular::rt
