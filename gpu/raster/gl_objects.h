// OpenGL 4.5 core entry points (GLVND's libOpenGL exports them all: no loader) and
// move-only RAII handles for the objects the real-time backend creates with the
// direct-state-access API. Every handle needs a current context when it is created
// and destroyed (RtRenderer keeps its context current while it owns them).
#pragma once
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>

#include <string>
#include <utility>

#include "common/base/error.h"

namespace ocular::rt {

// Throws DeviceError naming `what` when the GL error flag is set (and clears it).
inline void gl_check(const char* what) {
  GLenum e = glGetError();
  if (e == GL_NO_ERROR) return;
  while (glGetError() != GL_NO_ERROR) {
  }
  const char* name = "unknown";
  switch (e) {
    case GL_INVALID_ENUM: name = "GL_INVALID_ENUM"; break;
    case GL_INVALID_VALUE: name = "GL_INVALID_VALUE"; break;
    case GL_INVALID_OPERATION: name = "GL_INVALID_OPERATION"; break;
    case GL_INVALID_FRAMEBUFFER_OPERATION: name = "GL_INVALID_FRAMEBUFFER_OPERATION"; break;
    case GL_OUT_OF_MEMORY: name = "GL_OUT_OF_MEMORY"; break;
    default: break;
  }
  throw DeviceError(std::string("GL: ") + name + " in " + what);
}

// One GL name and the function that deletes it.
template <void (*Delete)(GLuint)>
class GlHandle {
 public:
  GlHandle() = default;
  explicit GlHandle(GLuint id) : id_(id) {}
  ~GlHandle() { reset(); }
  GlHandle(GlHandle&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  GlHandle& operator=(GlHandle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  GlHandle(const GlHandle&) = delete;
  GlHandle& operator=(const GlHandle&) = delete;

  GLuint get() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void reset() {
    if (id_) Delete(id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

namespace detail {
inline void delete_buffer(GLuint id) { glDeleteBuffers(1, &id); }
inline void delete_texture(GLuint id) { glDeleteTextures(1, &id); }
inline void delete_framebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
inline void delete_vertex_array(GLuint id) { glDeleteVertexArrays(1, &id); }
inline void delete_program(GLuint id) { glDeleteProgram(id); }
inline void delete_shader(GLuint id) { glDeleteShader(id); }
}  // namespace detail

using GlBuffer = GlHandle<detail::delete_buffer>;
using GlTexture = GlHandle<detail::delete_texture>;
using GlFramebuffer = GlHandle<detail::delete_framebuffer>;
using GlVertexArray = GlHandle<detail::delete_vertex_array>;
using GlProgramName = GlHandle<detail::delete_program>;
using GlShaderName = GlHandle<detail::delete_shader>;

inline GlBuffer make_buffer() {
  GLuint id = 0;
  glCreateBuffers(1, &id);
  return GlBuffer(id);
}
inline GlTexture make_texture(GLenum target) {
  GLuint id = 0;
  glCreateTextures(target, 1, &id);
  return GlTexture(id);
}
inline GlFramebuffer make_framebuffer() {
  GLuint id = 0;
  glCreateFramebuffers(1, &id);
  return GlFramebuffer(id);
}
inline GlVertexArray make_vertex_array() {
  GLuint id = 0;
  glCreateVertexArrays(1, &id);
  return GlVertexArray(id);
}

// A 2D texture with immutable storage and nearest filtering (G-buffer targets are read
// with texelFetch only).
inline GlTexture make_texture_2d(GLenum internal_format, int width, int height) {
  GlTexture t = make_texture(GL_TEXTURE_2D);
  glTextureStorage2D(t.get(), 1, internal_format, width, height);
  glTextureParameteri(t.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(t.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureParameteri(t.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(t.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

// Buffer data replaced in place when it fits, reallocated (grown) when it does not.
class GlStorageBuffer {
 public:
  void upload(const void* data, size_t bytes) {
    if (!buffer_) buffer_ = make_buffer();
    const size_t need = bytes > 0 ? bytes : 16;  // a zero-sized SSBO binding is an error
    if (need > capacity_) {
      glNamedBufferData(buffer_.get(), GLsizeiptr(need), nullptr, GL_DYNAMIC_DRAW);
      capacity_ = need;
    }
    if (bytes > 0) glNamedBufferSubData(buffer_.get(), 0, GLsizeiptr(bytes), data);
  }
  void bind_storage(GLuint binding) const { glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, buffer_.get()); }
  void bind_uniform(GLuint binding) const { glBindBufferBase(GL_UNIFORM_BUFFER, binding, buffer_.get()); }
  GLuint get() const { return buffer_.get(); }

 private:
  GlBuffer buffer_;
  size_t capacity_ = 0;
};

}  // namespace ocular::rt
