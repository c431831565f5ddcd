#pragma once
// The particle pass's whole run, as every tool makes it: the element mesh (a pilot and its
// refinement, or a uniform split), the replicates, the paths up to a target or to the
// adaptive stop, and the solution assembled from the tallies. qmcrad-preprocess and
// qmcrad-study call it; a program that links libsolver calls it the same way:
//
//   qmcrad::solver::Solver solver(scene, caster, settings, options);
//   qmcrad::solver::Solution solution = solver.run();
//
// Deterministic: the same solution for any thread count and (with a Distribution) any
// number of processes, and a run resumed with more paths equals one run with all of them.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "qmcrad/qmc/sequence.hpp"
#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/elements.hpp"
#include "qmcrad/solver/particle.hpp"
#include "qmcrad/solver/photometry.hpp"
#include "qmcrad/solver/refine.hpp"
#include "qmcrad/solver/solution.hpp"
#include "qmcrad/solver/stopping.hpp"

namespace qmcrad::solver {

/// A setting a run cannot serve: setting() names it as SolveOptions and SolverSettings do
/// ("layout", "replicates", "max_elements", ...), what() is setting() + " " + detail(), so
/// that a tool can say the same with its own name for it.
class SettingError : public std::invalid_argument {
 public:
  SettingError(std::string setting, std::string detail)
      : std::invalid_argument(setting + " " + detail), setting_(std::move(setting)), detail_(std::move(detail)) {}
  const std::string& setting() const { return setting_; }
  const std::string& detail() const { return detail_; }

 private:
  std::string setting_, detail_;
};

/// How a run goes, apart from the settings a solution keeps (SolverSettings).
struct SolveOptions {
  /// The paths in total (with a stop: the most to trace).
  std::uint64_t paths = 100000;
  /// Hybrid walks: the weight window (WalkOptions::weight_window).
  double weight_window = WalkOptions{}.weight_window;
  /// The element mesh: none, uniform:L or auto (a pilot's; pilot_paths 0: pilot_paths_for
  /// the walk). A resumed solution keeps its own elements.
  RefineOptions refine;
  /// > 0: the paper's adaptive stop, dE < epsilon for window windows of delta_n paths in a
  /// row (stopping.hpp). Needs an extensible sequence.
  double epsilon = 0;
  std::uint64_t delta_n = 1000;
  std::uint32_t window = 2;
  /// With settings.replicates R >= 2: stop when the replicates' area-weighted 95%
  /// half-width, relative, is below this (checked every delta_n paths a replicate); 0:
  /// trace every replicate to paths.
  double target_error = 0;
  unsigned threads = 1;
  /// What the solution records as its scene's fingerprint (the scene as loaded, before an
  /// analytic change of its materials); 0: the scene's own.
  std::uint64_t fingerprint = 0;
  /// A daylight-coefficient run (docs/DAYLIGHT.md, "A year"): the scene's light a sky and
  /// its ground alone, their tallies kept apart per function of this basis (which must
  /// outlive the solver). An auto refinement's pilot then decides the mesh only: the
  /// paths are all traced again over it, into the basis's tallies.
  const SkyBasis* basis = nullptr;
};

/// Where a run is, for a tool's progress line (called after every chunk of paths).
struct SolveProgress {
  enum class Stage { Pilot, Replicates, Paths } stage = Stage::Paths;
  std::uint64_t paths = 0;        ///< traced so far (a replicate's, in Replicates)
  std::uint64_t target = 0;       ///< the run's paths
  std::uint64_t resumed = 0;      ///< the paths the run started from
  std::optional<double> delta_e;  ///< the adaptive stop's last dE
  std::optional<double> error;    ///< the replicates' last relative half-width
  /// With the adaptive stop: the solution after this window (its radiance computed).
  const Solution* solution = nullptr;
};
using SolveCallback = std::function<void(const SolveProgress&)>;

/// The processes of a distributed run (MPI: the tool provides it): each traces a
/// contiguous share of every chunk, and sum() adds the tallies of all of them (each holds
/// the sum afterwards).
class Distribution {
 public:
  virtual ~Distribution() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual void sum(Tallies& tallies) = 0;
  /// Called after each share of paths this process traced (a tool's test hook).
  virtual void traced() {}
};

/// What a run found besides its solution.
struct SolveReport {
  std::uint32_t dimensions = 0;             ///< the walk's (2M + 4, or 4M + 4 for discrete walks)
  std::uint32_t native_dimensions = 0;      ///< those the sequence makes itself (past them, padding)
  std::optional<std::uint64_t> stopped_at;  ///< paths at the adaptive stop or the error target
  std::vector<double> delta_e;              ///< the adaptive stop's dE per window
  std::vector<double> error_estimate;       ///< the replicates' relative half-width per window
  std::optional<RefineReport> refine;       ///< when a pilot decided the element mesh
};

/// The solution of tallies traced by pass (on its element mesh, if it has one): the
/// settings and fingerprint given (0: the scene's own), its total power, its radiance.
Solution solution_of(const ParticlePass& pass, Tallies tallies, const SolverSettings& settings = {},
                     std::uint64_t fingerprint = 0);

class Solver {
 public:
  /// Checks the settings and options once: a SettingError names the one that cannot be
  /// served. scene, caster (and distribution) must outlive the solver.
  Solver(const scene::Scene& scene, const scene::RayCaster& caster, const SolverSettings& settings, const SolveOptions& options,
         Distribution* distribution = nullptr);
  ~Solver();
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  /// Continues resumed (a solution of this scene with these settings, or an empty one) up
  /// to the target or the stop, calling progress after every chunk; the solution holds its
  /// radiance, its element mesh and its seconds (the resumed ones added). A solver runs
  /// once (std::logic_error the second time): a longer run resumes its solution.
  Solution run(Solution resumed = {}, const SolveCallback& progress = {});

