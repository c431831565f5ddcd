#pragma once
// What making a Scene needs of texture.cpp (internal).

#include <array>
#include <cstddef>

#include "qmcrad/scene/scene.hpp"

namespace qmcrad::scene::detail {

/// The colour channels of a texture's RGBA value.
inline Color rgb(const std::array<double, 4>& v) { return {v[0], v[1], v[2]}; }

/// Texel index (row-major) of an image as linear RGBA: its colour channels through the sRGB
/// curve when srgb, its alpha linear; 16-bit images at their 16 bits.
std::array<double, 4> texel(const TexelImage& img, std::size_t index, bool srgb);

/// The largest emitted radiance on triangle t, whose material's emission is textured: the
/// factor times the largest texel bilinear filtering can reach from its coordinates.
Color texel_bound(const Scene& s, std::size_t t);

}  // namespace qmcrad::scene::detail
