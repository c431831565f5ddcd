#pragma once
// The Sky and Ground emitter kinds (internal; emitters.hpp dispatches to them): light from
// every direction above the horizon (a sky light's direction is the zenith), of luminance
// scene::sky_radiance (uniform, the CIE overcast sky, a CIE general sky or Perez's), given by E_h,
// the irradiance it brings to an unobstructed horizontal plane; and below the horizon the
// ground (scene::Light::ground, a uniform radiance), an emitter of its own so that the
// particle pass chooses between the two by their power in each channel. From outside the
// scene's bounding sphere (centre c, radius R) a direction w sends through the sphere's
// disc at right angles to it pi R^2 L(w) dw: power pi R^2 times the integral of L.
//  - Particles. Uniform and overcast: w drawn exactly in proportion to L, s = sin(elevation)
//    uniform (uniform sky) or of density (1 + 2 s) / 2 (overcast: s = (sqrt(1 + 8 u) - 1)
//    / 2), the azimuth uniform: power 2 E_h and 12 E_h / 7 times pi R^2. A CIE sky: w from
//    a table of 64 x 128 cells of equal solid angle (s, azimuth), each weighing an upper
//    bound of L over it (scene::cie_shape_bound), uniform inside it, the particle's power
//    then L(w) / the bound (Emission::weight, at most 1): the power is the table's, pi R^2
//    sum bound dw, and its expectation the sky's. The ground: w uniform below the horizon,
//    power 2 pi^2 R^2 L_g. A particle starts on the disc moved 2 R towards w, along -w.
//  - Gather: directions from a CosineTable of the radiance about the point's normal
//    (cosine_table.hpp): the estimate L(w) cos / pdf, exact for a uniform radiance.
//  - A ray that leaves the scene along w sees L(w) (Emitters::escaped).
//  - Unoccluded contribution at x: uniform and overcast exactly (with cos a = n . zenith,
//    E_h (1 + cos a) / 2 for the uniform sky; for the overcast one the uniform part Lz / 3
//    plus the sine part (2 Lz / 3) (2 / 3) ((pi - a) cos a + sin a)); a CIE sky by the
//    midpoint rule on the gather table's cells, with its weights; the ground
//    pi L_g (1 - cos a) / 2.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <numbers>
#include <span>
#include <vector>

#include "qmcrad/scene/scene.hpp"
#include "qmcrad/scene/sky.hpp"
#include "qmcrad/solver/emitters.hpp"

#include "../cumulative_table.hpp"
#include "../sampling.hpp"
#include "cosine_table.hpp"
#include "emission.hpp"
#include "punctual.hpp"

namespace qmcrad::solver::detail {

// A particle's start from outside the scene towards it along -w: on the bounding disc at
// right angles to w, from (u0, u1).
inline Emission from_outside(const scene::Scene& s, scene::Vec3 w, double u0, double u1) {
  scene::Light beam;  // the parallel light of direction -w, born on its disc
  beam.direction = -1.0 * w;
  return DirectionalLights::emit(s, beam, u0, u1);
}

// A gather sample from outside the scene: radiance L from the unit direction w at x
// (normal n), of density 1 / inv_pdf; none where w is below n's plane or brings nothing.
// The shadow ray runs out of the bounding sphere.
inline Incident from_outside_at(const scene::Scene& s, scene::Vec3 x, scene::Vec3 n, scene::Vec3 w, const scene::Color& L,
                                double inv_pdf) {
  if (!(scene::dot(w, n) > 0) || !(L.sum() > 0)) return {};
  Incident in;
  in.valid = true;
  in.direction = w;
  in.target = DirectionalLights::beyond(s, x, w);
  in.radiance = L;
  in.inv_pdf = inv_pdf;
  return in;
}

// Whether a sky's luminance is a shape of the sun's position (the CIE general skies and
// Perez's): it is then drawn and gathered through tables (below).
inline bool shaped(const scene::Light& l) {
  return l.sky_model == scene::Light::SkyModel::Cie || l.sky_model == scene::Light::SkyModel::Perez;
}

class SkyLight {
 public:
  static constexpr EmitterType kType = EmitterType::Infinite;
  static constexpr int kRows = 256, kCols = 128;

