#pragma once
// PNG output of texel images (internal), for writers that embed a texture whose file's
// bytes were not kept (the glTF export): uncompressed, zlib's stored blocks, so that no
// compressor is needed; the CRC-32 and Adler-32 of the format computed here.

#include <string>

#include "qmcrad/scene/texture.hpp"

namespace qmcrad::scene::detail {

// The PNG file of img's RGBA8 texels, 8 bits a channel, no filter, no interlace.
std::string stored_png(const TexelImage& img);

}  // namespace qmcrad::scene::detail
