// Texture images for the readers (texels.hpp).

#include "texels.hpp"

#include <cstring>
#include <limits>

#include <tiny_gltf.h>

#include "../text.hpp"

namespace qmcrad::scene::detail {

std::shared_ptr<const TexelImage> texel_image(int width, int height, int components, int bits, const unsigned char* data,
                                              std::size_t size, std::string encoded) {
  if (width <= 0 || height <= 0 || components < 1 || components > 4 || (bits != 8 && bits != 16)) return nullptr;
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const std::size_t bytes = static_cast<std::size_t>(bits / 8);
  if (n > std::numeric_limits<std::size_t>::max() / (4 * bytes) || size < n * static_cast<std::size_t>(components) * bytes)
    return nullptr;
  auto img = std::make_shared<TexelImage>();
  img->width = static_cast<std::uint32_t>(width);
  img->height = static_cast<std::uint32_t>(height);
  img->rgba.resize(4 * n);
  img->mime_type = image_mime_type(encoded);
  if (!img->mime_type.empty()) img->encoded = std::move(encoded);
  auto value = [&](std::size_t k) -> std::uint8_t {  // component k of the buffer, as 8 bits
    if (bytes == 1) return data[k];
    std::uint16_t v = 0;  // stb_image's 16-bit values, in the machine's byte order
    std::memcpy(&v, data + 2 * k, 2);
    return static_cast<std::uint8_t>((unsigned{v} + 128) / 257);
  };
  const auto c = static_cast<std::size_t>(components);
  for (std::size_t p = 0; p < n; ++p) {
    std::uint8_t* out = img->rgba.data() + 4 * p;
    const std::size_t at = p * c;
    if (c <= 2) {
      out[0] = out[1] = out[2] = value(at);
      out[3] = c == 2 ? value(at + 1) : 255;
    } else {
      out[0] = value(at), out[1] = value(at + 1), out[2] = value(at + 2);
      out[3] = c == 4 ? value(at + 3) : 255;
    }
  }
  return img;
}

std::shared_ptr<const TexelImage> read_texel_image(const std::string& path, const Location& where) {
  std::string content;
  try {
    content = read_file(path);
  } catch (const SceneError& e) {
    throw unreadable(where, "texture image '" + path + "': " + e.what());
  }
  if (content.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw unreadable(where, "texture image '" + path + "' is over 2 GiB");
  tinygltf::Image image;
  std::string err, warn;
  const bool ok = tinygltf::LoadImageData(&image, 0, &err, &warn, 0, 0, reinterpret_cast<const unsigned char*>(content.data()),
                                          static_cast<int>(content.size()), nullptr);
  std::shared_ptr<const TexelImage> img =
      ok ? texel_image(image.width, image.height, image.component, image.bits, image.image.data(), image.image.size(), content)
         : nullptr;
  if (!img)
    throw unreadable(where, "texture image '" + path + "' cannot be decoded (PNG, JPEG, BMP, TGA, GIF, HDR, PSD, PNM are read)");
  return img;
}

}  // namespace qmcrad::scene::detail
