#pragma once
// The particle pass (docs/ALGORITHM.md section 4, eq. 15): one (2M+4)-dimensional point u(i, .)
// drives random walk i from the lights; every hit deposits the particle's power into the
// incoming-power tally of the triangle (side) it hits.
//
// Exactness. Lights are chosen by power normalised per channel (each channel's total
// counts once), so a particle carries at most 3 units of S_c / N in channel c, S_c the
// channel's total emitted power: a channel 10^-20 of another keeps its precision. Power
// along a path is an integer number of 2^-60 units and tallies are 128-bit integers: sums
// do not depend on the order of paths, so results are bitwise identical for any thread
// count and a run resumed with more paths equals one run with all of them. Power taken
// out at a hit is P - round(rho P): emitted = absorbed + escaped + truncated exactly.

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "qmcrad/qmc/sequence.hpp"
#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/scene/scene.hpp"
#include "qmcrad/scene/sky_patches.hpp"
#include "qmcrad/solver/elements.hpp"
#include "qmcrad/solver/emitters.hpp"
#include "qmcrad/solver/surfaces.hpp"
#include "qmcrad/solver/tally.hpp"

namespace qmcrad::solver {

/// Power units per unit of S_c / N: 2^60 (a path's power < 3 * 2^60 fits 64 bits).
inline constexpr double kPowerScale = 0x1p60;

/// How a walk goes on after a diffuse hit (docs/ALGORITHM.md section 4; docs/RESULTS.md
/// compares them). Every walk stops after M + 1 segments at most.
enum class Termination {
  Truncated,  ///< the paper's: power times rho, exactly M + 1 segments (biased by the truncation, < tolerance)
  Roulette,   ///< Russian roulette: survives with q = max rho, power times rho / q: unbiased
  /// Power times rho while the path's weight (its largest channel over its start's) stays
  /// at or above WalkOptions::weight_window; below, Russian roulette that brings the
  /// survivor's weight back to the window. Unbiased; between the two others in rays per
  /// path and in error per path (docs/RESULTS.md section 7). No splitting: a path's weight
  /// never rises above its start's (lights are chosen by power), so none is worth it.
  Hybrid,
  /// RenderPark's discrete walk: roulette as above, but each bounce starts again at a
  /// uniform point of the element hit (two more coordinates a bounce: 4M + 4 dimensions).
  /// It solves the element-wise (Galerkin) system, which is exact in the analytic furnace
  /// and biased for the continuous equation elsewhere (as the elements are coarse).
  Discrete,
};

/// Where a walk's bounces take their quasi-random numbers from (docs/RESULTS.md section 7).
enum class Layout {
  Path,  ///< path i takes point i of one (2M + 4)-dimensional sequence: any split of the paths gives the same sums
  /// Array-RQMC per element: the paths of an array (kArrayPaths consecutive ones, aligned)
  /// walk a generation at a time; a generation's diffuse hits on a surface are sorted along
  /// a Hilbert curve of their triangle, and matched to that surface's next points of a
  /// 4-dimensional sequence of the run's kind, sorted by their first coordinate (the others:
  /// the roulette, the direction). Births take the path's point, as in Path. Roulette and
  /// truncated walks only, any sequence but lcg and icg; a run must trace whole arrays in
  /// one call each (no resume, no adaptive stop, one process).
  Element,
};

/// Paths of an array of Layout::Element: paths [k 2^20, (k + 1) 2^20) walk together.
inline constexpr std::uint64_t kArrayPaths = std::uint64_t{1} << 20;

struct WalkOptions {
  std::uint32_t bounces = 29;                       ///< M: at most M + 1 segments (walk_dimensions(M, termination) coordinates)
  Termination termination = Termination::Roulette;  ///< the tools' default too (docs/RESULTS.md section 7)
  /// Hybrid: the weight below which roulette takes over. 0.3: of the windows studied
  /// (0.1, 0.3; docs/RESULTS.md section 7) the better in error x seconds on every scene.
  double weight_window = 0.3;
  Layout layout = Layout::Path;
};

/// What paths add up to besides the per-surface tallies: their counts, and per channel
/// the power emitted and where it went, in 2^-60 units of S_c / N (a pilot's counts are
/// these alone).
struct TallyTotals {
  std::uint64_t paths = 0, rays = 0, back_face_hits = 0;
  std::array<Tally, 3> emitted{}, absorbed{}, escaped{}, truncated{};
  /// part (escaped, truncated, absorbed) over the emitted power, summed over the channels
  /// (each channel's unit is its own S_c / N); 0 before any path.
  double fraction_of_emitted(const std::array<Tally, 3>& part) const;
  TallyTotals& operator+=(const TallyTotals& o);
  friend bool operator==(const TallyTotals&, const TallyTotals&) = default;
};

/// The totals, and per surface (a triangle's front; a two-sided triangle's back has a
/// surface of its own) and channel the incoming power in 2^-60 units of S_c / N, N the
/// paths traced. Tallies{} has no surfaces yet: a trace (or the first tallies added to it)
/// gives it its pass's.
struct Tallies : TallyTotals {
  std::vector<std::array<Tally, 3>> incoming;
  /// A pass with a sky basis (SkyBasis): per basis function k and surface s, at index
  /// k * surfaces + s, the incoming power of the particles born in k (incoming holds
  /// their sum); empty without one.
  std::vector<std::array<Tally, 3>> basis;
  void resize(std::size_t surfaces, std::size_t basis_functions = 0) {
    incoming.assign(surfaces, {});
    basis.assign(surfaces * basis_functions, {});
  }
  /// Adds o, of the same surfaces (std::invalid_argument otherwise; an empty Tallies{}
  /// takes o's).
  Tallies& operator+=(const Tallies& o);
  friend bool operator==(const Tallies&, const Tallies&) = default;
};

/// The parts a daylight-coefficient pass keeps a sky's light apart in (docs/DAYLIGHT.md, "A
/// year"): a particle of the sky belongs to the patch its direction comes from (1 + the
/// patch), one of the ground to 0, as scene/sky_patches.hpp numbers them, and one of sun j
/// (the scene's suns, in order: scene::unit_sky_scene's) to patches.size() + 1 + j. The
/// patches lie in the site's frame (its up and north).
struct SkyBasis {
  scene::SkyPatches patches{1};
  scene::Site site;
  std::vector<scene::Vec3> suns;  ///< unit directions towards the suns' positions, in the scene
  /// Where the suns lie on the year's sun path (daylight_basis's): per grid node the sun's
  /// index in suns, or -1 for a node below the horizon (a basis with suns needs them).
  scene::SunPathGrid sun_grid;
  std::vector<std::int32_t> sun_nodes;
  /// The suns' direct normal illuminance in the scene (lx): their functions are of that
  /// much light (scene::unit_sky_scene's suns; balanced_sun_illuminance's by default).
  double sun_illuminance = 1;
  std::size_t size() const { return patches.size() + 1 + suns.size(); }
  std::uint32_t sun_function(std::size_t j) const { return static_cast<std::uint32_t>(patches.size() + 1 + j); }
  /// The basis function of a sky particle from direction w (towards the sky: unit), or of
  /// the ground's (ground true).
  std::uint32_t of(const scene::Vec3& w, bool ground) const;
};

/// The suns' direct normal illuminance (lx) that gives the suns together as much of a
/// pass's particles as the unit sky and its ground (the particles go by power): 2 pi /
/// their count (each sun's power over the scene's disc is its illuminance, the sky's and
/// the ground's pi times their luminance of 1 cd/m^2).
inline double balanced_sun_illuminance(std::size_t suns) {
  return suns ? 2 * 3.14159265358979323846 / static_cast<double>(suns) : 1.0;
}

/// A year's basis at a site (its up and north the frame, its latitude and longitude the
/// sun's path): the sky in Reinhart patches of sky_mf, a sun at every node above the
/// horizon of a sun-path grid of sun_rows x sun_columns at the site's latitude
/// (scene::SunPathGrid), of balanced_sun_illuminance. Throws std::invalid_argument for an
/// MF out of 1 to 16 or a grid SunPathGrid refuses.
SkyBasis daylight_basis(const scene::Site& site, int sky_mf, int sun_rows, int sun_columns);

namespace detail {
class Emitters;    // libsolver/src/emitters/emitters.hpp
class PowerTable;  // libsolver/src/power_table.hpp
}  // namespace detail

/// A walk's default M in a scene of maximum reflectance rho_max: default_bounces (walk.hpp)
/// of tolerance, by default 10^-3 for truncated walks (the paper's; their cost grows with
/// M) and kUnbiasedTolerance for the others (roulette ends them; their cap costs nothing).
std::uint32_t default_walk_bounces(double rho_max, Termination termination, std::optional<double> tolerance = {});
/// The dimensions an unrandomised sequence makes itself in such a walk (walk_sequence's
/// native; past them, padding): a walk that ends by roulette takes those of the 10^-3 walk,
/// whose bounces carry all but 10^-3 of the power; a truncated walk every one (0), as in
/// the paper's tables.
std::uint32_t walk_native_dimensions(double rho_max, Termination termination);

/// A walk's termination as the tools name and describe it (the catalogue: one entry a kind).
struct TerminationInfo {
  Termination kind;
  std::string_view name;         ///< the command-line name, e.g. "roulette"
  std::string_view description;  ///< one line for a tool's help
  bool unbiased;                 ///< its cap leaves out less than a double's rounding (kUnbiasedTolerance)
  bool element_layout;           ///< Layout::Element walks it
};
/// Every termination, in a fixed order.
std::span<const TerminationInfo> termination_catalogue();
const TerminationInfo& termination_info(Termination termination);
/// A name of the catalogue; throws std::invalid_argument naming the word and the known ones otherwise.
Termination parse_termination(std::string_view name);
std::string_view termination_name(Termination termination);

/// A layout as the tools name and describe it.
struct LayoutInfo {
  Layout kind;
  std::string_view name;         ///< "path" or "element"
  std::string_view description;  ///< one line for a tool's help
};
std::span<const LayoutInfo> layout_catalogue();
/// A name of the catalogue; throws std::invalid_argument naming the word and the known ones otherwise.
Layout parse_layout(std::string_view name);
std::string_view layout_name(Layout layout);
/// The catalogue's names, for a tool's list of choices.
std::vector<std::string> termination_names();
std::vector<std::string> layout_names();

/// The sequence a particle pass traces: the named kind in dims dimensions (2M + 4), padded
/// with scrambled Sobol pairs past the kind's own limit (native_dims() < dims() then), with
/// points its size (a point set's N). An unrandomised kind (sobol, halton, faure,
/// hammersley) makes at most native of them (0: no limit; walk_native_dimensions gives a
/// walk's), the rest are padding: its early points would otherwise survive every roulette
/// (docs/ALGORITHM.md section 4). Throws qmc::QmcError for an unknown name.
qmc::Sequence walk_sequence(std::string_view name, std::uint32_t dims, std::uint64_t seed, std::uint64_t points,
                            std::uint32_t native = 0);
/// The options walk_sequence builds its sequence from (no sequence is made).
qmc::SequenceOptions walk_sequence_options(std::string_view name, std::uint32_t dims, std::uint64_t seed, std::uint64_t points,
                                           std::uint32_t native = 0);

/// The seed of replicate r of R: seed + r for a randomised kind; for lcg and icg, whose
/// seed is a stream offset, disjoint stretches of points x dims elements of their period
/// (qmc::QmcError when R of them do not fit). A fixed kind has replicate 0 only (QmcError).
std::uint64_t replicate_seed(std::string_view name, std::uint64_t seed, std::uint32_t r, std::uint32_t replicates,
                             std::uint64_t points, std::uint32_t dims);

struct Pilot;  // refine.hpp

/// The particle pass over one scene: its ray caster, emitters and power table, built once,
/// trace any range of paths of any sequence and walk; with an element mesh, every hit
/// deposits into the element that holds it (found from the hit's barycentric coordinates).
class ParticlePass {
 public:
  /// scene, caster (and elements, basis) must outlive the pass. Throws std::invalid_argument
  /// when nothing emits, when the element mesh is of another triangle count, or with a
  /// basis, when anything but a sky and its ground emits.
  ParticlePass(const scene::Scene& scene, const scene::RayCaster& caster, const ElementMesh* elements = nullptr,
               const SkyBasis* basis = nullptr);
  ~ParticlePass();
  ParticlePass(const ParticlePass&) = delete;
  ParticlePass& operator=(const ParticlePass&) = delete;

