#pragma once
// libav* error codes as text, for RenderError messages. Internal to pronk_render.
extern "C" {
#include <libavutil/error.h>
}
#include <string>

namespace pronk::render {

inline std::string av_error_text(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

}  // namespace pronk::render
