#include "gpu/raster/egl_context.h"

// No X11 headers: they define macros (None, Bool, Status) that collide with C++ names.
#define EGL_NO_X11 1
#define MESA_EGL_NO_X11_HEADERS 1
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <vector>

#include "common/base/error.h"
#include "gpu/raster/gl_objects.h"

namespace ocular::rt {

namespace {

const char* egl_error_name(EGLint e) {
  switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: return "unknown EGL error";
  }
}

std::string last_egl_error() { return egl_error_name(eglGetError()); }

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    const bool starts = p == list || p[-1] == ' ';
    const bool ends = p[n] == '\0' || p[n] == ' ';
    if (starts && ends) return true;
  }
  return false;
}

// eglInitialize is not reference counted by EGL: one eglTerminate ends the display for
// every context on it. Several renderers may share a display, so count here.
std::mutex g_display_mutex;
std::map<EGLDisplay, int> g_display_users;

void retain_display(EGLDisplay d) {
  std::lock_guard<std::mutex> lock(g_display_mutex);
  ++g_display_users[d];
}

void release_display(EGLDisplay d) {
  std::lock_guard<std::mutex> lock(g_display_mutex);
  auto it = g_display_users.find(d);
  if (it == g_display_users.end()) return;
  if (--it->second == 0) {
    g_display_users.erase(it);
    eglTerminate(d);
  }
}

struct Candidate {
  EGLDisplay display;
  std::string platform;
};

// Every display this machine offers, in the order of preference of the header.
std::vector<Candidate> candidate_displays() {
  std::vector<Candidate> out;
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display && has_extension(client, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY) out.push_back({d, "surfaceless Mesa"});
  }
  auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (get_platform_display && query_devices && has_extension(client, "EGL_EXT_platform_device")) {
    EGLDeviceEXT devices[16];
    EGLint n = 0;
    if (query_devices(16, devices, &n)) {
      for (EGLint i = 0; i < n; ++i) {
        EGLDisplay d = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (d != EGL_NO_DISPLAY) out.push_back({d, "EGL device " + std::to_string(i)});
      }
    }
  }
  EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (d != EGL_NO_DISPLAY) out.push_back({d, "default display"});
  return out;
}

bool is_software(const std::string& renderer) {
  for (const char* s : {"llvmpipe", "softpipe", "swrast", "SwiftShader"})
    if (renderer.find(s) != std::string::npos) return true;
  return false;
}

