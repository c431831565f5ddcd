#include "qmcrad/image/image.hpp"

namespace qmcrad::image {

static_assert(sizeof(Rgb) == 3 * sizeof(float), "Rgb must be three packed floats");

Image::Image(std::uint32_t width, std::uint32_t height) : width_(width), height_(height) {
  const std::uint64_t n = std::uint64_t{width} * height;
  if (n == 0) throw ImageError("image size " + std::to_string(width) + "x" + std::to_string(height) + " has no pixels");
  if (n > kMaxPixels)
    throw ImageError("image size " + std::to_string(width) + "x" + std::to_string(height) + " exceeds " +
                     std::to_string(kMaxPixels) + " pixels");
  pixels_.resize(n);
}

Image::Image(std::uint32_t width, std::uint32_t height, std::span<const float> rgb) : Image(width, height) {
  if (rgb.size() != pixels_.size() * 3)
    throw ImageError(std::to_string(rgb.size()) + " floats for a " + std::to_string(width) + "x" + std::to_string(height) +
                     " RGB image (" + std::to_string(pixels_.size() * 3) + " needed)");
  for (std::size_t i = 0; i < pixels_.size(); ++i) pixels_[i] = {rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]};
}

std::size_t Image::index(std::uint32_t x, std::uint32_t y) const {
  if (x >= width_ || y >= height_)
    throw ImageError("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " + std::to_string(width_) +
                     "x" + std::to_string(height_) + " image");
  return std::size_t{y} * width_ + x;
}

}  // namespace qmcrad::image
