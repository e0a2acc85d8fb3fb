// A headless OpenGL 4.5 core context through EGL, without a window or a pbuffer where
// the driver allows it. Displays are tried in this order: the Mesa surfaceless platform
// (llvmpipe, CI), the EGL device platform (NVIDIA headless), eglGetDisplay(DEFAULT).
// A software rasterizer is used only when no hardware display gives a context (on NVIDIA
// machines with Mesa installed, surfaceless Mesa would give llvmpipe);
// OCULAR_EGL_PLATFORM=surfaceless|device|default forces one path.
// Failures throw DeviceError with one line: no EGL display, eglInitialize failure, or no
// GL 4.5 core context (naming the version that was obtained, if any).
#pragma once
#include <string>

namespace ocular::rt {

class EglContext {
 public:
  EglContext();   // creates the context and makes it current on the calling thread
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  // Whether a context can be created here; `why` gets the reason when not. The probe
  // creates (and destroys) a context once per process; the answer is cached.
  static bool available(std::string* why = nullptr);

  // Makes this context current on the calling thread (GL contexts are per thread, and
  // several renderers may live in one process).
  void make_current() const;

  const std::string& renderer() const { return renderer_; }   // GL_RENDERER
  const std::string& version() const { return version_; }     // GL_VERSION
  const std::string& platform() const { return platform_; }   // which EGL display path worked

 private:
  void* display_ = nullptr;   // EGLDisplay
  void* context_ = nullptr;   // EGLContext
  void* surface_ = nullptr;   // EGLSurface: a 1x1 pbuffer only where surfaceless is missing
  std::string renderer_, version_, platform_;
};

}  // namespace ocular::rt
