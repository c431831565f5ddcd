#include "qmcrad/image/image.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qmcrad/image/falsecolor.hpp"

namespace img = qmcrad::image;

TEST(Image, StartsBlackAndAddressesRowsFromTheTop) {
  img::Image im(3, 2);
  EXPECT_EQ(im.width(), 3u);
  EXPECT_EQ(im.height(), 2u);
  EXPECT_EQ(im.at(2, 1), (img::Rgb{0, 0, 0}));
  im.at(1, 1) = {1, 2, 3};
  EXPECT_EQ(im.data()[(1 * 3 + 1) * 3 + 2], 3.0f);
}

TEST(Image, TakesInterleavedRgbRowsFromTheTop) {
  const std::vector<float> rgb = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18};  // 3 x 2
  const img::Image im(3, 2, rgb);
  EXPECT_EQ(im.at(0, 0), (img::Rgb{1, 2, 3}));
  EXPECT_EQ(im.at(2, 0), (img::Rgb{7, 8, 9}));
  EXPECT_EQ(im.at(0, 1), (img::Rgb{10, 11, 12}));
  EXPECT_TRUE(std::equal(rgb.begin(), rgb.end(), im.data()));
  // One float short, or a pixel too many: refused, naming both counts.
  EXPECT_THROW(img::Image(3, 2, std::span<const float>(rgb).first(17)), img::ImageError);
  try {
    img::Image(4, 2, rgb);
    FAIL();
  } catch (const img::ImageError& e) {
    EXPECT_NE(std::string(e.what()).find("18 floats for a 4x2 RGB image (24 needed)"), std::string::npos);
  }
}

TEST(Image, RefusesBadSizesAndPixels) {
  EXPECT_THROW(img::Image(0, 5), img::ImageError);
  EXPECT_THROW(img::Image(1u << 20, 1u << 20), img::ImageError);
  EXPECT_NO_THROW(img::Image(16384, 16));
  img::Image im(2, 2);
  EXPECT_THROW(im.at(2, 0), img::ImageError);
  EXPECT_THROW(im.at(0, 2), img::ImageError);
}

TEST(FalseColor, ScaleLegendAndValues) {
  namespace im = qmcrad::image;
  // A ramp 0 .. 99 over 100 x 50 pixels: the 99th percentile of the non-zero values is 98,
  // the scale's top 100; the legend strip lies right of the picture.
  std::vector<double> v(100 * 50);
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = static_cast<double>(k % 100);
  im::FalseColorOptions o;
  o.unit = "lx";
  const im::FalseColor f = im::false_color(v, 100, 50, o);
  EXPECT_EQ(f.max, 100);
  EXPECT_EQ(f.image.height(), 50u);
  EXPECT_GT(f.image.width(), 100u);
  // 0 is the palette's bottom, the top value its top (as linear values of display colours).
  const im::Rgb bottom = im::false_color_palette(0), top = im::false_color_palette(0.99);
  // The inverse sRGB curve of a display colour (float precision: 1e-6).
  auto linear = [](float c) { return std::pow((static_cast<double>(c) + 0.055) / 1.055, 2.4); };
  EXPECT_NEAR(f.image.at(0, 0).b, linear(bottom.b), 1e-6);
  EXPECT_GT(f.image.at(99, 0).r, f.image.at(99, 0).b);  // 99 of 100: the red-magenta end
  EXPECT_NEAR(f.image.at(99, 0).r, linear(top.r), 1e-2);
  // Logarithmic, 2 decades below 100: 1 is the bottom, 10 the middle.
  o.decades = 2;
  o.max = 100;
  const im::FalseColor g = im::false_color(v, 100, 50, o);
  const im::Rgb mid = im::false_color_palette(0.5);
  EXPECT_NEAR(g.image.at(10, 0).g, linear(mid.g), 1e-6);
  EXPECT_THROW(im::false_color(v, 10, 10, o), im::ImageError);
  // Too small for labels: the strip and its bar, no text drawn outside the image.
  const std::vector<double> tiny(4 * 4, 1.0);
  EXPECT_EQ(im::false_color(tiny, 4, 4, o).image.height(), 4u);
}
