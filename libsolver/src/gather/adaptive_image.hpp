#pragma once
// One render's image while it is sampled (internal): per row its pixels' constant parts and
// the groups of their eye samples that first hit the same surface (what neighbour reuse
// averages), per pixel its samples' statistics, per thread its counters and scratch. The
// steps: first_pass() (every pixel's first OS eye samples), adaptive_rounds() (pixels above
// the target double their samples), resolve() (the image and its figures).

#include <chrono>
#include <cstdint>
#include <limits>
#include <vector>

#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/render.hpp"

#include "../sampling.hpp"
#include "estimator.hpp"
#include "pinhole.hpp"

namespace qmcrad::solver::detail {

class AdaptiveImage {
 public:
  // The estimator and the options must outlive this.
  AdaptiveImage(const Estimator& estimator, const scene::Camera& camera, const RenderOptions& o);

  // Every pixel's first OS eye samples.
  void first_pass();
  // Adaptive rounds: every pixel above the target doubles its samples (up to cap). A
  // pixel's target is pixel_error x the larger of its mean luminance and the image's (the
  // first pass's, summed in pixel order: the same for any thread count). With a time
  // budget, when no pixel is above the target, the target halves (down to 1e-6, far below
  // any pixel's reachable error); a round starts only when it is expected, at the mean cost
  // per sample so far, to end within the budget (of seconds since start).
  void adaptive_rounds(std::chrono::steady_clock::time_point start);
  // The image: per pixel constant + sum over groups of (weight x rho) x indirect, the
  // indirect being the mean of the group's gather rays and (with reuse) those of the same
  // surface in the 8 neighbouring pixels, over the pixel's samples; and its figures.
  RenderedImage resolve();

 private:
  // A pixel's eye samples that first hit the same surface, summed: what neighbour reuse needs.
  struct Group {
    std::uint32_t surface;
    std::uint32_t count;      // gather rays
    scene::Color gather;      // their radiance, summed
    scene::Color weight_rho;  // sum over the samples of weight x rho
  };
  // One image row: per pixel its constant part (escaped + weight x (emission + direct)) and
  // its groups, flat with offsets (most pixels have one or two).
  struct Row {
    std::vector<scene::Color> constant;
    std::vector<std::uint32_t> begin;  // groups of pixel x: [begin[x], begin[x + 1])
    std::vector<Group> groups;
  };
  // A pixel's eye samples so far: their count and the sum and sum of squares of their
  // luminance (Rec. 709 weights of the linear RGB).
  struct PixelStats {
    double sum = 0, sum_sq = 0;
    std::uint32_t n = 0;
    double mean() const { return n ? sum / n : 0.0; }
    // The standard error of the mean, from the samples' spread (infinite below 2 samples).
    double standard_error() const;
  };

  template <class Body>
  void parallel_rows(Body&& body);
  void sample_pixel(Row& row, std::uint32_t x, std::uint32_t y, std::uint32_t j0, std::uint32_t j1, unsigned id);
  void mark(std::vector<std::uint8_t>& mask, double image_mean) const;
  void extend_rows(const std::vector<std::uint8_t>& extend);
  scene::Color resolve_pixel(std::uint32_t x, std::uint32_t y) const;

  const Estimator& estimator_;
  const RenderOptions& o_;
  const Pinhole pinhole_;
  const std::uint32_t w_, h_, cap_;
  const unsigned threads_;
  PixelSampler pixel_sampler_;  // eye sample j's position in its pixel
  std::vector<Row> rows_;
  std::vector<PixelStats> stats_;
  std::vector<Counters> counters_;
  std::vector<Scratch> scratch_;
  double target_ = 0;         // the adaptive target reached
  std::uint32_t rounds_ = 0;  // adaptive rounds done
};

}  // namespace qmcrad::solver::detail
