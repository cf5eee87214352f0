#include "render/gl_loader.h"

#include <glad/gl.h>

#include <string>

namespace pronk::render {

int load_gl(GetProcAddress get_proc) {
  if (get_proc == nullptr) throw RenderError("no get-proc-address function was given to the GL loader");
  const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(get_proc));
  if (version == 0) throw RenderError("could not load the OpenGL functions of the current context");
  const int major = GLAD_VERSION_MAJOR(version), minor = GLAD_VERSION_MINOR(version);
  if (major * 10 + minor < 33)
    throw RenderError("the OpenGL context is version " + std::to_string(major) + "." + std::to_string(minor) +
                      ", pronk needs 3.3 core or newer");
  return major * 10 + minor;
}

static std::string gl_string(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

std::string gl_version_string() { return gl_string(GL_VERSION); }
std::string gl_renderer_string() { return gl_string(GL_RENDERER); }

}  // namespace pronk::render
