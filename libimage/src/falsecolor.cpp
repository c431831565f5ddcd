#include "qmcrad/image/falsecolor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace qmcrad::image {

namespace {

// A 5 x 7 bitmap font of the characters a legend needs (rows top down, bit 4 the left).
struct Glyph {
  char c;
  std::array<std::uint8_t, 7> rows;
};
constexpr Glyph kFont[] = {
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}}, {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}}, {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}}, {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}}, {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}}, {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}}, {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
    {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}}, {'e', {0x00, 0x00, 0x0E, 0x11, 0x1F, 0x10, 0x0E}},
    {'c', {0x00, 0x00, 0x0E, 0x10, 0x10, 0x11, 0x0E}}, {'d', {0x01, 0x01, 0x0D, 0x13, 0x11, 0x11, 0x0F}},
    {'/', {0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00}}, {'m', {0x00, 0x00, 0x1A, 0x15, 0x15, 0x11, 0x11}},
    {'l', {0x0C, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}}, {'x', {0x00, 0x00, 0x11, 0x0A, 0x04, 0x0A, 0x11}},
};

// Text at (x, y) (its top left), each font pixel a scale x scale square; unknown
// characters are blanks.
void draw_text(Image& img, std::uint32_t x, std::uint32_t y, const std::string& text, const Rgb& colour, std::uint32_t scale) {
  for (char ch : text) {
    const Glyph* g = nullptr;
    for (const Glyph& k : kFont)
      if (k.c == ch) g = &k;
    if (g)
      for (std::uint32_t r = 0; r < 7; ++r)
        for (std::uint32_t c = 0; c < 5; ++c)
          if (g->rows[r] & (0x10 >> c))
            for (std::uint32_t dy = 0; dy < scale; ++dy)
              for (std::uint32_t dx = 0; dx < scale; ++dx) {
                const std::uint32_t px = x + c * scale + dx, py = y + r * scale + dy;
                if (px < img.width() && py < img.height()) img.at(px, py) = colour;
              }
    x += 6 * scale;
  }
}

// The smallest 1, 2 or 5 x 10^k at or above v.
double nice_ceiling(double v) {
  if (!(v > 0)) return 1;
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= v * (1 - 1e-12)) return m * p;
  return 10 * p;
}

std::string label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

Rgb srgb_to_linear(const Rgb& c) {
  auto f = [](float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); };
  return {f(c.r), f(c.g), f(c.b)};
}

Rgb false_color_palette(double t) {
  static constexpr double stops[7][3] = {{0, 0, 0.5}, {0, 0.4, 1},  {0, 0.85, 0.6}, {0.55, 0.9, 0},
                                         {1, 0.8, 0}, {1, 0.25, 0}, {0.85, 0, 0.55}};
  t = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0) * 6;
  const int k = std::min(5, static_cast<int>(t));
  const double f = t - k;
  auto c = [&](int ch) { return static_cast<float>(stops[k][ch] + f * (stops[k + 1][ch] - stops[k][ch])); };
  return {c(0), c(1), c(2)};
}

FalseColor false_color(const std::vector<double>& values, std::uint32_t width, std::uint32_t height, const FalseColorOptions& o) {
  if (values.size() != std::uint64_t{width} * height)
    throw ImageError("false_color: " + std::to_string(values.size()) + " values for " + std::to_string(width) + " x " +
                     std::to_string(height) + " pixels");
  FalseColor out;
  out.max = o.max;
  if (!(out.max > 0)) {  // the 99th percentile: a few bright pixels (the lamps) do not set the scale
    std::vector<double> v;
    v.reserve(values.size());
    for (double x : values)
      if (x > 0 && std::isfinite(x)) v.push_back(x);
    if (!v.empty()) {
      const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(v.size())));
      std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
      out.max = nice_ceiling(v[k]);
    } else {
      out.max = 1;
    }
  }
  const double top = out.max, decades = o.decades;
  auto t_of = [&](double v) {
    if (std::isnan(v)) return -1.0;
    if (decades > 0) return v > 0 ? 1 + std::log10(v / top) / decades : 0.0;
    return v / top;
  };
  // The legend: a strip as wide as six characters and a bar, scaled with the image.
  const std::uint32_t scale = height >= 480 ? 2 : 1, strip = 34 + 6 * 7 * scale;
  out.image = Image(width + strip, height);
  for (std::uint32_t y = 0; y < height; ++y)
    for (std::uint32_t x = 0; x < width; ++x) {
      const double t = t_of(values[std::uint64_t{y} * width + x]);
      out.image.at(x, y) = t < 0 ? Rgb{} : srgb_to_linear(false_color_palette(t));
    }
  // The bar from below the unit to the bottom; an image too small for a legend gets its
  // strip and bar without labels.
  const bool labelled = height >= 12 * scale + 20;
  const std::uint32_t y0 = labelled ? 12 * scale + 6 : 0, y1 = labelled ? height - 6 : height, bx = width + 6, bw = 14;
  const Rgb grey = srgb_to_linear({0.85f, 0.85f, 0.85f});
  for (std::uint32_t y = 0; y < height; ++y)
    for (std::uint32_t x = width; x < width + strip; ++x) out.image.at(x, y) = srgb_to_linear({0.08f, 0.08f, 0.08f});
  for (std::uint32_t y = y0; y < y1; ++y) {
    const double t = 1 - static_cast<double>(y - y0) / std::max(1u, y1 - y0 - 1);
    for (std::uint32_t x = bx; x < bx + bw; ++x) out.image.at(x, y) = srgb_to_linear(false_color_palette(t));
  }
  if (!labelled) return out;
  draw_text(out.image, bx, 3, o.unit, grey, scale);
  const unsigned n = std::max(2u, o.labels);
  for (unsigned k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / (n - 1);
    const double v = decades > 0 ? top * std::pow(10.0, decades * (t - 1)) : top * t;
    const auto y = static_cast<std::uint32_t>(std::lround(y1 - 1 - t * (y1 - y0 - 1)));
    for (std::uint32_t x = bx + bw; x < bx + bw + 3; ++x) out.image.at(x, y) = grey;
    const std::uint32_t ty = y >= 3 * scale ? y - 3 * scale : 0;
    draw_text(out.image, bx + bw + 5, std::min(ty, height - 7 * scale), label(v), grey, scale);
  }
  return out;
}

}  // namespace qmcrad::image