  const SolveReport& report() const { return report_; }
  /// The options as the run uses them (the pilot's paths resolved).
  const SolveOptions& options() const { return options_; }
  /// The element mesh the run ended on (none: per triangle).
  const ElementMesh* mesh() const { return mesh_ ? &*mesh_ : nullptr; }
  const WalkOptions& walk() const { return walk_; }

 private:
  void check(const SolverSettings& settings) const;
  void trace_share(const qmc::Sequence& sequence, std::uint64_t first, std::uint64_t n, Tallies& part);
  void trace(const qmc::Sequence& sequence, std::uint64_t first, std::uint64_t n, Tallies& into);
  void trace_replicates(Solution& s, const SolveCallback& progress);
  void refine_mesh(Solution& s, const SolveCallback& progress);
  void trace_to_target(Solution& s, const SolveCallback& progress);
  void compute_radiance(Solution& s) const;

  const scene::Scene& scene_;
  const scene::RayCaster& caster_;
  SolverSettings settings_;
  SolveOptions options_;
  Distribution* distribution_;
  WalkOptions walk_;
  std::vector<qmc::Sequence> sequences_;  // one per replicate
  std::optional<ElementMesh> mesh_;
  std::unique_ptr<ParticlePass> pass_;
  DeltaEStop stop_;
  SolveReport report_;
  bool ran_ = false;
};

/// The figures of a run as one JSON object, as text: what qmcrad-preprocess --json prints
/// of the run itself (paths, rays, seconds and rates, the walk's bounces and dimensions,
/// the settings, the elements and how the pilot decided them, where the power went, the
/// adaptive stop's dE and the replicates' error per window, the emitters by kind, the
/// photometry). solver ran solution on scene (the analytic one, for an analytic run);
/// resumed: the solution went on from another (its element mesh was not decided here).
std::string run_figures_json(const Solver& solver, const Solution& solution, const scene::Scene& scene, bool resumed = false);
/// Two of those figures on their own, as JSON text: "photometry" (its convention, all
/// elements, per material, per named surface) and "lights" (the emitters by kind).
std::string photometry_json(const Photometry& photometry);
std::string lights_json(const scene::Scene& scene);

}  // namespace qmcrad::solver
