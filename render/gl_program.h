#pragma once
// Small RAII wrappers for GL objects used inside pronk_render (not a public header:
// it includes the GL loader).
#include <glad/gl.h>

#include <Eigen/Core>
#include <string>

namespace pronk::render {

// A linked vertex + fragment shader program. Throws RenderError with the compiler log.
class GlProgram {
 public:
  GlProgram() = default;
  GlProgram(const char* name, const char* vertex_source, const char* fragment_source);
  ~GlProgram();
  GlProgram(GlProgram&& o) noexcept : id_(o.id_) { o.id_ = 0; }
  GlProgram& operator=(GlProgram&& o) noexcept;
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  GLuint id() const { return id_; }
  void use() const { glUseProgram(id_); }
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }
  void set(const char* name, const Eigen::Matrix4f& m) const { glUniformMatrix4fv(uniform(name), 1, GL_FALSE, m.data()); }
  void set(const char* name, const Eigen::Matrix3f& m) const { glUniformMatrix3fv(uniform(name), 1, GL_FALSE, m.data()); }
  void set(const char* name, const Eigen::Vector3f& v) const { glUniform3fv(uniform(name), 1, v.data()); }
  void set(const char* name, const Eigen::Vector4f& v) const { glUniform4fv(uniform(name), 1, v.data()); }
  void set(const char* name, float v) const { glUniform1f(uniform(name), v); }
  void set(const char* name, int v) const { glUniform1i(uniform(name), v); }

 private:
  GLuint id_ = 0;
};

}  // namespace pronk::render
