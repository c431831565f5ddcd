#include "qmcrad/image/compare.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace im = qmcrad::image;

namespace {

im::Image ramp(std::uint32_t w, std::uint32_t h, float offset = 0) {
  im::Image img(w, h);
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      const float v = static_cast<float>(x + y) / static_cast<float>(w + h) + offset;
      img.at(x, y) = {v, 0.5f * v, 0.25f};
    }
  return img;
}

}  // namespace

TEST(Compare, IdenticalImages) {
  const auto a = ramp(16, 12);
  const auto r = im::compare(a, a);
  EXPECT_EQ(r.mse, 0.0);
  EXPECT_EQ(r.max_abs, 0.0);
  EXPECT_TRUE(std::isinf(r.psnr));
  EXPECT_NEAR(r.ssim, 1.0, 1e-12);
}

TEST(Compare, KnownOffsetAndOnePixel) {
  // A constant offset of 0.1 in the red channel only: MSE = 0.01 / 3 over the channels.
  const auto ref = ramp(20, 10);
  im::Image img = ref;
  for (std::uint32_t y = 0; y < 10; ++y)
    for (std::uint32_t x = 0; x < 20; ++x) img.at(x, y).r += 0.1f;
  const auto r = im::compare(img, ref);
  EXPECT_NEAR(r.mse, 0.01 / 3, 1e-7);  // float pixels: 1e-7
  EXPECT_NEAR(r.mean_abs, 0.1 / 3, 1e-7);
  EXPECT_NEAR(r.max_abs, 0.1, 1e-6);
  EXPECT_NEAR(r.psnr, 10 * std::log10(r.peak * r.peak / r.mse), 1e-9);
  EXPECT_LT(r.ssim, 1.0);
  // One pixel off by 1 in green: the max and where it is.
  im::Image one = ref;
  one.at(7, 3).g += 1.0f;
  const auto q = im::compare(one, ref);
  EXPECT_NEAR(q.max_abs, 1.0, 1e-6);
  EXPECT_EQ(q.max_x, 7u);
  EXPECT_EQ(q.max_y, 3u);
  EXPECT_EQ(q.max_channel, 1u);
  // A tie: the first in scan order (rows from the top, then columns, then channels).
  // Flat images, so that the three errors are exactly equal.
  im::Image flat(20, 10), tie(20, 10);
  tie.at(2, 5).r = 1.0f;
  tie.at(7, 3).g = 1.0f;
  tie.at(9, 3).b = 1.0f;
  const auto t = im::compare(tie, flat);
  EXPECT_EQ(t.max_abs, 1.0);
  EXPECT_EQ(t.max_x, 7u);
  EXPECT_EQ(t.max_y, 3u);
  EXPECT_EQ(t.max_channel, 1u);
}

TEST(Compare, RefusesDifferentSizesAndNaN) {
  EXPECT_THROW(im::compare(ramp(4, 4), ramp(4, 5)), im::ImageError);
  im::Image bad = ramp(4, 4);
  bad.at(2, 1).b = std::nanf("");
  try {
    im::compare(ramp(4, 4), bad);
    FAIL();
  } catch (const im::ImageError& e) {
    EXPECT_NE(std::string(e.what()).find("reference has a non-finite value at pixel (2, 1)"), std::string::npos) << e.what();
  }
}
