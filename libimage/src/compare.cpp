#include "qmcrad/image/compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace qmcrad::image {

namespace {

void check_finite(const Image& img, const char* which) {
  for (std::uint32_t y = 0; y < img.height(); ++y)
    for (std::uint32_t x = 0; x < img.width(); ++x) {
      const Rgb& p = img.at(x, y);
      if (!std::isfinite(p.r) || !std::isfinite(p.g) || !std::isfinite(p.b))
        throw ImageError(std::string(which) + " has a non-finite value at pixel (" + std::to_string(x) + ", " +
                         std::to_string(y) + ")");
    }
}

// Absolute differences over every pixel and channel, accumulated in double; the maximum is
// the first in scan order (rows from the top, then columns, then channels), as
// OpenImageIO's ImageBufAlgo::compare reports it (what these metrics were read from before
// image files moved into a module).
struct Differences {
  double sum_abs = 0, sum_sq = 0, max_abs = 0;
  std::uint32_t max_x = 0, max_y = 0, max_channel = 0;
};

Differences differences(const Image& a, const Image& b) {
  Differences d;
  for (std::uint32_t y = 0; y < b.height(); ++y)
    for (std::uint32_t x = 0; x < b.width(); ++x) {
      const Rgb& p = a.at(x, y);
      const Rgb& q = b.at(x, y);
      const float pa[3] = {p.r, p.g, p.b}, qa[3] = {q.r, q.g, q.b};
      for (std::uint32_t c = 0; c < 3; ++c) {
        const double e = std::abs(double(pa[c]) - double(qa[c]));
        d.sum_abs += e;
        d.sum_sq += e * e;
        if (e > d.max_abs) d = {d.sum_abs, d.sum_sq, e, x, y, c};
      }
    }
  return d;
}

std::vector<double> luminance(const Image& img) {
  std::vector<double> l(std::size_t{img.width()} * img.height());
  for (std::uint32_t y = 0; y < img.height(); ++y)
    for (std::uint32_t x = 0; x < img.width(); ++x) {
      const Rgb& p = img.at(x, y);
      l[std::size_t{y} * img.width() + x] = 0.2126 * double(p.r) + 0.7152 * double(p.g) + 0.0722 * double(p.b);
    }
  return l;
}

// Mean SSIM with an 11 x 11 Gaussian window (sigma 1.5), clipped at the borders.
double ssim(const Image& a, const Image& b, double peak) {
  const auto la = luminance(a), lb = luminance(b);
  const int w = static_cast<int>(a.width()), h = static_cast<int>(a.height());
  double kernel[11];
  for (int k = 0; k < 11; ++k) kernel[k] = std::exp(-(k - 5) * (k - 5) / (2 * 1.5 * 1.5));
  const double c1 = (0.01 * peak) * (0.01 * peak), c2 = (0.03 * peak) * (0.03 * peak);
  double total = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double sw = 0, ma = 0, mb = 0, aa = 0, bb = 0, ab = 0;
      for (int dy = -5; dy <= 5; ++dy)
        for (int dx = -5; dx <= 5; ++dx) {
          const int px = x + dx, py = y + dy;
          if (px < 0 || py < 0 || px >= w || py >= h) continue;
          const double k = kernel[dx + 5] * kernel[dy + 5];
          const double va = la[static_cast<std::size_t>(py) * static_cast<std::size_t>(w) + static_cast<std::size_t>(px)];
          const double vb = lb[static_cast<std::size_t>(py) * static_cast<std::size_t>(w) + static_cast<std::size_t>(px)];
          sw += k;
          ma += k * va;
          mb += k * vb;
          aa += k * va * va;
          bb += k * vb * vb;
          ab += k * va * vb;
        }
      ma /= sw;
      mb /= sw;
      const double var_a = std::max(0.0, aa / sw - ma * ma), var_b = std::max(0.0, bb / sw - mb * mb);
      const double cov = ab / sw - ma * mb;
      total += ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (var_a + var_b + c2));
    }
  return total / (static_cast<double>(w) * h);
}

}  // namespace

CompareResult compare(const Image& image, const Image& reference, double exclude_above) {
  if (image.width() != reference.width() || image.height() != reference.height())
    throw ImageError("images of different sizes: " + std::to_string(image.width()) + "x" + std::to_string(image.height()) +
                     " and " + std::to_string(reference.width()) + "x" + std::to_string(reference.height()));
  check_finite(image, "the image");
  check_finite(reference, "the reference");
  CompareResult r;
  double peak = 0, rel = 0, sq = 0, ref_sq = 0;
  std::uint64_t excluded = 0;
  for (std::uint32_t y = 0; y < reference.height(); ++y)
    for (std::uint32_t x = 0; x < reference.width(); ++x) {
      const Rgb& p = reference.at(x, y);
      const Rgb& q = image.at(x, y);
      peak = std::max({peak, static_cast<double>(p.r), static_cast<double>(p.g), static_cast<double>(p.b)});
      const double ref[3] = {static_cast<double>(p.r), static_cast<double>(p.g), static_cast<double>(p.b)};
      const double d[3] = {double(q.r) - ref[0], double(q.g) - ref[1], double(q.b) - ref[2]};
      for (int c = 0; c < 3; ++c) rel += d[c] * d[c] / (ref[c] * ref[c] + 1e-2);
      if (std::max({ref[0], ref[1], ref[2]}) > exclude_above) {
        ++excluded;
        continue;
      }
      for (int c = 0; c < 3; ++c) sq += d[c] * d[c], ref_sq += ref[c] * ref[c];
    }
  r.relative_rmse = ref_sq > 0 ? std::sqrt(sq / ref_sq) : 0;
  r.excluded_pixels = excluded;
  r.peak = peak > 0 ? peak : 1;
  const Differences d = differences(image, reference);
  const double n = 3.0 * reference.width() * reference.height();
  r.mean_abs = d.sum_abs / n;
  r.mse = d.sum_sq / n;
  r.rmse = std::sqrt(r.mse);
  r.max_abs = d.max_abs;
  r.max_x = d.max_x;
  r.max_y = d.max_y;
  r.max_channel = d.max_channel;
  r.psnr = r.mse > 0 ? 10 * std::log10(r.peak * r.peak / r.mse) : std::numeric_limits<double>::infinity();
  r.relative_mse = rel / (3.0 * reference.width() * reference.height());
  r.ssim = ssim(image, reference, r.peak);
  return r;
}

}  // namespace qmcrad::image
