#pragma once
// The gather pass's pixels (libsolver, which writes no images) as a libimage Image: for the
// tools that compose the two.

#include <cstddef>

#include "qmcrad/image/image.hpp"
#include "qmcrad/solver/render.hpp"

namespace qmcrad::apps {

inline image::Image to_image(const solver::RenderedImage& r) {
  image::Image im(r.width, r.height);
  for (std::uint32_t y = 0; y < r.height; ++y)
    for (std::uint32_t x = 0; x < r.width; ++x) {
      const float* p = r.rgb.data() + (std::size_t{y} * r.width + x) * 3;
      im.at(x, y) = {p[0], p[1], p[2]};
    }
  return im;
}

}  // namespace qmcrad::apps