  const scene::Scene& scene() const { return scene_; }
  /// The element mesh hits deposit into (null: the scene's triangles).
  const ElementMesh* elements() const { return elements_; }
  /// The choice among the emitters (internal: libsolver/src/power_table.hpp).
  const detail::PowerTable& power_table() const { return *power_; }
  /// Total emitted power per channel, S_c: the unit of the tallies is S_c / N.
  const scene::Color& total_power() const;
  /// Tally surfaces: the triangles' sides, or the element mesh's elements' sides.
  const SurfaceMap& surface_map() const { return map_; }
  std::size_t surfaces() const { return map_.size(); }
  /// The element of triangle t that holds barycentric (u, v): an index into the element
  /// mesh, or t without one.
  std::uint32_t element_of(std::uint32_t t, double u, double v) const {
    return elements_ ? elements_->locate(t, {1 - u - v, u, v}) : t;
  }
  /// The surface a hit on element e (element_of; its back side or not) deposits into.
  std::uint32_t surface_of_element(std::uint32_t e, bool back) const { return map_.surface(e, back); }
  /// The surface a hit on triangle t (its back side or not) at barycentric (u, v) deposits into.
  std::uint32_t surface_of(std::uint32_t t, bool back, double u, double v) const {
    return surface_of_element(element_of(t, u, v), back);
  }
  /// The sky basis the tallies keep apart (null: none).
  const SkyBasis* basis() const { return basis_; }
  std::size_t basis_functions() const { return basis_ ? basis_->size() : 0; }
  /// The basis function of a particle of light source l (a sky's, its ground's or a sun's)
  /// that comes from direction w (unit, towards it).
  std::uint32_t basis_function(std::uint32_t light, EmitterKind kind, const scene::Vec3& w) const {
    return kind == EmitterKind::Sun ? light_function_[light] : basis_->of(w, kind == EmitterKind::Ground);
  }
  /// Empty tallies of this scene's surfaces (and basis).
  Tallies new_tallies() const;

