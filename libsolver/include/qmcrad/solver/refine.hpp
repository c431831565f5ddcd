#pragma once
// Refinement of the element mesh from the solution itself (docs/ALGORITHM.md, "Elements").
//
// Schedule. The first P paths (the pilot) deposit into cells at the deepest level D of
// every triangle side, held sparsely (only cells that were hit): per cell its hit count,
// its exact power per channel and the sum of the squares of a scalar of each hit's power
// (the reflected radiance it adds, summed over the channels). The element mesh is decided
// from those cells alone; the pilot's cells are then added into the mesh's tallies, each
// into the element that holds it (exact integers: no path is wasted), and the rest of the
// paths deposit into the elements directly. Every step is a sum of integers or a function
// of such sums, so the mesh and the tallies are bitwise the same for any thread and
// process count, and a run resumed past the pilot equals one run.
//
// Decision. For a node v of a triangle's quadtree, the hits of its four children give
// G(v) = sum_i S_i^2 / a_i - S_v^2 / a_v, the area-weighted spread of the children's
// values (S a sum of the scalar, a an area); its expectation under "v is uniform" is
// sum_i Q_i / a_i - Q_v / a_v (Q the sums of squares: compound Poisson hits), and its
// spread then sqrt(6) Q_v / a_v (a scaled chi-square with 3 degrees of freedom). The
// variation is real where G exceeds its expectation by kSignificance spreads; B(v), the
// squared error (times area) of v left as one element, sums the real variation in v's
// subtree. The mesh is the pruning of every quadtree that minimises
//   sum over elements of B(element) + sum over splits of (tolerance^2 S_v^2 / a_v + lambda)
// (a split is worth it when it removes more than tolerance^2 of v's own squared value),
// lambda = 0 unless the element budget needs it, then the least lambda that keeps to it.
// So flat, evenly lit walls stay whole, children that agree within their noise merge
// back, and shadow boundaries and the floor around an occluder become fine.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/elements.hpp"
#include "qmcrad/solver/particle.hpp"

