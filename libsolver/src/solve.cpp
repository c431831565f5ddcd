// The particle pass's whole run (solve.hpp), in named steps: the checks, the sequences (one
// per replicate), the pass over the mesh it starts on, the replicates, the pilot and its
// element mesh, the paths to the target or the stop, the radiance.

#include "qmcrad/solver/solve.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

#include "qmcrad/qmc/bits.hpp"
#include "qmcrad/qmc/sequence.hpp"
#include "qmcrad/solver/replicates.hpp"
#include "qmcrad/solver/walk.hpp"

namespace qmcrad::solver {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// kDefaultBounces made the walk's default M for this scene (the tools' rule).
SolverSettings with_bounces(const scene::Scene& scene, SolverSettings settings) {
  if (settings.bounces == kDefaultBounces)
    settings.bounces = default_walk_bounces(scene.max_diffuse_reflectance(), settings.termination);
  return settings;
}

}  // namespace

Solution solution_of(const ParticlePass& pass, Tallies tallies, const SolverSettings& settings, std::uint64_t fingerprint) {
  Solution s;
  s.fingerprint = fingerprint ? fingerprint : pass.scene().fingerprint();
  s.settings = settings;
  s.total_power = pass.total_power();
  s.tallies = std::move(tallies);
  if (pass.basis()) s.basis = *pass.basis();
  if (pass.elements())
    s.compute_radiance(pass.scene(), *pass.elements());
  else
    s.compute_radiance(pass.scene());
  return s;
}

Solver::Solver(const scene::Scene& scene, const scene::RayCaster& caster, const SolverSettings& settings,
               const SolveOptions& options, Distribution* distribution)
    : scene_(scene), caster_(caster), settings_(with_bounces(scene, settings)), options_(options),
      distribution_(distribution), walk_{settings_.bounces, settings_.termination, options.weight_window, settings_.layout},
      stop_(options.epsilon, options.window) {
  check(settings_);
  const bool discrete = settings_.termination == Termination::Discrete;
  report_.dimensions = walk_dimensions(settings_.bounces, discrete);
  const std::uint32_t native = walk_native_dimensions(scene.max_diffuse_reflectance(), settings_.termination);
  // Replicate r runs with its own seed; one replicate is the plain run.
  for (std::uint32_t r = 0; r < settings_.replicates; ++r)
    sequences_.push_back(walk_sequence(
        settings_.sequence, report_.dimensions,
        replicate_seed(settings_.sequence, settings_.seed, r, settings_.replicates, options.paths, report_.dimensions),
        options.paths, native));
  report_.native_dimensions = sequences_.front().native_dims();
  if (!options_.refine.pilot_paths) options_.refine.pilot_paths = pilot_paths_for(settings_.termination);
}

Solver::~Solver() = default;

void Solver::check(const SolverSettings& settings) const {
  const qmc::SequenceInfo& info = qmc::sequence_info(qmc::parse_sequence(settings.sequence));
  const std::string name(info.name);
  if (settings.replicates == 0) throw SettingError("replicates", "must be at least 1");
  if (settings.layout == Layout::Element) {
    if (!termination_info(settings.termination).element_layout)
      throw SettingError(
          "layout", "element walks roulette and truncated walks, not " + std::string(termination_name(settings.termination)));
    if (info.randomisation == qmc::Randomisation::StreamOffset)
      throw SettingError("layout",
                         "element needs a sequence of more than 2^31 points (random or a low-discrepancy one), not " + name);
    for (const auto& [given, what] : {std::pair{options_.epsilon > 0, "epsilon"}, {settings.replicates > 1, "replicates"}})
      if (given) throw SettingError("layout", std::string("element traces whole arrays in one run: not with ") + what);
    if (distribution_ && distribution_->size() > 1)
      throw SettingError("layout", "element walks the arrays of one process: not distributed (" +
                                       std::to_string(distribution_->size()) + " processes)");
  }
  if (settings.replicates > 1 && !info.randomised)
    throw SettingError("replicates", "needs a randomised sequence (e.g. sobol-owen); " + name + " is not");
  if (settings.replicates > 1 && options_.refine.mode != RefineMode::None)
    throw SettingError("replicates", "works on the scene's triangles: it needs refine none");
  if (options_.epsilon > 0 && !info.extensible)
    throw SettingError("sequence", name + " is a point set, not extensible: it cannot run adaptively or resume");
  if (options_.basis && settings.replicates > 1)
    throw SettingError("replicates", "are not kept per sky patch: a daylight-coefficient run has one");
  if (options_.basis && settings.layout == Layout::Element)
    throw SettingError("layout", "element does not keep a sky basis: a daylight-coefficient run walks in the path layout");
  if (options_.refine.max_elements && options_.refine.max_elements < scene_.triangle_count())
    throw SettingError("max_elements", std::to_string(options_.refine.max_elements) + " is fewer than the scene's " +
                                           std::to_string(scene_.triangle_count()) +
                                           " triangles (every triangle is at least one element)");
}