  SkyLight() = default;
  SkyLight(const scene::Scene& s, const scene::Light& l) : l_(&l), owner_(next_table_owner()) {
    frame(l.direction, t_, b_);
    const double R = DirectionalLights::radius(s), disc = std::numbers::pi * R * R;
    if (l.sky_model != scene::Light::SkyModel::Uniform) {
      // The gather pass's table: each cell's centre and radiance there; each row's angular radius.
      centre_.resize(kRows * kCols);
      centre_dir_.resize(kRows * kCols);
      radius_.resize(kRows);
      for (int i = 0; i < kRows; ++i) {
        radius_[static_cast<std::size_t>(i)] = cell_radius(i, 0);
        for (int j = 0; j < kCols; ++j) {
          const std::size_t k = static_cast<std::size_t>(i * kCols + j);
          centre_dir_[k] = direction((i + 0.5) / kRows, (j + 0.5) / kCols);
          centre_[k] = scene::sky_radiance(l, centre_dir_[k]).sum();
        }
      }
    }
    if (!shaped(l)) {
      const double integral = l.sky_model == scene::Light::SkyModel::Uniform ? 2.0 : 12.0 / 7;
      power_ = (disc * integral) * l.irradiance;
      flux_ = power_;
      return;
    }
    double luminance = 0;  // the integral of L summed over the channels
    for (const double L : centre_) luminance += L * kCell;
    flux_ = l.irradiance.sum() > 0 ? (disc * luminance / l.irradiance.sum()) * l.irradiance : scene::Color{};
    // The bound table: cell (i, j) is s in [i, i + 1) / kRows, azimuth 2 pi [j, j + 1) / kCols.
    const bool cie = l.sky_model == scene::Light::SkyModel::Cie;
    const scene::SkyShape shape = scene::sky_shape_of(l);
    bound_.resize(kRows * kCols);
    cdf_.resize(kRows * kCols);
    double total = 0;
    for (int i = 0; i < kRows; ++i)
      for (int j = 0; j < kCols; ++j) {
        const double s0 = static_cast<double>(i) / kRows, s1 = static_cast<double>(i + 1) / kRows;
        const double r = radius_[static_cast<std::size_t>(i)];
        const double chi =
            std::acos(std::clamp(scene::dot(centre_dir_[static_cast<std::size_t>(i * kCols + j)], l.sun), -1.0, 1.0));
        const double bound = cie ? scene::cie_shape_bound(scene::cie_sky_type(l.cie_type), s0, s1, chi - r, chi + r)
                                 : scene::sky_shape_bound(shape, s0, s1, chi - r, chi + r);
        bound_[static_cast<std::size_t>(i * kCols + j)] = bound;
        total += bound;
        cdf_[static_cast<std::size_t>(i * kCols + j)] = total;
      }
    power_ = (disc * l.sky_scale * total * kCell) * l.irradiance;
  }

  const scene::Color& power() const { return power_; }
  // The power it emits in expectation: its power, but for a CIE sky pi R^2 times the
  // integral of its luminance (the gather table's midpoint rule) instead of the bound's.
  const scene::Color& flux() const { return flux_; }

  Emission emit(const scene::Scene& s, double u0, double u1, double u2, double u3) const {
    const scene::Light& l = *l_;
    if (!shaped(l)) {
      const double sin_e = l.sky_model == scene::Light::SkyModel::Uniform ? u2 : 0.5 * (std::sqrt(1 + 8 * u2) - 1);
      const double cos_e = std::sqrt(std::max(0.0, 1 - sin_e * sin_e));
      double sp = 0, cp = 0;
      sincos_2pi(u3, sp, cp);
      return from_outside(s, normalized(sin_e * l.direction + (cos_e * cp) * t_ + (cos_e * sp) * b_), u0, u1);
    }
    const TablePick cell = pick_interval(cdf_, u2);
    const int i = static_cast<int>(cell.index) / kCols, j = static_cast<int>(cell.index) % kCols;
    const scene::Vec3 w = direction((i + cell.u) / kRows, (j + u3) / kCols);
    Emission e = from_outside(s, w, u0, u1);
    e.weighted = true;
    const double f = std::min(1.0, scene::sky_shape(l, w) / bound_[cell.index]);
    e.weight = {f, f, f};
    return e;
  }

