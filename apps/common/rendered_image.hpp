#pragma once
// The gather pass's pixels (libsolver, which writes no images) as a libimage Image: for the
// tools that compose the two.

#include "qmcrad/image/image.hpp"
#include "qmcrad/solver/render.hpp"

namespace qmcrad::apps {

inline image::Image to_image(const solver::RenderedImage& r) { return image::Image(r.width, r.height, r.rgb); }

}  // namespace qmcrad::apps