namespace qmcrad::solver {

enum class RefineMode { None, Uniform, Auto };

struct RefineOptions {
  RefineMode mode = RefineMode::Auto;
  std::uint8_t level = 0;          ///< Uniform: every triangle split level times
  std::uint8_t max_level = 6;      ///< Auto: the deepest element (the pilot's cells), <= 15
  double tolerance = 0.02;         ///< Auto: relative variation not worth a split
  std::uint64_t max_elements = 0;  ///< Auto: the element budget (0: default_max_elements)
  /// Auto: paths the mesh is decided from; 0: pilot_paths_for(the walk's termination).
  std::uint64_t pilot_paths = 0;
};

/// The default pilot: 2^19 truncated walks, or 2^21 of the others. A roulette path casts
/// 3-12x fewer rays than a truncated one in our scenes and deposits its whole power at
/// each hit, so 2^21 of them decide as many elements (docs/RESULTS.md section 7: 1843
/// against 1249 on the Cornell box, 2307 against 2016 in the office, 5114 against 5756
/// in the living room) in 0.3-1.3x the seconds.
inline std::uint64_t pilot_paths_for(Termination termination) {
  return termination == Termination::Truncated ? std::uint64_t{1} << 19 : std::uint64_t{1} << 21;
}

/// "none", "auto" or "uniform:L" (L in 0..kMaxElementLevel); throws std::invalid_argument
/// naming the text otherwise. Only mode and level are set.
RefineOptions parse_refine(std::string_view text);
std::string refine_name(const RefineOptions& options);

/// The default element budget: the triangles plus 2^20 (a 10^6-triangle scene then holds
/// at most 2.05 * 10^6 elements, about 150 bytes each in the preprocessor).
std::uint64_t default_max_elements(std::size_t triangles);

/// A pilot cell's squares are of each hit's scalar in units of 2^30 power units
/// (kPowerScale units of S_c / N): a scalar below 3 x 2^60 is below 3 x 2^30 of them, so
/// its square fits 64 bits and a cell's sum 128.
inline constexpr unsigned kPilotScalarShift = 30;
inline constexpr double kPilotScalarUnit = 0x1p30;  ///< 2^kPilotScalarShift

/// One pilot cell: a sub-triangle at the pilot's depth of one triangle side (key: the
/// side's tally surface in SurfaceMap numbering, then the path, 2 bits a level).
struct PilotCell {
  std::uint64_t key = 0;
  std::uint64_t hits = 0;
  std::array<Tally, 3> power{};  ///< in the tallies' units, 2^-60 of S_c / N
  Tally square = 0;              ///< sum over hits of (scalar >> 30)^2
  friend bool operator==(const PilotCell&, const PilotCell&) = default;
};

/// The pilot's cells, sorted by key and unique. Keys are laid out at depth, each triangle's
/// cells at its own depth (triangle_depth, at most depth): no cell is smaller than 2^-18
/// of the scene's area (pilot_depths), so the cells are at most about 2^19 however many
/// triangles the scene has and however many paths the pilot traces. 80 bytes a cell hit.
struct Pilot {
  unsigned depth = 6;
  std::vector<std::uint8_t> triangle_depth;  ///< per triangle; empty: depth for all
  std::vector<PilotCell> cells;
  /// A thread keeps every possible cell densely when they fit this (no sorting), else it
  /// sorts raw deposits into sparse cells: the same cells either way.
  std::size_t dense_bytes = std::size_t{64} << 20;
  unsigned depth_of(std::uint32_t t) const { return triangle_depth.empty() ? depth : triangle_depth[t]; }
  /// Adds cells sorted by key (duplicates summed): the sum does not depend on the order.
  void merge(std::vector<PilotCell> sorted);
  friend bool operator==(const Pilot& a, const Pilot& b) {
    return a.depth == b.depth && a.triangle_depth == b.triangle_depth && a.cells == b.cells;
  }
};

/// Per triangle, the depth of its pilot cells: max_level, or less for a triangle whose
/// cells would be smaller than 2^-18 of the scene's area (floor(log4(area / that))).
std::vector<std::uint8_t> pilot_depths(const scene::Scene& scene, unsigned max_level);

/// Sorts raw deposits by key and sums those of one cell, in place.
void combine_cells(std::vector<PilotCell>& cells);
/// Merges sorted unique other into sorted unique cells (sums of one key), through scratch
/// (whose capacity is kept for the next merge).
void merge_cells(std::vector<PilotCell>& cells, const std::vector<PilotCell>& other, std::vector<PilotCell>& scratch);

/// What a refinement did: for --json and the docs.
struct RefineReport {
  std::uint64_t pilot_paths = 0;
  std::uint64_t cells = 0;  ///< pilot cells hit
  std::uint64_t elements = 0;
  std::uint64_t splits = 0;              ///< internal nodes of the quadtrees
  double lambda = 0;                     ///< the budget's price of a split (0: the budget did not bind)
  std::vector<std::uint64_t> per_level;  ///< elements per level
};

/// The element mesh the pilot asks for (Auto). The scalar's weights: total_power (the
/// pass's, ParticlePass::total_power) per channel and each triangle's reflectance, as the
/// pilot's deposits used them.
ElementMesh refine_elements(const scene::Scene& scene, const scene::Color& total_power, const Pilot& pilot,
                            const RefineOptions& options, RefineReport* report = nullptr);

/// Auto refinement's first step: paths [0, min(pilot_paths, paths)) of sequence traced by
/// plain (a pass over the scene's own triangles), with walk (a discrete walk's pilot is a
/// roulette one: the pilot's cells are not elements), into pilot cells, the mesh decided from
/// them, and the cells added into its tallies (no pilot at all, and empty tallies, when no
/// triangle is large enough to split: pilot_depths all 0). A mesh that splits nothing is left out
/// (mesh empty): whole elements number their tally surfaces as the triangles do, so the
/// tallies are then the per-triangle ones. Go on with a ParticlePass over the mesh (or
/// plain) from tallies.paths.
struct Refined {
  std::optional<ElementMesh> mesh;
  Tallies tallies;
  RefineReport report;
};
Refined pilot_and_refine(const ParticlePass& plain, const qmc::Sequence& sequence, const WalkOptions& walk, std::uint64_t paths,
                         unsigned threads, const RefineOptions& options);

/// The pilot's cells added into the tallies of a pass over mesh (sized when empty): each
/// cell into the element (side) that holds it. The mesh's levels must not exceed the
/// pilot's depth (throws std::invalid_argument).
void add_pilot(const scene::Scene& scene, const ElementMesh& mesh, const Pilot& pilot, Tallies& tallies);

}  // namespace qmcrad::solver
