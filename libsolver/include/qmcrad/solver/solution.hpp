#pragma once
// A solution of the particle pass: its settings, its exact tallies, and per triangle (or
// element) the radiance L = L0 + L_A with L_A = rho / (pi |A|) (L, Psi_A) (eq. 8). Its file
// is solution_file.hpp, its exports export.hpp, its errors metrics.hpp.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/elements.hpp"
#include "qmcrad/solver/particle.hpp"

namespace qmcrad::solver {

class SolutionError : public std::runtime_error {
 public:
  explicit SolutionError(const std::string& what) : std::runtime_error(what) {}
};

/// SolverSettings::bounces' default: the walk's M from default_walk_bounces for the scene's
/// largest reflectance and the termination (qmcrad-preprocess's default), which a Solver
/// puts in its solution's settings.
inline constexpr std::uint32_t kDefaultBounces = 0xFFFFFFFFu;

struct SolverSettings {
  std::string sequence = "sobol";
  std::uint64_t seed = 0;
  std::uint32_t bounces = kDefaultBounces;  ///< M: a path has at most M + 1 segments
  Termination termination = Termination::Roulette;
  Layout layout = Layout::Path;  ///< kept in the file's flags word (bit 0: element); files before it are Path
  std::uint32_t replicates = 1;  ///< > 1: R randomised replicates (seeds seed .. seed+R-1), tallies summed
  /// > 0: whole triangles too small for the paths share their cluster's estimate (cluster.hpp,
  /// its min_hits); kept in the file's flags word (bits 8-15). 0: each piece its own.
  std::uint8_t cluster_hits = 0;
  bool analytic = false;
  scene::Color analytic_reflectance{0.5, 0.5, 0.5}, analytic_emission{0.5, 0.5, 0.5};
  friend bool operator==(const SolverSettings&, const SolverSettings&) = default;
};

struct Solution {
  std::uint64_t fingerprint = 0;  ///< of the scene as loaded (before any --analytic change)
  SolverSettings settings;
  scene::Color total_power;  ///< S_c, the tallies' unit is S_c / paths / 2^60
  Tallies tallies;
  double seconds = 0;
  /// The element mesh the values below live on, sorted by triangle, each triangle's
  /// elements a partition of it. None: per triangle, the scene's own mesh (--refine none,
  /// or a refinement that split nothing); elements_of() gives either as elements.
  std::optional<std::vector<Element>> elements;
  /// Per element (per triangle while elements is empty): L0 (the emitted radiance) and L_A
  /// (reflected), front side; for two-sided triangles the back side's reflected radiance
  /// too (0 for one-sided ones).
  std::vector<scene::Color> emitted, reflected, reflected_back;
  std::vector<double> area;  ///< per element, so that a solution can be judged alone
  /// With clusters (settings.cluster_hits > 0): per element its cluster's first element
  /// (cluster.hpp), as compute_radiance made them; empty otherwise.
  std::vector<std::uint32_t> cluster;
  std::vector<std::uint8_t> mirror;  ///< per element: 1 for mirrors (no diffuse radiance)
  /// A daylight-coefficient solution (traced with a SkyBasis, its tallies in tallies.basis;
  /// docs/DAYLIGHT.md, "A year"): the basis. emitted and reflected above are then those of
  /// the sky it was traced with, every function's light together.
  std::optional<SkyBasis> basis;
  /// With a basis, compute_radiance's: per element i and basis function k, at i *
  /// functions + k (an element's functions together: a gather ray's hit reads them all),
  /// the reflected radiance of k's light alone (front; back for two-sided triangles, 0 for
  /// one-sided ones). Not in the file: computed from the tallies.
  std::vector<scene::Color> basis_reflected, basis_reflected_back;

  bool per_triangle() const { return !elements; }
  /// The scene triangles the solution covers.
  std::size_t triangle_count() const { return !elements ? emitted.size() : elements->back().triangle + std::size_t{1}; }

  /// Recomputes the radiance from the tallies and the scene's materials.
  void compute_radiance(const scene::Scene& scene);
  /// The same on an element mesh (tallies of a ParticlePass over it): per element, its
  /// area the triangle's times 4^-level; the solution then holds the mesh's elements.
  void compute_radiance(const scene::Scene& scene, const ElementMesh& mesh);
  /// Per piece (triangle or element), its cluster's first piece (cluster.hpp): cluster, or
  /// as the settings' cluster_hits make them from the tallies; empty when they make none.
  std::vector<std::uint32_t> clusters(const scene::Scene& scene) const;
  /// Non-mirror pieces (triangles or elements) on which no particle landed (on either side),
  /// nor on any piece of their cluster: their reflected radiance is 0, the known weakness
  /// of per-triangle estimates (docs/NUMERICS.md) that clusters mend.
  std::size_t unhit_triangles(const scene::Scene& scene) const;
};

/// Incoming power of a surface and channel in units of S_c (power per path).
double incoming_power(const Solution& s, std::size_t surface, std::size_t channel);

/// Throws SolutionError unless the solution is of this scene.
void check_matches(const Solution& solution, const scene::Scene& scene, const std::string& path);

/// The elements a solution's values live on (one whole element per triangle for a
/// per-triangle solution).
std::vector<Element> elements_of(const Solution& solution);

/// The smooth (linear) reconstruction of a solution: per vertex of the element mesh, the
/// area-weighted mean radiance (emitted + reflected, front side) of the elements having
/// it as a corner, vertices shared only where position, material and plane agree (so
/// material boundaries and creases stay discontinuous); except at a T-junction (a corner
/// of finer elements on the edge of a coarser one), which takes what the coarse edge
/// interpolates there, so that the reconstruction is continuous across every edge.
/// corners: per element its three vertex indices.
struct SmoothRadiance {
  std::vector<scene::Vec3> positions;
  std::vector<scene::Color> values;
  /// The same mean of the per-element irradiance given (photometry.hpp's irradiance()),
  /// W/m^2; empty when none was given.
  std::vector<scene::Color> irradiance;
  std::vector<std::array<std::uint32_t, 3>> corners;
};
/// with_emission false: of the reflected radiance alone (what the gather pass reads).
/// per_element_irradiance, one value per element: averaged the same way into irradiance.
SmoothRadiance smooth_radiance(const Solution& solution, const scene::Scene& scene, bool with_emission = true,
                               const std::vector<scene::Color>* per_element_irradiance = nullptr);

}  // namespace qmcrad::solver
