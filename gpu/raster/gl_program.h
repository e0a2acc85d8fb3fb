// A linked GLSL program built from embedded shader sources (gpu/raster/shaders/*.glsl, looked
// up with shader_source()). Compile and link failures throw DeviceError whose first
// line says which shader or program failed, followed by the driver's info log.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "gpu/raster/gl_objects.h"

namespace ocular::rt {

struct ShaderStage {
  GLenum type;        // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_COMPUTE_SHADER, ...
  std::string name;   // embedded source name, e.g. "sphere_glyph_fs.glsl"
};

class GlProgram {
 public:
  GlProgram() = default;
  explicit GlProgram(const std::vector<ShaderStage>& stages);
  GlProgram(const std::string& vertex_name, const std::string& fragment_name)
      : GlProgram({{GL_VERTEX_SHADER, vertex_name}, {GL_FRAGMENT_SHADER, fragment_name}}) {}

  GLuint id() const { return program_.get(); }
  explicit operator bool() const { return bool(program_); }
  void use() const { glUseProgram(program_.get()); }
  const std::string& label() const { return label_; }

  // Uniform location (cached); -1 when the linker removed or never had it.
  GLint location(const std::string& name) const;
  void set(const std::string& name, int v) const;
  void set(const std::string& name, float v) const;
  void set(const std::string& name, float x, float y) const;
  void set(const std::string& name, float x, float y, float z) const;
  void set(const std::string& name, float x, float y, float z, float w) const;
  void set(const std::string& name, int x, int y, int z) const;
  void set_array(const std::string& name, const float* v, int count) const;

 private:
  GlProgramName program_;
  std::string label_;
  mutable std::map<std::string, GLint> locations_;
};

// Compiles one stage; exposed for tests of the error path (DeviceError on failure).
GlShaderName compile_shader(GLenum type, const std::string& label, const std::string& source);

}  // namespace ocular::rt
