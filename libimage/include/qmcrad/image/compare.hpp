#pragma once
// Image comparison metrics (for qmcrad-compare), over the three channels of every pixel.
//   MSE = mean (a - b)^2; RMSE = sqrt(MSE); PSNR = 10 log10(peak^2 / MSE) with peak the
//   reference's largest value (1 for display-referred images; infinite when MSE = 0);
//   mean and max absolute error (with the pixel and channel of the max);
//   relative MSE = mean (a - b)^2 / (b^2 + 1e-2) (Rousselle et al.'s relMSE, the 1e-2
//   keeping dark pixels from dominating);
//   relative RMSE = sqrt(sum (a - b)^2 / sum b^2) over the pixels whose reference stays at
//   or below exclude_above in every channel (leaving out the lights one sees);
//   SSIM (Wang et al. 2004) on luminance (Rec.709 weights), an 11 x 11 Gaussian window of
//   sigma 1.5, C1 = (0.01 peak)^2, C2 = (0.03 peak)^2, averaged over the image.
// Sums in double; the max error is the first in scan order (rows, columns, channels).
// Images of different sizes, and non-finite pixels (NaN, Inf), throw ImageError naming them.

#include <cstdint>
#include <limits>

#include "qmcrad/image/image.hpp"

namespace qmcrad::image {

struct CompareResult {
  double mse = 0, rmse = 0, psnr = 0, mean_abs = 0, max_abs = 0, relative_mse = 0, ssim = 1, relative_rmse = 0;
  std::uint64_t excluded_pixels = 0;  ///< left out of relative_rmse
  std::uint32_t max_x = 0, max_y = 0, max_channel = 0;
  double peak = 1;
};

CompareResult compare(const Image& image, const Image& reference, double exclude_above = std::numeric_limits<double>::infinity());

}  // namespace qmcrad::image
