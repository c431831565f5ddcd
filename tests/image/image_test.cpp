#include "qmcrad/image/image.hpp"

#include <gtest/gtest.h>

namespace img = qmcrad::image;

TEST(Image, StartsBlackAndAddressesRowsFromTheTop) {
  img::Image im(3, 2);
  EXPECT_EQ(im.width(), 3u);
  EXPECT_EQ(im.height(), 2u);
  EXPECT_EQ(im.at(2, 1), (img::Rgb{0, 0, 0}));
  im.at(1, 1) = {1, 2, 3};
  EXPECT_EQ(im.data()[(1 * 3 + 1) * 3 + 2], 3.0f);
}

TEST(Image, RefusesBadSizesAndPixels) {
  EXPECT_THROW(img::Image(0, 5), img::ImageError);
  EXPECT_THROW(img::Image(1u << 20, 1u << 20), img::ImageError);
  EXPECT_NO_THROW(img::Image(16384, 16));
  img::Image im(2, 2);
  EXPECT_THROW(im.at(2, 0), img::ImageError);
  EXPECT_THROW(im.at(0, 2), img::ImageError);
}
