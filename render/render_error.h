#pragma once
// RenderError: what every pronk_render function throws when it cannot do its job (no
// GL context, a shader that does not compile, a file that cannot be written...). The
// message is one sentence meant for the user.
#include <stdexcept>

namespace pronk::render {

struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace pronk::render
