#include "gpu/raster/gl_program.h"

#include "common/base/error.h"
#include "gpu/embedded_sources.h"

namespace ocular::rt {

namespace {

const char* stage_name(GLenum type) {
  switch (type) {
    case GL_VERTEX_SHADER: return "vertex";
    case GL_FRAGMENT_SHADER: return "fragment";
    case GL_GEOMETRY_SHADER: return "geometry";
    case GL_COMPUTE_SHADER: return "compute";
    case GL_TESS_CONTROL_SHADER: return "tessellation control";
    case GL_TESS_EVALUATION_SHADER: return "tessellation evaluation";
    default: return "unknown";
  }
}

std::string shader_log(GLuint s) {
  GLint n = 0;
  glGetShaderiv(s, GL_INFO_LOG_LENGTH, &n);
  std::string log(size_t(n > 0 ? n : 0), '\0');
  if (n > 0) glGetShaderInfoLog(s, n, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

std::string program_log(GLuint p) {
  GLint n = 0;
  glGetProgramiv(p, GL_INFO_LOG_LENGTH, &n);
  std::string log(size_t(n > 0 ? n : 0), '\0');
  if (n > 0) glGetProgramInfoLog(p, n, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

}  // namespace

GlShaderName compile_shader(GLenum type, const std::string& label, const std::string& source) {
  GlShaderName s(glCreateShader(type));
  if (!s) throw DeviceError("GL: glCreateShader failed for " + label);
  const char* text = source.c_str();
  const GLint len = GLint(source.size());
  glShaderSource(s.get(), 1, &text, &len);
  glCompileShader(s.get());
  GLint ok = GL_FALSE;
  glGetShaderiv(s.get(), GL_COMPILE_STATUS, &ok);
  if (!ok)
    throw DeviceError("GL: cannot compile " + std::string(stage_name(type)) + " shader " + label + "\n" +
                      shader_log(s.get()));
  return s;
}

GlProgram::GlProgram(const std::vector<ShaderStage>& stages) {
  for (const ShaderStage& st : stages) label_ += (label_.empty() ? "" : " + ") + st.name;
  std::vector<GlShaderName> shaders;
  for (const ShaderStage& st : stages) {
    const std::string* src = shader_source(st.name);
    if (!src) throw DeviceError("GL: no embedded shader named " + st.name);
    shaders.push_back(compile_shader(st.type, st.name, *src));
  }
  program_ = GlProgramName(glCreateProgram());
  for (const GlShaderName& s : shaders) glAttachShader(program_.get(), s.get());
  glLinkProgram(program_.get());
  GLint ok = GL_FALSE;
  glGetProgramiv(program_.get(), GL_LINK_STATUS, &ok);
  for (const GlShaderName& s : shaders) glDetachShader(program_.get(), s.get());
  if (!ok) throw DeviceError("GL: cannot link program " + label_ + "\n" + program_log(program_.get()));
  gl_check(("linking " + label_).c_str());
}

GLint GlProgram::location(const std::string& name) const {
  auto it = locations_.find(name);
  if (it != locations_.end()) return it->second;
  GLint loc = glGetUniformLocation(program_.get(), name.c_str());
  locations_[name] = loc;
  return loc;
}

void GlProgram::set(const std::string& name, int v) const { glProgramUniform1i(id(), location(name), v); }
void GlProgram::set(const std::string& name, float v) const { glProgramUniform1f(id(), location(name), v); }
void GlProgram::set(const std::string& name, float x, float y) const {
  glProgramUniform2f(id(), location(name), x, y);
}
void GlProgram::set(const std::string& name, float x, float y, float z) const {
  glProgramUniform3f(id(), location(name), x, y, z);
}
void GlProgram::set(const std::string& name, float x, float y, float z, float w) const {
  glProgramUniform4f(id(), location(name), x, y, z, w);
}
void GlProgram::set(const std::string& name, int x, int y, int z) const {
  glProgramUniform3i(id(), location(name), x, y, z);
}
void GlProgram::set_array(const std::string& name, const float* v, int count) const {
  glProgramUniform1fv(id(), location(name), count, v);
}

}  // namespace ocular::rt