Solution Solver::run(Solution resumed, const SolveCallback& progress) {
  if (ran_) throw std::logic_error("Solver::run: a solver runs once (resume its solution with a new one)");
  ran_ = true;
  Solution s = std::move(resumed);
  const bool resuming = s.tallies.paths > 0;
  if (resuming) {
    const qmc::SequenceInfo& info = qmc::sequence_info(qmc::parse_sequence(settings_.sequence));
    if (!info.extensible)
      throw SettingError("sequence",
                         std::string(info.name) + " is a point set, not extensible: it cannot run adaptively or resume");
    if (s.tallies.paths > options_.paths)
      throw SettingError("paths", std::to_string(options_.paths) + " is fewer than the " + std::to_string(s.tallies.paths) +
                                      " paths the resumed solution holds");
    // A resumed solution goes on on its own elements (its mesh was decided by its pilot).
    if (!s.per_triangle()) mesh_.emplace(*s.elements, scene_.triangle_count());
  } else {
    s.fingerprint = options_.fingerprint ? options_.fingerprint : scene_.fingerprint();
    if (options_.refine.mode == RefineMode::Uniform)
      mesh_.emplace(ElementMesh::uniform(scene_.triangle_count(), options_.refine.level));
  }
  s.settings = settings_;
  if (options_.basis) {
    if (resuming && (!s.basis || s.basis->patches.mf() != options_.basis->patches.mf()))
      throw SettingError("basis", "differs from the resumed solution's");
    s.basis = *options_.basis;
  }
  pass_ = std::make_unique<ParticlePass>(scene_, caster_, mesh_ ? &*mesh_ : nullptr, options_.basis);
  s.total_power = pass_->total_power();
  const auto t1 = std::chrono::steady_clock::now();
  if (settings_.replicates > 1) trace_replicates(s, progress);
  if (!resuming) refine_mesh(s, progress);
  trace_to_target(s, progress);
  s.seconds += seconds_since(t1);
  compute_radiance(s);
  return s;
}

void Solver::compute_radiance(Solution& s) const {
  if (mesh_)
    s.compute_radiance(scene_, *mesh_);
  else
    s.compute_radiance(scene_);
}

// This process's contiguous share of paths [first, first + n), added into part.
void Solver::trace_share(const qmc::Sequence& sequence, std::uint64_t first, std::uint64_t n, Tallies& part) {
  const auto p = static_cast<qmc::u128>(distribution_->size());
  const auto lo = static_cast<std::uint64_t>(n * static_cast<qmc::u128>(distribution_->rank()) / p);
  const auto hi = static_cast<std::uint64_t>(n * static_cast<qmc::u128>(distribution_->rank() + 1) / p);
  pass_->trace(sequence, walk_, first + lo, hi - lo, options_.threads, part);
  distribution_->traced();
}

// Paths [first, first + n) into tallies: every process traces its share and their integer
// tallies are summed, so every one holds the same total.
void Solver::trace(const qmc::Sequence& sequence, std::uint64_t first, std::uint64_t n, Tallies& into) {
  if (!distribution_ || distribution_->size() == 1) {
    pass_->trace(sequence, walk_, first, n, options_.threads, into);
    return;
  }
  Tallies part;
  trace_share(sequence, first, n, part);
  distribution_->sum(part);
  if (into.incoming.empty()) into = pass_->new_tallies();
  into += part;
}

