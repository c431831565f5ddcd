#pragma once
// A linear-RGB float image: scene-referred radiance per pixel, row 0 at the top.
// libimage knows nothing of scenes or solvers; colour management and file output build
// on this type (issue 5).

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace qmcrad::image {

class ImageError : public std::invalid_argument {
 public:
  explicit ImageError(const std::string& what) : std::invalid_argument(what) {}
};

struct Rgb {
  float r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

class Image {
 public:
  /// The largest pixel count accepted (2^28: 3 GiB of floats), so a typo in a size fails
  /// with a message instead of exhausting memory.
  static constexpr std::uint64_t kMaxPixels = std::uint64_t{1} << 28;

  Image() = default;
  /// A black image; throws ImageError for a zero or too large size.
  Image(std::uint32_t width, std::uint32_t height);
  /// The image of interleaved R, G, B floats, row-major from the top row (data()'s
  /// layout; a renderer's or a numpy array's pixels); throws ImageError unless rgb holds
  /// 3 floats per pixel.
  Image(std::uint32_t width, std::uint32_t height, std::span<const float> rgb);

  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }
  bool empty() const { return pixels_.empty(); }

  Rgb& at(std::uint32_t x, std::uint32_t y) { return pixels_[index(x, y)]; }
  const Rgb& at(std::uint32_t x, std::uint32_t y) const { return pixels_[index(x, y)]; }
  /// Interleaved R, G, B floats, row-major from the top row.
  const float* data() const { return &pixels_.data()->r; }

 private:
  std::size_t index(std::uint32_t x, std::uint32_t y) const;

  std::uint32_t width_ = 0, height_ = 0;
  std::vector<Rgb> pixels_;
};

}  // namespace qmcrad::image
