// Texture images for the readers (texels.hpp).

#include "texels.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

#include <tiny_gltf.h>

#include <webp/decode.h>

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
  auto value = [&](std::size_t k) -> std::uint16_t {  // component k of the buffer, at its own depth
    if (bytes == 1) return data[k];
    std::uint16_t v = 0;  // stb_image's 16-bit values, in the machine's byte order
    std::memcpy(&v, data + 2 * k, 2);
    return v;
  };
  const std::uint16_t opaque = bytes == 1 ? 255 : 65535;
  std::vector<std::uint16_t> full(4 * n);
  const auto c = static_cast<std::size_t>(components);
  for (std::size_t p = 0; p < n; ++p) {
    std::uint16_t* out = full.data() + 4 * p;
    const std::size_t at = p * c;
    if (c <= 2) {
      out[0] = out[1] = out[2] = value(at);
      out[3] = c == 2 ? value(at + 1) : opaque;
    } else {
      out[0] = value(at), out[1] = value(at + 1), out[2] = value(at + 2);
      out[3] = c == 4 ? value(at + 3) : opaque;
    }
  }
  for (std::size_t k = 0; k < full.size(); ++k)
    img->rgba[k] = static_cast<std::uint8_t>(bytes == 1 ? full[k] : (unsigned{full[k]} + 128) / 257);
  if (bytes == 2) img->rgba16 = std::move(full);
  return img;
}

namespace {

bool is_webp(const unsigned char* bytes, int size) {
  return size >= 12 && std::memcmp(bytes, "RIFF", 4) == 0 && std::memcmp(bytes + 8, "WEBP", 4) == 0;
}

}  // namespace

bool load_image_data(tinygltf::Image* image, int index, std::string* err, std::string* warn, int req_width, int req_height,
                     const unsigned char* bytes, int size, void* user) {
  // An image that does not decode leaves the file readable, as a missing one does: it is
  // said, and its textures fall back to their factors (materials.cpp).
  (void)err;
  const auto undecoded = [&](const std::string& why) {
    if (warn) *warn += "/images/" + std::to_string(index) + ": " + why + "; its textures fall back to their factors\n";
    image->width = image->height = image->component = 0;
    image->image.clear();
    return true;
  };
  if (is_lfs_pointer({reinterpret_cast<const char*>(bytes), static_cast<std::size_t>(std::max(size, 0))}))
    return undecoded("the file is a Git LFS pointer, not the image (run git lfs pull where it came from)");
  if (!is_webp(bytes, size)) {
    std::string why;
    if (tinygltf::LoadImageData(image, index, &why, warn, req_width, req_height, bytes, size, user)) return true;
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    return undecoded(why.empty() ? "it cannot be decoded" : why);
  }
  int w = 0, h = 0;
  uint8_t* rgba = WebPDecodeRGBA(bytes, static_cast<std::size_t>(size), &w, &h);
  if (!rgba) return undecoded("libwebp cannot decode it");
  image->width = w, image->height = h, image->component = 4, image->bits = 8;
  image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  image->image.assign(rgba, rgba + 4 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  WebPFree(rgba);
  return true;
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
  const bool ok = load_image_data(&image, 0, &err, &warn, 0, 0, reinterpret_cast<const unsigned char*>(content.data()),
                                  static_cast<int>(content.size()), nullptr);
  std::shared_ptr<const TexelImage> img =
      ok ? texel_image(image.width, image.height, image.component, image.bits, image.image.data(), image.image.size(), content)
         : nullptr;
  if (!img)
    throw unreadable(where,
                     "texture image '" + path + "' cannot be decoded (PNG, JPEG, WebP, BMP, TGA, GIF, HDR, PSD, PNM are read)");
  return img;
}

}  // namespace qmcrad::scene::detail