// Every delta_n paths per replicate: the replicates' spread gives the error of their mean;
// stop when its area-weighted 95% half-width is below the target error (relative).
void Solver::trace_replicates(Solution& s, const SolveCallback& progress) {
  std::vector<Tallies> rep(settings_.replicates);
  std::uint64_t per = 0;
  while (per < options_.paths) {
    const std::uint64_t n = std::min(options_.delta_n, options_.paths - per);
    std::vector<std::vector<scene::Color>> radiance;
    for (std::uint32_t r = 0; r < settings_.replicates; ++r) {
      trace(sequences_[r], per, n, rep[r]);
      Solution one;  // (per triangle: check() refuses replicates on elements)
      one.total_power = s.total_power;
      one.tallies = rep[r];
      one.compute_radiance(scene_);
      radiance.push_back(std::move(one.reflected));
    }
    per += n;
    const ReplicateEstimate e = estimate_from_replicates(scene_, radiance);
    report_.error_estimate.push_back(e.relative_half_width);
    if (progress) progress({SolveProgress::Stage::Replicates, per, options_.paths, 0, std::nullopt, e.relative_half_width});
    if (options_.target_error > 0 && e.relative_half_width < options_.target_error) {
      report_.stopped_at = per;
      break;
    }
  }
  for (const auto& t : rep) s.tallies += t;
  options_.paths = s.tallies.paths;  // done: trace_to_target traces nothing
}

// Auto refinement (refine.hpp): the first pilot paths deposit into fine cells, the element
// mesh is decided from them, their cells go into the mesh's tallies, and the pass goes on
// over the mesh. Every process traces the whole pilot (it is small), so all hold the same
// mesh and tallies without an exchange.
void Solver::refine_mesh(Solution& s, const SolveCallback& progress) {
  if (options_.refine.mode != RefineMode::Auto || mesh_) return;
  if (progress) progress({SolveProgress::Stage::Pilot, 0, std::min(options_.refine.pilot_paths, options_.paths), 0, {}, {}});
  Refined r = pilot_and_refine(*pass_, sequences_[0], walk_, options_.paths, options_.threads, options_.refine);
  // A basis's tallies are not in the pilot's cells: its paths are traced again.
  s.tallies = options_.basis ? Tallies{} : std::move(r.tallies);
  report_.refine = std::move(r.report);
  if (!r.mesh) return;  // nothing split: a per-triangle solution
  mesh_ = std::move(r.mesh);
  pass_ = std::make_unique<ParticlePass>(scene_, caster_, &*mesh_, options_.basis);
}

// Chunks of paths up to the target, or windows of delta_n until the adaptive stop.
void Solver::trace_to_target(Solution& s, const SolveCallback& progress) {
  const bool adaptive = options_.epsilon > 0;
  const std::uint64_t target = options_.paths;
  const std::uint64_t chunk = adaptive ? options_.delta_n : std::max<std::uint64_t>(4096, target / 100);
  // The element layout's paths walk in whole arrays: a chunk ends at an array's end.
  const bool arrays = walk_.layout == Layout::Element;
  // A fixed N over several processes: each keeps its shares and they sum once at the end
  // (a sum per chunk would move the whole tally set every chunk); adaptive runs sum every
  // window, since every process needs the total to decide.
  const bool sum_at_end = !adaptive && distribution_ && distribution_->size() > 1;
  Tallies mine;
  const std::uint64_t resumed = s.tallies.paths;
  std::uint64_t done = resumed;
  while (done < target) {
    const std::uint64_t n =
        arrays ? std::min(target - done, (done / kArrayPaths + 1) * kArrayPaths - done) : std::min(chunk, target - done);
    if (sum_at_end)
      trace_share(sequences_[0], done, n, mine);
    else
      trace(sequences_[0], done, n, s.tallies);
    done += n;
    if (adaptive) {
      compute_radiance(s);
      if (stop_.add(s.area, s.emitted, s.reflected)) {
        report_.delta_e = stop_.history();
        report_.stopped_at = s.tallies.paths;
        if (progress) progress({SolveProgress::Stage::Paths, done, target, resumed, stop_.history().back(), {}, &s});
        break;
      }
    }
    report_.delta_e = stop_.history();
    if (progress) {
      SolveProgress p{SolveProgress::Stage::Paths, done, target, resumed, {}, {}, adaptive ? &s : nullptr};
      if (adaptive && !stop_.history().empty()) p.delta_e = stop_.history().back();
      progress(p);
    }
  }
  if (sum_at_end) {
    if (mine.incoming.empty()) mine = pass_->new_tallies();
    distribution_->sum(mine);
    s.tallies += mine;
  }
}

}  // namespace qmcrad::solver
