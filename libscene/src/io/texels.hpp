#pragma once
// Texture images for the readers (internal): decoded pixels as texture.hpp's RGBA texels.
// One decoder for every format: stb_image, through tinygltf, which decodes a glTF file's
// own images with it (PNG, JPEG, BMP, TGA, PSD, GIF, HDR, PIC, PNM), and libwebp for WebP
// (EXT_texture_webp), through the same image loader, so an OBJ's map_Kd and a glTF's
// baseColorTexture of the same image become the same texels.

#include <cstddef>
#include <memory>
#include <string>

#include "qmcrad/scene/error.hpp"
#include "qmcrad/scene/texture.hpp"

namespace tinygltf {
struct Image;
}

namespace qmcrad::scene::detail {

/// tinygltf's image loader (TinyGLTF::SetImageLoader's signature) with WebP: WebP bytes
/// decoded by libwebp as 8-bit RGBA, anything else by tinygltf's own (stb_image).
bool load_image_data(tinygltf::Image* image, int index, std::string* err, std::string* warn, int req_width, int req_height,
                     const unsigned char* bytes, int size, void* user);

/// Pixels of 1 (grey), 2 (grey, alpha), 3 (RGB) or 4 (RGBA) components of 8 or 16 bits,
/// row 0 at the top, as RGBA (16-bit images keep their values in rgba16, rgba their 8-bit
/// rounding); nullptr when the buffer is
/// too short or the shape is not one of these. encoded: the file's bytes, kept when they
/// are PNG or JPEG (TexelImage::encoded).
std::shared_ptr<const TexelImage> texel_image(int width, int height, int components, int bits, const unsigned char* data,
                                              std::size_t size, std::string encoded = {});

/// An image file's texels. Throws SceneError (Unreadable) naming the file, and where it
/// was named, when it cannot be opened or decoded.
std::shared_ptr<const TexelImage> read_texel_image(const std::string& path, const Location& where);

}  // namespace qmcrad::scene::detail