std::string gl_string(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

// A context of whatever version the driver gives by default, only to name that version
// in the error message when 4.5 core is refused.
std::string default_context_version(EGLDisplay d, EGLConfig config, EGLSurface surface) {
  EGLContext c = eglCreateContext(d, config, EGL_NO_CONTEXT, nullptr);
  if (c == EGL_NO_CONTEXT) return "none";
  std::string v = "unknown";
  if (eglMakeCurrent(d, surface, surface, c)) {
    v = gl_string(GL_VERSION);
    eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  eglDestroyContext(d, c);
  return v.empty() ? "unknown" : v;
}

}  // namespace

EglContext::EglContext() {
  std::vector<Candidate> candidates = candidate_displays();
  // OCULAR_EGL_PLATFORM=surfaceless|device|default restricts the choice to that path.
  const char* only = std::getenv("OCULAR_EGL_PLATFORM");
  if (only && *only) {
    const std::string want = std::string(only) == "surfaceless" ? "surfaceless"
                             : std::string(only) == "device"    ? "EGL device"
                                                                : "default";
    candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                    [&](const Candidate& c) { return c.platform.rfind(want, 0) != 0; }),
                     candidates.end());
  }
  if (candidates.empty())
    throw DeviceError("EGL: no display (tried surfaceless Mesa, the device platform and the default display)");
  struct Made {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    EGLSurface surface = EGL_NO_SURFACE;
    std::string platform, renderer, version;
  } fallback;
  auto destroy = [](Made& m) {
    eglMakeCurrent(m.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(m.display, m.context);
    if (m.surface != EGL_NO_SURFACE) eglDestroySurface(m.display, m.surface);
    release_display(m.display);
    m.context = EGL_NO_CONTEXT;
  };
  auto adopt = [this](const Made& m) {
    if (!eglMakeCurrent(m.display, m.surface, m.surface, m.context))
      throw DeviceError("EGL: eglMakeCurrent failed (" + last_egl_error() + ")");
    display_ = m.display;
    context_ = m.context;
    surface_ = m.surface;
    platform_ = m.platform;
    renderer_ = m.renderer;
    version_ = m.version;
  };
  std::string init_failures, context_failures;
  auto note = [](std::string* list, const std::string& what) { *list += (list->empty() ? "" : "; ") + what; };
  for (const Candidate& cand : candidates) {
    EGLDisplay d = cand.display;
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d, &major, &minor)) {
      note(&init_failures, cand.platform + ": " + last_egl_error());
      continue;
    }
    retain_display(d);
    const char* ext = eglQueryString(d, EGL_EXTENSIONS);
    const bool no_config = has_extension(ext, "EGL_KHR_no_config_context") ||
                           has_extension(ext, "EGL_MESA_configless_context");
    const bool surfaceless = has_extension(ext, "EGL_KHR_surfaceless_context");
    if (!eglBindAPI(EGL_OPENGL_API)) {
      note(&context_failures, cand.platform + ": eglBindAPI(OpenGL) " + last_egl_error());
      release_display(d);
      continue;
    }
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!no_config || !surfaceless) {
      const EGLint want[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      EGLint count = 0;
      if (!eglChooseConfig(d, want, &config, 1, &count) || count < 1) {
        note(&context_failures, cand.platform + ": no OpenGL pbuffer config");
        release_display(d);
        continue;
      }
    }
    EGLSurface surface = EGL_NO_SURFACE;
    if (!surfaceless) {
      const EGLint pb[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
      surface = eglCreatePbufferSurface(d, config, pb);
      if (surface == EGL_NO_SURFACE) {
        note(&context_failures, cand.platform + ": eglCreatePbufferSurface " + last_egl_error());
        release_display(d);
        continue;
      }
    }
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext c = eglCreateContext(d, config, EGL_NO_CONTEXT, attribs);
    std::string failure;
    if (c == EGL_NO_CONTEXT) {
      failure = "refused (" + last_egl_error() + "), default context gives " +
                default_context_version(d, config, surface);
    } else if (!eglMakeCurrent(d, surface, surface, c)) {
      failure = "eglMakeCurrent " + last_egl_error();
    } else {
      GLint gl_major = 0, gl_minor = 0, profile = 0;
      glGetIntegerv(GL_MAJOR_VERSION, &gl_major);
      glGetIntegerv(GL_MINOR_VERSION, &gl_minor);
      glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
      if (gl_major * 10 + gl_minor < 45 || !(profile & GL_CONTEXT_CORE_PROFILE_BIT))
        failure = "got " + gl_string(GL_VERSION);
    }
    if (failure.empty()) {
      Made m{d, c, surface, cand.platform, gl_string(GL_RENDERER), gl_string(GL_VERSION)};
      // A software rasterizer (Mesa surfaceless on a machine with an NVIDIA GPU gives
      // llvmpipe) is kept only until a hardware device answers.
      if (!is_software(m.renderer)) {
        if (fallback.context) destroy(fallback);
        adopt(m);
        return;
      }
      if (!fallback.context) {
        fallback = m;
      } else {
        destroy(m);
      }
      continue;
    }
    note(&context_failures, cand.platform + ": " + failure);
    if (c != EGL_NO_CONTEXT) {
      eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(d, c);
    }
    if (surface != EGL_NO_SURFACE) eglDestroySurface(d, surface);
    release_display(d);
  }
  if (fallback.context) {
    adopt(fallback);
    return;
  }
  if (!context_failures.empty()) throw DeviceError("EGL: no OpenGL 4.5 core context (" + context_failures + ")");
  throw DeviceError("EGL: eglInitialize failed (" + init_failures + ")");
}

EglContext::~EglContext() {
  if (!display_) return;
  EGLDisplay d = display_;
  if (eglGetCurrentContext() == context_) eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(d, context_);
  if (surface_) eglDestroySurface(d, surface_);
  release_display(d);
}

void EglContext::make_current() const {
  if (eglGetCurrentContext() == context_) return;
  if (!eglMakeCurrent(display_, surface_, surface_, context_))
    throw DeviceError("EGL: eglMakeCurrent failed (" + last_egl_error() + ")");
}

bool EglContext::available(std::string* why) {
  static std::once_flag once;
  static bool ok = false;
  static std::string reason;
  std::call_once(once, [] {
    try {
      EglContext probe;
      ok = true;
    } catch (const std::exception& e) {
      reason = e.what();
    }
  });
  if (!ok && why) *why = reason;
  return ok;
}

}  // namespace ocular::rt
