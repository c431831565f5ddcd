#pragma once
// Directions about a normal drawn in proportion to a radiance times the cosine (internal):
// what the gather pass samples a sky and the ground by. The square (u1, u2) of
// cosine_direction (sin^2 theta = u1, azimuth 2 pi u2) is cut into K x K cells of equal
// cosine-weighted solid angle; cell (i, j) weighs the largest radiance at its centre and
// corners, and at least 1e-3 of the mean (so that every direction above the plane has a
// density, and the estimate no bias). A sample picks a row by u1 and a cell in it by u2,
// the rescaled remainders placing it inside: its density is cos / pi times K^2 w_ij / sum
// w, so that its estimate L(w) cos / pdf = pi L(w) (sum w / K^2) / w_ij, which is constant
// where L is: a uniform radiance's estimate is exact, a smooth one's nearly so.

#include <array>
#include <atomic>
#include <bit>
#include <cstdint>
#include <numbers>

#include "qmcrad/scene/geometry.hpp"

#include "../cumulative_table.hpp"
#include "../sampling.hpp"

namespace qmcrad::solver::detail {

class CosineTable {
 public:
  static constexpr int kCells = 16;

  // The table of radiance (a function of a unit direction, >= 0) about the unit normal n.
  template <class Radiance>
  void build(scene::Vec3 n, Radiance&& radiance) {
    n_ = n;
    std::array<double, (kCells + 1) * (kCells + 1)> corner{};
    for (int i = 0; i <= kCells; ++i)
      for (int j = 0; j <= kCells; ++j)
        corner[static_cast<std::size_t>(i * (kCells + 1) + j)] = radiance(
            cosine_direction(n, std::min(1.0, static_cast<double>(i) / kCells), static_cast<double>(j % kCells) / kCells));
    double total = 0;
    for (int i = 0; i < kCells; ++i)
      for (int j = 0; j < kCells; ++j) {
        const auto at = [&](int a, int b) { return corner[static_cast<std::size_t>(a * (kCells + 1) + b)]; };
        const double c = radiance(cosine_direction(n, (i + 0.5) / kCells, (j + 0.5) / kCells));
        const double w = std::max({c, at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)});
        cell_[static_cast<std::size_t>(i * kCells + j)] = w;
        total += w;
      }
    const double floor = 1e-3 * total / (kCells * kCells);
    total = 0;
    for (int i = 0; i < kCells; ++i) {
      double row = 0;
      for (int j = 0; j < kCells; ++j) {
        double& w = cell_[static_cast<std::size_t>(i * kCells + j)];
        w = std::max(w, floor);
        row += w;
        row_cdf_[static_cast<std::size_t>(i * kCells + j)] = row;
      }
      total += row;
      cdf_[static_cast<std::size_t>(i)] = total;
    }
    mean_ = total / (kCells * kCells);
  }

  bool empty() const { return !(mean_ > 0); }

  // A direction from (u1, u2) and pi (sum w / K^2) / w_ij: its estimate per unit of L(w)
  // (L(w) cos / pdf = L(w) times it).
  scene::Vec3 sample(double u1, double u2, double& weight) const {
    const TablePick row = pick_interval(cdf_, u1);
    const std::span<const double> cells(row_cdf_.data() + row.index * kCells, kCells);
    const TablePick col = pick_interval(cells, u2);
    const double w = cell_[row.index * kCells + col.index];
    weight = std::numbers::pi * mean_ / w;
    return cosine_direction(n_, (row.index + row.u) / kCells, (col.index + col.u) / kCells);
  }

 private:
  scene::Vec3 n_{};
  std::array<double, kCells * kCells> cell_{}, row_cdf_{};
  std::array<double, kCells> cdf_{};
  double mean_ = 0;
};

// A fresh id for an object that owns cached tables (never 0).
inline std::uint64_t next_table_owner() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

// This thread's table of an owner (an emitter's id from next_table_owner) about the unit
// normal n, built by build(table) unless the owner's slot holds the one for n already: the
// points of a grid and the samples of a flat surface share their normal, so that a table
// is built once for many samples. A table depends on its owner and the normal alone, so
// that no answer depends on what was cached. One cache per call site (per Build).
template <class Table, class Build>
const Table& table_for_normal(std::uint64_t owner, scene::Vec3 n, Build&& build) {
  struct Slot {
    std::uint64_t owner = 0;
    scene::Vec3 n{};
    Table table;
  };
  static thread_local std::array<Slot, 4> cache;
  Slot& slot = cache[owner % cache.size()];
  const auto same = [](double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); };
  if (slot.owner != owner || !same(slot.n.x, n.x) || !same(slot.n.y, n.y) || !same(slot.n.z, n.z)) {
    slot.owner = owner;
    slot.n = n;
    build(slot.table);
  }
  return slot.table;
}

}  // namespace qmcrad::solver::detail
