#include "render/image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <memory>

#include "render/atomic_file.h"

namespace pronk::render {

void write_png(const Image& image, const std::filesystem::path& path) {
  if (image.empty() || image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    throw RenderError("cannot write " + path.string() + ": the image is empty or malformed");
  AtomicFile file(path);
  if (!stbi_write_png(file.temp_path().c_str(), image.width, image.height, 3, image.rgb.data(), image.width * 3))
    throw RenderError("could not write the PNG file " + path.string());
  file.commit();
}

Image read_png(const std::filesystem::path& path) {
  int w = 0, h = 0, channels = 0;
  std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load(path.c_str(), &w, &h, &channels, 3), stbi_image_free);
  if (!data) throw RenderError("could not read the image " + path.string() + ": " + stbi_failure_reason());
  Image image(w, h);
  std::copy(data.get(), data.get() + image.rgb.size(), image.rgb.begin());
  return image;
}

}  // namespace pronk::render
