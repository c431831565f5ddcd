#pragma once
// Textures: images that multiply a material's reflectance or emission across a surface,
// looked up at a point of a triangle through the triangle's texture coordinates.
//
// Conventions (one for every reader): texture coordinates (s, t) run right and down the
// image, (0, 0) its top-left corner, as glTF's do; the OBJ reader flips its v (which runs
// up from the image's bottom) into t = 1 - v. Texel (i, j) (column, row) has its centre at
// ((i + 0.5) / width, (j + 0.5) / height). Colour texels are stored as the file encodes
// them (8 bits, sRGB for colours) and decoded to linear on lookup: a float copy would take
// four times the memory of a textured scene (Sponza's 70 textures: 1.1 GB against 280 MB).
//
// Filtering is bilinear on the image itself, without mip-maps: the particle pass needs the
// albedo at a point (what the surface reflects there, the same on every run and thread
// count), and the gather pass supersamples each pixel with its own scrambled points, which
// averages a minified texture over the pixel's footprint instead of picking one mip level.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace qmcrad::scene {

/// Texture coordinates (s, t).
using TexCoord = std::array<double, 2>;

/// An image's texels: width x height, four 8-bit channels each (RGBA; a file without alpha
/// has 255), row 0 at the top.
struct TexelImage {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  /// A 16-bit image's own values (width x height x 4), which lookups read; rgba is then
  /// their rounding to 8 bits, for writers. Empty for an 8-bit image.
  std::vector<std::uint16_t> rgba16;
  /// The file's own bytes when they are PNG or JPEG (what a glTF writer embeds as they
  /// are), with their MIME type; empty when the reader kept none.
  std::string encoded, mime_type;
};

/// The MIME type of PNG or JPEG bytes ("image/png", "image/jpeg"), else "".
std::string image_mime_type(const std::string& bytes);

struct Texture {
  /// What happens outside [0, 1] (glTF's sampler wrapS / wrapT; OBJ's default is Repeat).
  enum class Wrap : std::uint8_t { Repeat, ClampToEdge, MirroredRepeat };
  /// Bilinear between the four nearest texel centres, or the nearest texel (glTF's
  /// magFilter NEAREST: pixel art, label maps, the tests' four-valued floors).
  enum class Filter : std::uint8_t { Linear, Nearest };
  std::string name;  ///< where it came from: the image file, or the glTF pointer
  std::shared_ptr<const TexelImage> image;
  /// The RGB channels are sRGB-encoded (colours: glTF's baseColorTexture and
  /// emissiveTexture, OBJ's map_Kd and map_Ke), else linear (coverage, map_d). Alpha is linear.
  bool srgb = true;
  Wrap wrap_s = Wrap::Repeat, wrap_t = Wrap::Repeat;
  Filter filter = Filter::Linear;

  /// The linear RGBA value at (s, t), filtered and wrapped as the texture says.
  std::array<double, 4> lookup(double s, double t) const;
  /// The largest linear value of each channel over the image (the bound a walk's
  /// truncation needs).
  std::array<double, 4> max() const;
  friend bool operator==(const Texture&, const Texture&) = default;
};

/// How a material reads a texture: which one, which set of texture coordinates, and the
/// affine map of those coordinates (KHR_texture_transform's offset, rotation and scale:
/// (s', t') = (m[0] s + m[1] t + m[2], m[3] s + m[4] t + m[5])).
struct TextureMap {
  std::uint32_t texture = 0;   ///< into Scene::textures
  std::uint32_t texcoord = 0;  ///< into Scene::texcoords
  std::array<double, 6> transform{1, 0, 0, 0, 1, 0};
  TexCoord apply(const TexCoord& c) const {
    return {transform[0] * c[0] + transform[1] * c[1] + transform[2], transform[3] * c[0] + transform[4] * c[1] + transform[5]};
  }
  friend bool operator==(const TextureMap&, const TextureMap&) = default;
};

/// KHR_texture_transform's matrix: scale, then rotate by rotation radians
/// (counter-clockwise in the image as viewed, which is clockwise in (s, t)), then offset.
std::array<double, 6> texture_transform(const TexCoord& offset, double rotation, const TexCoord& scale);

}  // namespace qmcrad::scene