  Incident incident(const scene::Scene& s, scene::Vec3 x, scene::Vec3 n, double u1, double u2) const {
    if (l_->sky_model == scene::Light::SkyModel::Uniform) {  // the cosine's density is L's times it
      const scene::Vec3 w = cosine_direction(n, u1, u2);
      return from_outside_at(s, x, n, w, radiance(w), std::numbers::pi / scene::dot(w, n));
    }
    // A cell of the sky's table in proportion to its centre's radiance times the cosine
    // there (Weights), then a direction uniform in it.
    const Weights& table = weights(n);
    if (!(table.total > 0)) return {};
    const TablePick row = pick_interval(table.cdf, u1);
    const std::span<const double> cells(table.row_cdf.data() + row.index * kCols, kCols);
    const TablePick col = pick_interval(cells, u2);
    const scene::Vec3 w = direction((row.index + row.u) / kRows, (col.index + col.u) / kCols);
    const double weight = cells[col.index] - (col.index ? cells[col.index - 1] : 0.0);
    return from_outside_at(s, x, n, w, radiance(w), table.total * kCell / weight);
  }

  // What a ray that leaves the scene along w (unit) sees of the sky: L(w) above the horizon.
  scene::Color radiance(scene::Vec3 w) const {
    return scene::dot(w, l_->direction) > 0 ? scene::sky_radiance(*l_, w) : scene::Color{};
  }

  double unoccluded(scene::Vec3 n) const {
    const scene::Light& l = *l_;
    const double ca = std::clamp(scene::dot(n, l.direction), -1.0, 1.0);
    const double uniform = (1 + ca) / 2;  // E / E_h of a uniform sky
    if (l.sky_model == scene::Light::SkyModel::Uniform) return l.irradiance.sum() * uniform;
    if (l.sky_model == scene::Light::SkyModel::Overcast) {
      const double a = std::acos(ca), Lz = 9 / (7 * std::numbers::pi);  // per unit of E_h
      const double sine_part = (2 * Lz / 3) * (2.0 / 3) * ((std::numbers::pi - a) * ca + std::sin(a));
      return l.irradiance.sum() * ((Lz / 3) * std::numbers::pi * uniform + sine_part);
    }
    return weights(n).integral;  // the midpoint rule over the table's cells
  }

 private:
  // The direction of sky coordinates (s, a) in [0, 1]^2: sin(elevation) s, azimuth 2 pi a.
  scene::Vec3 direction(double s, double a) const {
    const double c = std::sqrt(std::max(0.0, 1 - s * s));
    double sp = 0, cp = 0;
    sincos_2pi(a - std::floor(a), sp, cp);
    return normalized(s * l_->direction + (c * cp) * t_ + (c * sp) * b_);
  }

  // The angular radius of cell (i, j) about its centre: the farthest of its corners and
  // edge middles, with a tenth more (a cell is small: its farthest point is one of them).
  double cell_radius(int i, int j) const {
    const scene::Vec3 c = direction((i + 0.5) / kRows, (j + 0.5) / kCols);
    double r = 0;
    for (int a = 0; a <= 2; ++a)
      for (int b = 0; b <= 2; ++b) {
        const scene::Vec3 p = direction((i + 0.5 * a) / kRows, (j + 0.5 * b) / kCols);
        r = std::max(r, std::acos(std::clamp(scene::dot(p, c), -1.0, 1.0)));
      }
    return 1.1 * r;
  }

