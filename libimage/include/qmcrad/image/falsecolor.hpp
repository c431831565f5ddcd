#pragma once
// False colours of a quantity per pixel (luminance in cd/m^2, illuminance in lux), with a
// legend: what Radiance's falsecolor gives. The scale runs blue, cyan, green, yellow, red
// to magenta, as the browser viewer's; linear from 0 or logarithmic over some decades.

#include <cstdint>
#include <string>
#include <vector>

#include "qmcrad/image/image.hpp"

namespace qmcrad::image {

struct FalseColorOptions {
  double max = 0;        ///< the top of the scale; 0: the values' 99th percentile, rounded up to 1, 2 or 5 x 10^k
  unsigned decades = 0;  ///< 0: linear from 0; else logarithmic over this many decades below max
  std::string unit;      ///< printed above the legend ("cd/m2", "lx")
  unsigned labels = 8;   ///< values labelled on the legend (at least 2)
};

struct FalseColor {
  Image image;     ///< the picture and, on its right, the legend
  double max = 0;  ///< the top of the scale used
};

/// values: one per pixel, row-major from the top, width x height, >= 0 (NaN: black). The
/// image holds display colours as linear values (the inverse of the sRGB curve of the
/// palette), so that a display-referred file (PNG) written through the sRGB view shows
/// the palette itself. Throws ImageError for a size that does not match.
FalseColor false_color(const std::vector<double>& values, std::uint32_t width, std::uint32_t height,
                       const FalseColorOptions& options);

/// The palette's display colour (sRGB-encoded, 0..1) at t in [0, 1].
Rgb false_color_palette(double t);

/// The linear value whose sRGB encoding is this display colour (0..1 per channel): what
/// to store so that a display-referred file written through the sRGB view shows it.
Rgb srgb_to_linear(const Rgb& display);

}  // namespace qmcrad::image
