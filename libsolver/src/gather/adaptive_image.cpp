#include "adaptive_image.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "qmcrad/scene/photometry.hpp"

#include "../parallel.hpp"

namespace qmcrad::solver::detail {

using scene::Color;
using scene::Vec3;

AdaptiveImage::AdaptiveImage(const Estimator& estimator, const scene::Camera& camera, const RenderOptions& o)
    : estimator_(estimator), o_(o), pinhole_(camera, o.width, o.height), w_(o.width), h_(o.height),
      cap_(std::max(o.spp, o.max_spp)), threads_(std::max(1u, o.threads)), pixel_sampler_(o.pixel_samples, o.seed), rows_(h_),
      stats_(std::size_t{w_} * h_), counters_(threads_), scratch_(threads_) {}

double AdaptiveImage::PixelStats::standard_error() const {
  if (n < 2) return std::numeric_limits<double>::infinity();
  return std::sqrt(std::max(0.0, (sum_sq - sum * sum / n) / (n - 1)) / n);
}

// body(thread, row) over every row, the rows handed out in order.
template <class Body>
void AdaptiveImage::parallel_rows(Body&& body) {
  std::atomic<std::uint32_t> next_row{0};
  detail::run_threads(threads_, [&](unsigned id) {
    for (std::uint32_t y; (y = next_row.fetch_add(1)) < h_;) {
      body(id, y);
      if (o_.progress) o_.progress->rows.fetch_add(1, std::memory_order_relaxed);
    }
  });
}

void AdaptiveImage::first_pass() {
  parallel_rows([&](unsigned id, std::uint32_t y) {
    Row& row = rows_[y];
    row.constant.assign(w_, {});
    row.begin.assign(w_ + 1, 0);
    for (std::uint32_t x = 0; x < w_; ++x) {
      row.begin[x] = static_cast<std::uint32_t>(row.groups.size());
      sample_pixel(row, x, y, 0, o_.spp, id);
    }
    row.begin[w_] = static_cast<std::uint32_t>(row.groups.size());
  });
}

void AdaptiveImage::adaptive_rounds(std::chrono::steady_clock::time_point start) {
  target_ = o_.pixel_error;
  if (cap_ <= o_.spp) return;
  double image_mean = 0;
  for (const PixelStats& st : stats_) image_mean += st.mean();
  image_mean /= static_cast<double>(stats_.size());
  std::vector<std::uint8_t> mask(stats_.size());
  for (;;) {
    mark(mask, image_mean);
    std::uint64_t extend = 0, added = 0, done = 0, open = 0;
    for (std::size_t p = 0; p < stats_.size(); ++p) {
      done += stats_[p].n;
      if (stats_[p].n < cap_) ++open;
      if (mask[p]) {
        ++extend;
        added += std::min(stats_[p].n, cap_ - stats_[p].n);
      }
    }
    if (o_.seconds > 0) {
      if (!extend && open && target_ > 1e-6) {
        target_ /= 2;
        continue;
      }
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (!extend || elapsed + elapsed * static_cast<double>(added) / static_cast<double>(done) > o_.seconds) break;
    } else if (!extend) {
      break;
    }
    ++rounds_;
    if (o_.progress) {
      o_.progress->rows = 0;
      o_.progress->pixels = static_cast<std::uint32_t>(std::min<std::uint64_t>(extend, 0xFFFFFFFFu));
      o_.progress->round = rounds_;
    }
    extend_rows(mask);
  }
}

RenderedImage AdaptiveImage::resolve() {
  RenderedImage out;
  out.width = w_;
  out.height = h_;
  out.rgb.assign(std::size_t{w_} * h_ * 3, 0.0f);
  parallel_rows([&](unsigned, std::uint32_t y) {
    for (std::uint32_t x = 0; x < w_; ++x) {
      const Color sum = resolve_pixel(x, y);
      const std::size_t pixel = std::size_t{y} * w_ + x;
      const double inv = 1.0 / stats_[pixel].n;
      out.rgb[3 * pixel] = static_cast<float>(sum.r * inv);
      out.rgb[3 * pixel + 1] = static_cast<float>(sum.g * inv);
      out.rgb[3 * pixel + 2] = static_cast<float>(sum.b * inv);
    }
  });
  for (const Counters& c : counters_) {
    out.stats.eye_rays += c.eye;
    out.stats.shadow_rays += c.shadow;
    out.stats.gather_rays += c.gather;
  }
  double error_sq = 0, mean_sq = 0;
  for (const PixelStats& st : stats_) {
    out.stats.samples += st.n;
    out.stats.max_spp = std::max(out.stats.max_spp, st.n);
    const double se = st.n > 1 ? st.standard_error() : 0.0;
    error_sq += se * se;
    mean_sq += st.mean() * st.mean();
  }
  out.stats.estimated_error = mean_sq > 0 ? std::sqrt(error_sq / mean_sq) : 0;
  out.stats.rounds = rounds_;
  out.stats.pixel_error = cap_ > o_.spp ? target_ : 0;
  out.stats.pixels = std::uint64_t{w_} * h_;
  out.stats.light_choice = estimator_.rule().choice();
  return out;
}

// Eye samples [j0, j1) of pixel (x, y) into row, whose last groups are the pixel's: its
// constant part, its groups, and its samples' luminance statistics.
void AdaptiveImage::sample_pixel(Row& row, std::uint32_t x, std::uint32_t y, std::uint32_t j0, std::uint32_t j1, unsigned id) {
  const std::uint64_t pixel = std::uint64_t{y} * w_ + x;
  estimator_.rule().begin_pixel(pixel, scratch_[id].light);
  PixelStats& st = stats_[pixel];
  for (std::uint32_t j = j0; j < j1; ++j) {
    const auto [dx, dy] = pixel_sampler_(pixel, j);
    const Vec3 dir = pinhole_.direction(x + dx, y + dy);
    const Sample smp = estimator_.eye_sample(pinhole_.eye(), dir, pixel, j, scratch_[id], counters_[id]);
    Color value = smp.escaped;
    row.constant[x] = row.constant[x] + smp.escaped;
    if (smp.surface != kNoSurface) {
      row.constant[x] = row.constant[x] + smp.weight * smp.base;
      value = value + smp.weight * smp.base;
      if (smp.count) value = value + (1.0 / smp.count) * (smp.weight * smp.rho * smp.gather);
      auto g = std::find_if(row.groups.begin() + row.begin[x], row.groups.end(),
                            [&](const Group& e) { return e.surface == smp.surface; });
      if (g == row.groups.end()) {
        row.groups.push_back({smp.surface, 0, {}, {}});
        g = row.groups.end() - 1;
      }
      g->count += smp.count;
      g->gather = g->gather + smp.gather;
      g->weight_rho = g->weight_rho + smp.weight * smp.rho;
    }
    const double v = scene::luma(value);
    st.sum += v;
    st.sum_sq += v * v;
  }
  st.n = j1;
}

// The pixels the next round extends: those above the target, and in the first round
// also their 8 neighbours, so that an edge the first OS samples all missed (their spread
// zero) is still looked for where the next pixel sees it.
void AdaptiveImage::mark(std::vector<std::uint8_t>& mask, double image_mean) const {
  const auto needs = [&](const PixelStats& st) {
    return st.n < cap_ && st.standard_error() > target_ * std::max(st.mean(), image_mean);
  };
  for (std::size_t p = 0; p < stats_.size(); ++p) mask[p] = needs(stats_[p]) ? 1 : 0;
  if (rounds_ != 0) return;
  const std::vector<std::uint8_t> own = mask;
  for (std::uint32_t y = 0; y < h_; ++y)
    for (std::uint32_t x = 0; x < w_; ++x) {
      if (own[std::size_t{y} * w_ + x] || stats_[std::size_t{y} * w_ + x].n >= cap_) continue;
      for (std::uint32_t ny = y ? y - 1 : 0; ny <= std::min(y + 1, h_ - 1) && !mask[std::size_t{y} * w_ + x]; ++ny)
        for (std::uint32_t nx = x ? x - 1 : 0; nx <= std::min(x + 1, w_ - 1); ++nx)
          if (own[std::size_t{ny} * w_ + nx]) {
            mask[std::size_t{y} * w_ + x] = 1;
            break;
          }
    }
}

// The marked pixels' samples doubled (up to cap), row by row: a row is rebuilt with
// each pixel's groups followed by its new samples'.
void AdaptiveImage::extend_rows(const std::vector<std::uint8_t>& extend) {
  parallel_rows([&](unsigned id, std::uint32_t y) {
    const std::uint8_t* mask = &extend[std::size_t{y} * w_];
    if (std::none_of(mask, mask + w_, [](std::uint8_t m) { return m != 0; })) return;
    const Row& old = rows_[y];
    Row row;
    row.constant = old.constant;
    row.begin.assign(w_ + 1, 0);
    row.groups.reserve(old.groups.size());
    for (std::uint32_t x = 0; x < w_; ++x) {
      row.begin[x] = static_cast<std::uint32_t>(row.groups.size());
      row.groups.insert(row.groups.end(), old.groups.begin() + old.begin[x], old.groups.begin() + old.begin[x + 1]);
      const std::uint32_t n = stats_[std::size_t{y} * w_ + x].n;
      if (mask[x]) sample_pixel(row, x, y, n, n + std::min(n, cap_ - n), id);
    }
    row.begin[w_] = static_cast<std::uint32_t>(row.groups.size());
    rows_[y] = std::move(row);
  });
}

// Pixel (x, y)'s sum over its samples (see resolve()).
Color AdaptiveImage::resolve_pixel(std::uint32_t x, std::uint32_t y) const {
  const Row& row = rows_[y];
  Color sum = row.constant[x];
  for (std::uint32_t k = row.begin[x]; k < row.begin[x + 1]; ++k) {
    const Group& g = row.groups[k];
    Color gather = g.gather;
    std::uint64_t count = g.count;
    if (o_.neighbours && o_.indirect)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const long nx = static_cast<long>(x) + dx, ny = static_cast<long>(y) + dy;
          if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= static_cast<long>(w_) || ny >= static_cast<long>(h_)) continue;
          const Row& other = rows_[static_cast<std::size_t>(ny)];
          for (std::uint32_t q = other.begin[static_cast<std::size_t>(nx)]; q < other.begin[static_cast<std::size_t>(nx) + 1];
               ++q)
            if (other.groups[q].surface == g.surface) {
              gather = gather + other.groups[q].gather;
              count += other.groups[q].count;
            }
        }
    const Color indirect = count ? (1.0 / static_cast<double>(count)) * gather : Color{};
    sum = sum + g.weight_rho * indirect;
  }
  return sum;
}

}  // namespace qmcrad::solver::detail