  // The gather pass's cell weights about normal n: the centre's radiance times its cosine
  // where the cell lies above n's plane; half of cos + r where the plane cuts it (r its
  // angular radius: every point of the cell is within cos +- r), none below: every
  // direction above the plane has a density. Row-wise cumulative; and the midpoint rule's
  // integral of L cos over the part above the plane. From this thread's cache.
  struct Weights {
    double total = 0, integral = 0;
    std::vector<double> row_cdf, cdf;
  };
  const Weights& weights(scene::Vec3 n) const {
    return table_for_normal<Weights>(owner_, n, [&](Weights& t) {
      t.row_cdf.resize(kRows * kCols);
      t.cdf.resize(kRows);
      double total = 0, integral = 0;
      for (int i = 0; i < kRows; ++i) {
        const double r = radius_[static_cast<std::size_t>(i)];
        double row = 0;
        for (int j = 0; j < kCols; ++j) {
          const std::size_t k = static_cast<std::size_t>(i * kCols + j);
          const double c = scene::dot(centre_dir_[k], n);
          row += centre_[k] * (c >= r ? c : (c > -r ? 0.5 * (c + r) : 0.0));
          integral += centre_[k] * std::max(c, 0.0);
          t.row_cdf[k] = row;
        }
        total += row;
        t.cdf[static_cast<std::size_t>(i)] = total;
      }
      t.total = total;
      t.integral = integral * kCell;
    });
  }

  static constexpr double kCell = 2 * std::numbers::pi / (kRows * kCols);  // each cell's solid angle

  const scene::Light* l_ = nullptr;
  std::uint64_t owner_ = 0;
  // Not uniform: each cell's centre and radiance there, each row's angular radius.
  std::vector<scene::Vec3> centre_dir_;
  std::vector<double> centre_, radius_;
  scene::Vec3 t_{}, b_{};
  scene::Color power_{}, flux_{};
  std::vector<double> bound_, cdf_;  // CIE: the particle pass's table
};

// The ground below a sky's horizon: a uniform radiance L_g (scene::Light::ground).
class GroundLight {
 public:
  static constexpr EmitterType kType = EmitterType::Infinite;

  GroundLight() = default;
  explicit GroundLight(const scene::Light& l) : l_(&l), owner_(next_table_owner()) {}

  scene::Color power(const scene::Scene& s) const {
    const double R = DirectionalLights::radius(s);
    return (2 * std::numbers::pi * std::numbers::pi * R * R) * l_->ground;
  }

  // w uniform below the horizon: s = -u2 in (-1, 0], the azimuth 2 pi u3.
  Emission emit(const scene::Scene& s, double u0, double u1, double u2, double u3) const {
    const double sin_e = -u2, cos_e = std::sqrt(std::max(0.0, 1 - u2 * u2));
    double sp = 0, cp = 0;
    sincos_2pi(u3, sp, cp);
    scene::Vec3 t, b;
    frame(l_->direction, t, b);
    return from_outside(s, normalized(sin_e * l_->direction + (cos_e * cp) * t + (cos_e * sp) * b), u0, u1);
  }

  Incident incident(const scene::Scene& s, scene::Vec3 x, scene::Vec3 n, double u1, double u2) const {
    const CosineTable& table = table_for_normal<CosineTable>(
        owner_, n, [&](CosineTable& t) { t.build(n, [&](scene::Vec3 w) { return radiance(w).sum(); }); });
    double weight = 0;  // cos inv_pdf
    const scene::Vec3 w = table.sample(u1, u2, weight);
    return from_outside_at(s, x, n, w, radiance(w), weight / scene::dot(w, n));
  }

  scene::Color radiance(scene::Vec3 w) const { return scene::dot(w, l_->direction) < 0 ? l_->ground : scene::Color{}; }

  // pi L_g (1 - cos a) / 2: the uniform radiance's pi L over the part of the hemisphere
  // below the horizon, as the uniform sky's E_h (1 + cos a) / 2 above it.
  double unoccluded(scene::Vec3 n) const {
    const double ca = std::clamp(scene::dot(n, l_->direction), -1.0, 1.0);
    return l_->ground.sum() * std::numbers::pi * (1 - ca) / 2;
  }

 private:
  const scene::Light* l_ = nullptr;
  std::uint64_t owner_ = 0;
};

}  // namespace qmcrad::solver::detail