  /// Traces paths [first, first + count) into tallies (added to what they hold; empty
  /// ones are sized first, tallies of another scene throw std::invalid_argument), on threads
  /// threads. Deterministic: the same tallies for any threads and any split of the index
  /// range. The sequence must have at least 2M + 4 dimensions. Memory: the caller's tallies
  /// are the only per-surface set (48 bytes a surface); each thread adds a 2 MB buffer of
  /// deposits, whatever the scene's size. Layout::Element: the same tallies for any
  /// threads, and for a split at multiples of kArrayPaths (a split inside an array walks
  /// its parts as arrays of their own); each thread keeps its own per-surface tallies, and an array takes about 160
  /// bytes a path (its walkers, their keys and their coordinates).
  void trace(const qmc::Sequence& sequence, const WalkOptions& walk, std::uint64_t first, std::uint64_t count, unsigned threads,
             Tallies& tallies) const;

  /// The pilot of a refinement (refine.hpp), on a pass without an element mesh: paths
  /// [first, first + count) deposit into pilot's cells at its depth (merged into what it
  /// holds), and their counts and totals go into counts. Deterministic like trace. Memory: each thread adds 5 MB of raw deposits
  /// and its own sorted cells until they are merged at the end.
  void trace_pilot(const qmc::Sequence& sequence, const WalkOptions& walk, std::uint64_t first, std::uint64_t count,
                   unsigned threads, TallyTotals& counts, Pilot& pilot) const;

 private:
  // Layout::Path (particle_paths.cpp): totals, and deposits into tallies (the same object)
  // or into a pilot's cells (tallies null).
  void trace_paths(const qmc::Sequence& sequence, const WalkOptions& walk, std::uint64_t first, std::uint64_t count,
                   unsigned threads, TallyTotals& totals, Tallies* tallies, Pilot* pilot) const;
  // Layout::Element (particle_array.cpp).
  void trace_arrays(const qmc::Sequence& sequence, const WalkOptions& walk, std::uint64_t first, std::uint64_t count,
                    unsigned threads, Tallies& tallies) const;

  const scene::Scene& scene_;
  const scene::RayCaster& caster_;
  std::unique_ptr<const detail::Emitters> emitters_;
  std::unique_ptr<const detail::PowerTable> power_;
  const ElementMesh* elements_;
  SurfaceMap map_;
  const SkyBasis* basis_;
  std::vector<std::uint32_t> light_function_;  // with a basis: per light source, a sun's function
};

}  // namespace qmcrad::solver
