#pragma once
// A solution of the particle pass: its settings, its exact tallies, and per triangle the
// radiance L = L0 + L_A with L_A = rho / (pi |A|) (L, Psi_A) (eq. 8). Saved as a versioned
// binary file with a checksum, written atomically; a file that is corrupt, of another
// version, or of another scene is refused with a SolutionError.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "qmcrad/scene/export.hpp"
#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/elements.hpp"
#include "qmcrad/solver/particle.hpp"

namespace qmcrad::solver {

class SolutionError : public std::runtime_error {
 public:
  explicit SolutionError(const std::string& what) : std::runtime_error(what) {}
};

struct SolverSettings {
  std::string sequence = "sobol";
  std::uint64_t seed = 0;
  std::uint32_t bounces = 0;
  Termination termination = Termination::Truncated;
  Layout layout = Layout::Path;  ///< kept in the file's flags word (bit 0: element); files before it are Path
  std::uint32_t replicates = 1;  ///< > 1: R randomised replicates (seeds seed .. seed+R-1), tallies summed
  bool analytic = false;
  scene::Color analytic_reflectance{0.5, 0.5, 0.5}, analytic_emission{0.5, 0.5, 0.5};
  friend bool operator==(const SolverSettings&, const SolverSettings&) = default;
};

struct Solution {
  std::uint64_t fingerprint = 0;  ///< of the scene as loaded (before any --analytic change)
  SolverSettings settings;
  scene::Color total_power;       ///< S_c, the tallies' unit is S_c / paths / 2^60
  Tallies tallies;
  double seconds = 0;
  /// The element mesh the values below live on, sorted by triangle, each triangle's
  /// elements a partition of it. Empty: one element per triangle, the scene's own mesh
  /// (what the particle pass writes today; the refinement of the element mesh comes next).
  std::vector<Element> elements;
  /// Per element (per triangle while elements is empty): L0 (the emitted radiance) and L_A
  /// (reflected), front side; for two-sided triangles the back side's reflected radiance
  /// too (0 for one-sided ones).
  std::vector<scene::Color> emitted, reflected, reflected_back;
  std::vector<double> area;            ///< per element, so that a solution can be judged alone
  std::vector<std::uint8_t> mirror;    ///< per element: 1 for mirrors (no diffuse radiance)

  bool per_triangle() const { return elements.empty(); }
  /// The scene triangles the solution covers.
  std::size_t triangle_count() const { return elements.empty() ? emitted.size() : elements.back().triangle + std::size_t{1}; }

  /// Recomputes the radiance from the tallies and the scene's materials.
  void compute_radiance(const scene::Scene& scene);
  /// The same on an element mesh (tallies of a ParticlePass over it): per element, its
  /// area the triangle's times 4^-level; the solution then holds the mesh's elements.
  void compute_radiance(const scene::Scene& scene, const ElementMesh& mesh);
  /// Non-mirror triangles on which no particle landed (on either side): their reflected
  /// radiance is 0, the known weakness of per-triangle estimates (docs/NUMERICS.md).
  std::size_t unhit_triangles(const scene::Scene& scene) const;
};

/// The paper's errors over the K non-mirror triangles (elements: on the common refinement
/// of the two solutions' element meshes, K its pieces) (docs/ALGORITHM.md section 6), RGB as
/// the mean over the channels: delta_sigma = sum_k |L_k - L*_k|^2 / (3K), delta_sigma_w =
/// sum_k |L_k - L*_k|^2 |A_k| / (3K sum|A|), the area-weighted RMSE, and the largest
/// per-channel error with its triangle.
struct SolutionErrors {
  std::size_t triangles = 0;
  double delta_sigma = 0, delta_sigma_w = 0, rmse_area = 0, max_error = 0;
  std::size_t max_triangle = 0;
};

/// Against the exact L = L0 / (1 - rho) per channel of an analytic solution (reference
/// null), or against a reference solution of the same scene. Throws SolutionError when
/// the solution is not analytic, or the two are of different scenes.
SolutionErrors solution_errors(const Solution& solution, const Solution* reference);

/// Incoming power of a surface and channel in units of S_c (power per path).
double incoming_power(const Solution& s, std::size_t surface, std::size_t channel);

/// Format 3 for a per-triangle solution; format 4 adds the element table of an element mesh.
void write_solution(const Solution& solution, const std::string& path);
/// Reads and checks a solution file (format 3 or 4; an element table must partition every
/// triangle).
Solution read_solution(const std::string& path);
/// Throws SolutionError unless the solution is of this scene.
void check_matches(const Solution& solution, const scene::Scene& scene, const std::string& path);

/// The elements a solution's values live on (one whole element per triangle for a
/// per-triangle solution).
std::vector<Element> elements_of(const Solution& solution);

/// Per triangle: triangle,area,emitted_r,emitted_g,emitted_b,reflected_r,reflected_g,reflected_b.
/// Per element: element,triangle,level,area, the corners' barycentric weights of vertices
/// 1 and 2 (corner0_w1 .. corner2_w2), emitted, reflected and reflected_back (RGB each).
std::string solution_csv(const Solution& solution, const scene::Scene& scene);
/// The element mesh (a per-triangle solution's is the scene's triangles) with per-face
/// radiance (float properties) and a display colour (the radiance over the largest one,
/// gamma 1/2.2), and per vertex the smooth radiance (smooth_radiance) and its display
/// colour (what Blender and MeshLab show), ascii PLY.
std::string solution_ply(const Solution& solution, const scene::Scene& scene);

/// The solution as a glTF 2.0 mesh (scene::write_glb): the element mesh with per vertex
/// the smooth radiance (smooth_radiance: linear, emitted + reflected, front side, the
/// scene's unit) as _RADIANCE, and as COLOR_0 over the brightest reflecting element's
/// (glTF's colours lie in [0, 1]: emitters clip at 1), unlit (KHR_materials_unlit, so
/// that viewers show COLOR_0 as it is), the scene's cameras as camera nodes. One-sided elements first, then
/// the two-sided ones (their glTF material doubleSided). Per glTF triangle, in that order,
/// binary accessors named in the mesh's extras.qmcrad.arrays: element (its index in the
/// solution and the CSV), triangle (the scene triangle it lies on), area (m^2), radiance,
/// irradiance (RGB, W/m^2, front side), illuminance_lux, mirror (1: a mirror, whose
/// diffuse radiance is 0); the extras also hold the solution's paths, sequence, walk and scene
/// fingerprint; per vertex _IRRADIANCE, the smooth irradiance.
scene::GltfExport solution_gltf(const Solution& solution, const scene::Scene& scene);

/// The smooth (linear) reconstruction of a solution: per vertex of the element mesh, the
/// area-weighted mean radiance (emitted + reflected, front side) of the elements having
/// it as a corner, vertices shared only where position, material and plane agree (so
/// material boundaries and creases stay discontinuous). corners: per element its three
/// vertex indices.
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

/// The paper's test: every diffuse material becomes reflectance rho and emission L0 (per
/// channel); mirrors stay mirrors with reflectance 1. Exact L = L0 / (1 - rho) when closed.
void make_analytic(scene::Scene& scene, const scene::Color& rho, const scene::Color& emission);

}  // namespace qmcrad::solver
