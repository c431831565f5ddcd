// qmcrad-preprocess: the particle pass. Solves the radiance equation per triangle with one
// low-discrepancy point per random walk from the lights and writes the solution file.
//
// Exit codes: 0 ok, 1 other failure, 3 bad command line, 4 unreadable or invalid input.
//
// Under mpirun every rank traces a share of each window of paths and the exact tallies
// are summed (distributed.hpp): the solution, written by rank 0 alone, is bitwise that of
// one process. A failure on any rank ends the whole job with its exit code.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "qmcrad/qmc/error.hpp"
#include "qmcrad/qmc/sequence.hpp"
#include "qmcrad/scene/files.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/photometry.hpp"
#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/scene/sky_patches.hpp"
#include "qmcrad/scene/validate.hpp"
#include "qmcrad/solver/cluster.hpp"
#include "qmcrad/solver/emitters.hpp"
#include "qmcrad/solver/export.hpp"
#include "qmcrad/solver/particle.hpp"
#include "qmcrad/solver/photometry.hpp"
#include "qmcrad/solver/refine.hpp"
#include "qmcrad/solver/replicates.hpp"
#include "qmcrad/solver/solution.hpp"
#include "qmcrad/solver/solution_file.hpp"
#include "qmcrad/solver/solve.hpp"
#include "qmcrad/solver/stopping.hpp"
#include "qmcrad/solver/walk.hpp"

#include "common/cli.hpp"
#include "common/exit.hpp"
#include "common/quality.hpp"
#include "common/ray_casting.hpp"
#include "common/timing.hpp"
#include "distributed.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;
namespace qmc = qmcrad::qmc;
using nlohmann::json;

namespace {

constexpr int kOk = 0, kFailure = 1, kBadCommandLine = 3, kBadInput = 4;

using qmcrad::apps::BadCommandLine;

struct Args {
  std::string scene, output, sequence = "sobol", resume, export_ply, export_csv, export_gltf, export_photometry,
                             termination = "roulette", layout = "path";
  std::uint64_t seed = 0, paths = 0, delta_n = 1000;
  std::optional<std::uint32_t> bounces;
  std::optional<double> tolerance;
  double epsilon = 0, target_error = 0, weight_window = sv::WalkOptions{}.weight_window;
  std::uint32_t replicates = 1;
  std::uint32_t window = 2;
  unsigned threads = 0;
  bool analytic = false, as_json = false, seed_given = false;
  std::string analytic_reflectance = "0.5", analytic_emission = "0.5", quality;
  std::string refine = "auto";
  std::string cluster = "auto";
  double refine_tolerance = sv::RefineOptions{}.tolerance;
  std::uint64_t max_elements = 0, refine_paths = sv::RefineOptions{}.pilot_paths;
  unsigned max_level = sv::RefineOptions{}.max_level;
  bool daylight = false;
  int sky_mf = 1, sun_rows = 13, sun_columns = 25;
  std::string sun_grid = "13x25";
};

bool stderr_is_terminal() {
  static const bool tty = isatty(STDERR_FILENO) != 0;
  return tty;
}

// This process's resident memory now and at its peak, MB (Linux /proc; 0 elsewhere).
std::pair<double, double> memory_mb() {
  std::ifstream status("/proc/self/status");
  double rss = 0, peak = 0;
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) rss = std::stod(line.substr(6)) / 1024;
    if (line.rfind("VmHWM:", 0) == 0) peak = std::stod(line.substr(6)) / 1024;
  }
  return {rss, peak};
}

using qmcrad::apps::seconds_since;

// The MPI group as the solver's Distribution. For the tests of a failing rank:
// QMCRAD_TEST_FAIL_RANK=r makes rank r fail after its first share of paths.
class GroupDistribution : public sv::Distribution {
 public:
  explicit GroupDistribution(const qmcrad::apps::Group& group) : group_(group) {
    const char* fail_env = std::getenv("QMCRAD_TEST_FAIL_RANK");
    fail_rank_ = fail_env ? std::atoi(fail_env) : -1;
  }
  int rank() const override { return group_.rank(); }
  int size() const override { return group_.size(); }
  void sum(sv::Tallies& tallies) override { group_.sum(tallies); }
  void traced() override {
    if (traced_once_ && group_.rank() == fail_rank_) throw std::runtime_error("failure injected by QMCRAD_TEST_FAIL_RANK");
    traced_once_ = true;
  }

 private:
  const qmcrad::apps::Group& group_;
  int fail_rank_ = -1;
  bool traced_once_ = false;
};

// One run of the tool, in named steps: load, settle the settings (and a resume's), build
// the ray caster, plan the target and the solver, run it (solve.hpp: replicates, the pilot
// and its element mesh, the paths to the target or the adaptive stop), write and report. Under MPI every rank runs every
// step; rank 0 alone writes and reports.
class Preprocess {
 public:
  Preprocess(const Args& a, const qmcrad::apps::Group& group) : a_(a), group_(group) {}

  int run() {
    t0_ = std::chrono::steady_clock::now();
    load();
    settle_settings();
    build();
    plan();
    setup_seconds_ = seconds_since(t0_);
    const auto t1 = std::chrono::steady_clock::now();
    try {  // (a resumed solution's checks: a point set cannot resume, nor go back to fewer paths)
      solution_ = solver_->run(std::move(solution_), [&](const sv::SolveProgress& p) { show(p, t1); });
    } catch (const sv::SettingError& e) {
      throw flag_error(e);
    }
    if (progress()) std::fprintf(stderr, "\n");
    if (!group_.root()) return kOk;  // rank 0 writes and reports
    write();
    report();
    return kOk;
  }

 private:
  bool progress() const { return group_.root() && stderr_is_terminal(); }
  const sv::ElementMesh* mesh() const { return solver_->mesh(); }
  sc::Scene& scene() { return loaded_->scene; }

  // The scene, its warnings, and what loading it cost.
  void load() {
    const double base_mb = memory_mb().first;
    if (progress()) std::fprintf(stderr, "qmcrad-preprocess: loading %s\r", a_.scene.c_str());
    loaded_ = sc::load_scene(a_.scene);
    load_seconds_ = seconds_since(t0_);
    scene_mb_ = memory_mb().first - base_mb, load_peak_mb_ = memory_mb().second;
    if (group_.root())
      for (const auto& w : loaded_->warnings) std::fprintf(stderr, "qmcrad-preprocess: warning: %s\n", w.str().c_str());
    if (a_.daylight) daylight_scene();
    // A mesh without light is valid (qmcrad-mesh warns), but there is nothing to solve.
    if (!scene().has_light() && !a_.analytic) throw sc::SceneError(sc::SceneError::Kind::Invalid, {a_.scene}, sc::kNoLightHint);
  }

  // --daylight-coefficients: the scene under the unit sky and the suns of the year at its
  // [site] (its own lights left out), and the basis that keeps them apart.
  void daylight_scene() {
    if (!scene().site())
      throw sc::SceneError(sc::SceneError::Kind::Invalid, {a_.scene},
                           "--daylight-coefficients needs the scene's [site] (latitude, longitude, time_zone, up, north): "
                           "it places the sky's patches and the year's suns");
    basis_ = sv::daylight_basis(*scene().site(), a_.sky_mf, a_.sun_rows, a_.sun_columns);
    std::size_t left_out = 0;
    scene() = sc::unit_sky_scene(scene(), &left_out, basis_.suns, basis_.sun_illuminance);
    if (left_out && group_.root())
      std::fprintf(stderr,
                   "qmcrad-preprocess: note: %zu lights and emitting materials left out: a daylight-coefficient solution "
                   "holds the sky's and the sun's light alone (qmcrad-render --weather gives it)\n",
                   left_out);
  }

  // The settings from the options; the analytic materials; a resumed solution, which must
  // be of this scene (its fingerprint is of the scene as loaded, before --analytic) and of
  // the same settings.
  void settle_settings() {
    sv::SolverSettings settings;
    settings.sequence = a_.sequence;
    settings.seed = a_.seed;
    settings.termination = sv::parse_termination(a_.termination);
    settings.layout = sv::parse_layout(a_.layout);
    settings.analytic = a_.analytic;
    settings.replicates = a_.replicates;
    const std::uint64_t fingerprint = scene().fingerprint();
    refine_ = sv::parse_refine(a_.refine);
    refine_.tolerance = a_.refine_tolerance;
    refine_.max_elements = a_.max_elements;
    refine_.pilot_paths = a_.refine_paths;
    refine_.max_level = static_cast<std::uint8_t>(a_.max_level);
    if (!a_.resume.empty()) {
      solution_ = sv::read_solution(a_.resume);
      sv::check_matches(solution_, scene(), a_.resume);
    }
    if (a_.analytic) {
      settings.analytic_reflectance = qmcrad::apps::parse_rgb<sc::Color>(a_.analytic_reflectance, "--analytic-reflectance");
      settings.analytic_emission = qmcrad::apps::parse_rgb<sc::Color>(a_.analytic_emission, "--analytic-emission");
      sc::make_analytic(scene(), settings.analytic_reflectance, settings.analytic_emission);
    }
    settings.bounces = a_.bounces
                           ? *a_.bounces
                           : sv::default_walk_bounces(scene().max_diffuse_reflectance(), settings.termination, a_.tolerance);
    settings.cluster_hits = cluster_hits();
    // Clusters change the values, not the tallies: a resumed solution may take others.
    if (!a_.resume.empty()) solution_.settings.cluster_hits = settings.cluster_hits;
    if (!a_.resume.empty() && !(solution_.settings == settings))
      throw BadCommandLine("--resume: " + a_.resume + " was made with other settings (sequence " + solution_.settings.sequence +
                           ", seed " + std::to_string(solution_.settings.seed) + ", " +
                           std::to_string(solution_.settings.bounces) + " bounces, " +
                           std::string(sv::termination_name(solution_.settings.termination)) + " walks, " +
                           std::string(sv::layout_name(solution_.settings.layout)) + " layout)");
    solution_.fingerprint = fingerprint;
    solution_.settings = settings;
  }

  // --cluster: auto is kDefaultClusterHits, except in the analytic setting (whose
  // per-triangle estimator is what the study measures), off is 0, else K of 1 to 255.
  std::uint8_t cluster_hits() const {
    if (a_.cluster == "auto") return a_.analytic ? 0 : sv::kDefaultClusterHits;
    if (a_.cluster == "off") return 0;
    const std::string& t = a_.cluster;
    if (t.empty() || t.size() > 3 || t.find_first_not_of("0123456789") != std::string::npos || std::stoi(t) < 1 ||
        std::stoi(t) > 255)
      throw BadCommandLine("--cluster: '" + t + "' is none of auto, off and a number of hits of 1 to 255");
    return static_cast<std::uint8_t>(std::stoi(t));
  }

  // The BVH.
  void build() {
    if (progress())
      std::fprintf(stderr, "\033[Kqmcrad-preprocess: building the BVH of %zu triangles\r", scene().triangle_count());
    const auto t = std::chrono::steady_clock::now();
    const double before_mb = memory_mb().first;
    caster_ = std::make_unique<sc::RayCaster>(scene(), qmcrad::apps::ray_caster_options());
    bvh_seconds_ = seconds_since(t);
    bvh_mb_ = memory_mb().first - before_mb, bvh_peak_mb_ = memory_mb().second;
    if (progress()) std::fprintf(stderr, "\033[K");
  }

  // The target number of paths and the threads; the solver (solve.hpp), which checks the
  // settings it cannot serve (a SettingError, said here with the option's name); the
  // options the sequence makes pointless.
  void plan() {
    const sv::SolverSettings& settings = solution_.settings;
    const std::uint32_t dims = sv::walk_dimensions(settings.bounces, settings.termination == sv::Termination::Discrete);
    const auto& info = qmc::sequence_info(qmc::parse_sequence(a_.sequence));
    const std::string name(info.name);
    if (dims > info.max_dims && group_.root())
      std::fprintf(stderr,
                   "qmcrad-preprocess: note: %u dimensions exceed %s's %u; the rest are padded with scrambled Sobol pairs\n",
                   dims, name.c_str(), info.max_dims);
    // (An unrandomised kind's padding past the native dimensions is keyed by the seed too,
    // but only the rare paths that outlive the tolerance's M read it: that is no use for a seed.)
    if (a_.seed_given && !qmc::seed_changes_points(sv::walk_sequence_options(a_.sequence, dims, a_.seed, 1)))
      throw BadCommandLine("--seed needs a randomised sequence (" + name +
                           " is not, and needs no padding here: the seed would change nothing; e.g. sobol-owen)");
    sv::SolveOptions o;
    o.paths = a_.paths ? a_.paths : (adaptive() || a_.target_error > 0 ? std::uint64_t{1} << 40 : 100000);
    if (!a_.paths && scene().solver_defaults().count("paths") && !adaptive())
      o.paths = std::stoull(scene().solver_defaults().at("paths"));
    // Default: the cores of this machine shared by the processes on it.
    o.threads = a_.threads
                    ? a_.threads
                    : std::max(1u, std::thread::hardware_concurrency() / static_cast<unsigned>(std::max(1, group_.local_size())));
    o.weight_window = a_.weight_window;
    o.refine = a_.resume.empty() ? refine_ : sv::RefineOptions{sv::RefineMode::None};
    o.epsilon = a_.epsilon;
    o.delta_n = a_.delta_n;
    o.window = a_.window;
    o.target_error = a_.target_error;
    o.fingerprint = solution_.fingerprint;
    if (a_.daylight) o.basis = &basis_;
    options_ = o;
    try {
      solver_ = std::make_unique<sv::Solver>(scene(), *caster_, settings, o, &distribution_);
    } catch (const sv::SettingError& e) {
      throw flag_error(e);
    }
  }

  // A setting the solver refuses, said with the option's name.
  static BadCommandLine flag_error(const sv::SettingError& e) {
    std::string flag = "--" + e.setting();
    std::replace(flag.begin(), flag.end(), '_', '-');
    return BadCommandLine(flag + " " + e.detail());
  }

  bool adaptive() const { return a_.epsilon > 0; }

  // The progress line on a terminal: the pilot, the replicates' error, or the paths, their
  // rate and what is left (the estimated time, or the adaptive stop's last dE).
  void show(const sv::SolveProgress& p, std::chrono::steady_clock::time_point t1) const {
    if (!progress()) return;
    using Stage = sv::SolveProgress::Stage;
    const auto n = [](std::uint64_t v) { return static_cast<unsigned long long>(v); };
    if (p.stage == Stage::Pilot) {
      std::fprintf(stderr, "\033[Kqmcrad-preprocess: pilot of %llu paths\r", n(p.target));
    } else if (p.stage == Stage::Replicates) {
      std::fprintf(stderr, "\r%llu paths x %u replicates  error +-%.3g   ", n(p.paths), a_.replicates, p.error.value_or(0));
    } else {
      const double rate = static_cast<double>(p.paths - p.resumed) / std::max(seconds_since(t1), 1e-9);
      if (adaptive())
        std::fprintf(stderr, "\r%llu paths  %.3g paths/s  dE %.3g   ", n(p.paths), rate, p.delta_e.value_or(0));
      else
        std::fprintf(stderr, "\r%llu / %llu paths  %.3g paths/s  ETA %.0f s   ", n(p.paths), n(p.target), rate,
                     static_cast<double>(p.target - p.paths) / rate);
    }
  }

  void write() {
    sv::write_solution(solution_, a_.output);
    if (!a_.export_csv.empty()) sc::write_file_atomic(a_.export_csv, sv::solution_csv(solution_, scene()));
    if (!a_.export_ply.empty()) sc::write_file_atomic(a_.export_ply, sv::solution_ply(solution_, scene()));
    if (!a_.export_gltf.empty()) sc::write_glb(sv::solution_gltf(solution_, scene()), a_.export_gltf);
    if (!a_.export_photometry.empty())
      sc::write_file_atomic(a_.export_photometry, sv::photometry_csv(sv::photometry(solution_, scene())));
  }

  // --json: the run's figures (the library's), and the tool's own: its files, set-up
  // times, memory and processes.
  json figures() {
    json j = json::parse(sv::run_figures_json(*solver_, solution_, scene(), !a_.resume.empty()));
    j["scene"] = a_.scene;
    j["solution"] = a_.output;
    j["setup_seconds"] = setup_seconds_;
    j["load_seconds"] = load_seconds_;
    j["bvh_seconds"] = bvh_seconds_;
    // Resident memory (MB) the scene added when loaded, the BVH when built, and the
    // process's peak: scene + BVH + one set of tallies + 2 MB per thread + the solution.
    const auto [rss, peak] = memory_mb();
    j["memory_mb"] = {
        {"scene", scene_mb_}, {"bvh", bvh_mb_}, {"peak_while_loading", load_peak_mb_}, {"peak_after_bvh", bvh_peak_mb_},
        {"now", rss},         {"peak", peak}};
    j["ranks"] = group_.size();
    if (solution_.basis) {
      // The basis's exact tallies' FNV-1a hash: the same for any thread and rank count.
      std::uint64_t hash = 0xcbf29ce484222325ULL;
      for (const auto& t : solution_.tallies.basis)
        for (const sv::Tally& v : t)
          for (const std::uint64_t w : {v.low(), v.high()}) hash = (hash ^ w) * 0x100000001b3ULL;
      char hex[20];
      std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
      j["daylight_coefficients"] = {{"sky_mf", solution_.basis->patches.mf()},
                                    {"sky_patches", solution_.basis->patches.size()},
                                    {"suns", solution_.basis->suns.size()},
                                    {"sun_grid", {solution_.basis->sun_grid.rows(), solution_.basis->sun_grid.columns()}},
                                    {"sun_illuminance_lux", solution_.basis->sun_illuminance},
                                    {"functions", solution_.basis->size()},
                                    {"tallies_mb", static_cast<double>(solution_.tallies.basis.size()) * 48 / 1048576},
                                    {"tallies_hash", hex}};
    }
    return j;
  }

  void report() {
    const auto& T = solution_.tallies;
    const std::size_t unhit = solution_.unhit_triangles(scene());
    if (a_.as_json) {
      std::printf("%s\n", figures().dump(2).c_str());
    } else {
      std::printf(
          "%llu paths, %llu rays in %.3f s (%.3g rays/s), %u bounces, %s; escaped %.4g%%, back-face hits %llu%s\nwrote %s\n",
          static_cast<unsigned long long>(T.paths), static_cast<unsigned long long>(T.rays), solution_.seconds,
          static_cast<double>(T.rays) / std::max(solution_.seconds, 1e-12), solution_.settings.bounces,
          solution_.settings.sequence.c_str(), 100 * T.fraction_of_emitted(T.escaped),
          static_cast<unsigned long long>(T.back_face_hits),
          solver_->report().stopped_at ? (", terminated at " + std::to_string(*solver_->report().stopped_at) + " paths").c_str()
                                       : "",
          a_.output.c_str());
    }
    if (const sv::ClusterCounts c = sv::count_clusters(solution_.clusters(scene())); c.clusters && !a_.as_json)
      std::printf("%zu of %zu %s share %zu clusters of at least %u hits' worth (--cluster)\n", c.pieces,
                  mesh() ? mesh()->size() : scene().triangle_count(), mesh() ? "elements" : "triangles", c.clusters,
                  unsigned{solution_.settings.cluster_hits});
    if (unhit)
      std::fprintf(stderr,
                   "qmcrad-preprocess: note: %zu of %zu %s received no particle: their reflected radiance is 0 "
                   "(more paths, or they see no light)\n",
                   unhit, mesh() ? mesh()->size() : scene().triangle_count(), mesh() ? "elements" : "triangles");
    // Light from outside the scene (a sky, a sun, a parallel light) meets the outside of a
    // room's one-sided walls on its way in: expected there, a note; otherwise a warning.
    const bool outside = std::any_of(scene().light_sources().begin(), scene().light_sources().end(), [](const sc::Light& l) {
      return l.kind == sc::Light::Kind::Sky || l.kind == sc::Light::Kind::Sun || l.kind == sc::Light::Kind::Directional;
    });
    if (T.back_face_hits && outside)
      std::fprintf(stderr,
                   "qmcrad-preprocess: note: %llu particles hit the back of one-sided faces: light from outside the scene "
                   "meets the outside of its rooms, which absorbs it (or normals are flipped)\n",
                   static_cast<unsigned long long>(T.back_face_hits));
    else if (T.back_face_hits)
      std::fprintf(stderr,
                   "qmcrad-preprocess: warning: %llu particles hit the back of one-sided faces (flipped normals, or light "
                   "from outside a closed room?)\n",
                   static_cast<unsigned long long>(T.back_face_hits));
  }

  const Args& a_;
  const qmcrad::apps::Group& group_;
  std::chrono::steady_clock::time_point t0_;
  std::optional<sc::LoadedScene> loaded_;  // (set by load())
  sv::Solution solution_;
  std::unique_ptr<sc::RayCaster> caster_;
  sv::RefineOptions refine_;
  sv::SkyBasis basis_;  // --daylight-coefficients
  sv::SolveOptions options_;
  GroupDistribution distribution_{group_};
  std::unique_ptr<sv::Solver> solver_;
  double load_seconds_ = 0, scene_mb_ = 0, load_peak_mb_ = 0, bvh_seconds_ = 0, bvh_mb_ = 0, bvh_peak_mb_ = 0, setup_seconds_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  std::optional<qmcrad::apps::Group> group;
  try {
    group.emplace(qmcrad::apps::Group::join(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "qmcrad-preprocess: error: %s\n", e.what());
    return kFailure;
  }
  CLI::App app{"qmcrad-preprocess: the particle pass of quasi-Monte Carlo radiosity; writes a solution file"};
  Args a;
  app.add_option("SCENE", a.scene, "Scene file or mesh file")->required();
  app.add_option("-o,--output", a.output, "Solution file to write")->required();
  app.add_option("--sequence", a.sequence, "Sequence (qmcrad-seq --list)")->capture_default_str();
  app.add_option("--seed", a.seed, "Randomisation seed (a randomised sequence, lcg/icg, or padding only)")->capture_default_str();
  app.add_option("--paths", a.paths,
                 "Paths in total (default: the scene's [solver] paths, else 100000; "
                 "with --epsilon or --target-error: the most to trace)");
  auto* epsilon = app.add_option("--epsilon", a.epsilon, "Adaptive termination: stop when dE < E for --window windows")
                      ->check(CLI::PositiveNumber);
  app.add_option("--delta-n", a.delta_n, "Paths per window (needs --epsilon, or --replicates R >= 2)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--window", a.window, "Adaptive termination: windows in a row below epsilon")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->needs(epsilon);
  auto* replicates = app.add_option("--replicates", a.replicates,
                                    "R independently randomised replicates (seeds S .. S+R-1), "
                                    "summed; their spread estimates the error")
                         ->capture_default_str()
                         ->check(CLI::Range(1u, 1000u))
                         ->excludes(epsilon);
  app.add_option("--target-error", a.target_error,
                 "Stop when the area-weighted 95% half-width, relative, is below "
                 "this (needs --replicates R >= 2; checked every --delta-n paths)")
      ->check(CLI::PositiveNumber);
  auto* bounces =
      app.add_option("--bounces", a.bounces, "M: M + 1 segments per path at most (default: from the truncation tolerance)");
  app.add_option("--tolerance", a.tolerance,
                 "Truncation tolerance: the smallest M with rho_max^(M+2) below it (default: "
                 "1e-3 for truncated walks; 2^-53 for the others, whose cap then costs nothing)")
      ->check(CLI::Range(1e-300, 0.999999))
      ->excludes(bounces);
  std::string walks = "The walk:", layouts = "Where the bounces take their numbers from:";
  for (const sv::TerminationInfo& t : sv::termination_catalogue())
    walks += " " + std::string(t.name) + " (" + std::string(t.description) + ")";
  for (const sv::LayoutInfo& l : sv::layout_catalogue())
    layouts += " " + std::string(l.name) + " (" + std::string(l.description) + ")";
  layouts +=
      "; the element layout: roulette and truncated walks, no --resume, --epsilon, --replicates or MPI "
      "(docs/RESULTS.md section 7)";
  app.add_option("--termination", a.termination, walks)->capture_default_str()->check(CLI::IsMember(sv::termination_names()));
  app.add_option("--layout", a.layout, layouts)->capture_default_str()->check(CLI::IsMember(sv::layout_names()));
  app.add_option("--weight-window", a.weight_window,
                 "--termination hybrid: the path weight below which roulette "
                 "takes over (any value is unbiased; not kept in the solution)")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 1.0));
  app.add_option("--threads", a.threads, "Threads (default: all cores); results do not depend on it");
  qmcrad::apps::add_quality_option(app, a.quality);
  app.add_option("--resume", a.resume, "Continue this solution up to --paths in total")->excludes(replicates);
  app.add_flag("--analytic", a.analytic, "Every diffuse material becomes rho = 1/2, L0 = 1/2 (exact L = 1 when closed)");
  app.add_option("--analytic-reflectance", a.analytic_reflectance, "The analytic rho, as R or R,G,B (implies --analytic)")
      ->capture_default_str();
  app.add_option("--analytic-emission", a.analytic_emission, "The analytic L0, as E or E,G,B (implies --analytic)")
      ->capture_default_str();
  app.add_option("--export-ply", a.export_ply, "Also write the mesh (the element mesh) with per-face radiance (PLY)");
  app.add_option("--export-csv", a.export_csv, "Also write one CSV row per triangle (or element)");
  app.add_option(
         "--export-gltf", a.export_gltf,
         "Also write the element mesh as glTF 2.0 binary (.glb): smooth radiance as COLOR_0 (unlit), per-element values in "
         "its extras, the scene's cameras")
      ->check([](const std::string& v) {
        return v.size() > 4 && v.compare(v.size() - 4, 4, ".glb") == 0 ? std::string() : "must end in .glb";
      });
  app.add_option("--export-photometry", a.export_photometry,
                 "Also write illuminance (lx: minimum, mean, maximum, U0) and mean luminance (cd/m^2) over all elements, per "
                 "material and per named surface (CSV)");
  app.add_flag("--json", a.as_json, "Print the run's figures as one JSON object");
  app.add_flag("--daylight-coefficients", a.daylight,
               "A year's solution (qmcrad-render --weather): the scene's [site] under a unit sky in Reinhart patches "
               "(--sky-mf) and suns over the year's sun path (--sun-grid), each part's light kept apart (its own lights "
               "left out)");
  app.add_option("--sky-mf", a.sky_mf, "--daylight-coefficients: the sky's Reinhart subdivision (1: 145 patches; m: 144 m^2 + 1)")
      ->capture_default_str()
      ->check(CLI::Range(1, 16));
  app.add_option("--sun-grid", a.sun_grid,
                 "--daylight-coefficients: the suns, ROWSxCOLUMNS over the year's sun path: rows of declination from one "
                 "solstice to the other, columns of hour angle from sunrise to sunset (2 to 1000 each)")
      ->capture_default_str();
  app.add_option("--refine", a.refine,
                 "The element mesh: auto (refined from a pilot of the paths), none (one element "
                 "per triangle) or uniform:LEVEL (every triangle split into 4^LEVEL)")
      ->capture_default_str();
  app.add_option("--cluster", a.cluster,
                 "Whole triangles of one surface too small for the paths share one estimate: auto (16 hits a "
                 "cluster; off with --analytic), off, or K, the hits a cluster must hold before it is split")
      ->capture_default_str();
  app.add_option("--refine-tolerance", a.refine_tolerance, "--refine auto: relative variation not worth a split")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--max-elements", a.max_elements, "--refine auto: the element budget (default: triangles + 2^20)");
  app.add_option("--refine-paths", a.refine_paths,
                 "--refine auto: the pilot, the first paths the mesh is decided from (default 2^19 truncated walks, "
                 "2^21 of the other walks)")
      ->check(CLI::PositiveNumber);
  app.add_option("--max-level", a.max_level, "--refine auto: the deepest element level")
      ->capture_default_str()
      ->check(CLI::Range(0u, 15u));
  // The rules between options that depend on values (the rest are CLI11's needs/excludes,
  // listed by --help); --seed is checked once the sequence's dimensions are known.
  const auto rules = [&] {
    using qmcrad::apps::given, qmcrad::apps::only_with;
    only_with(app, "--delta-n", given(app, "--epsilon") || a.replicates > 1, "--epsilon or --replicates R (R >= 2)");
    only_with(app, "--target-error", a.replicates > 1, "--replicates R (R >= 2)");
    for (const char* o : {"--sky-mf", "--sun-grid"}) only_with(app, o, a.daylight, "--daylight-coefficients");
    {
      unsigned rows = 0, columns = 0;
      char x = 0, extra = 0;
      if (std::sscanf(a.sun_grid.c_str(), "%u%c%u%c", &rows, &x, &columns, &extra) != 3 || x != 'x' || rows < 2 || columns < 2 ||
          rows > 1000 || columns > 1000)
        throw BadCommandLine("--sun-grid " + a.sun_grid + ": ROWSxCOLUMNS, 2 to 1000 each (such as 13x25)");
      a.sun_rows = static_cast<int>(rows);
      a.sun_columns = static_cast<int>(columns);
    }
    if (a.daylight && a.analytic) throw BadCommandLine("--daylight-coefficients and --analytic: one at a time");
    only_with(app, "--weight-window", a.termination == "hybrid", "--termination hybrid");
    if (a.layout == "element") {
      if (a.termination != "roulette" && a.termination != "truncated")
        throw BadCommandLine("--layout element walks roulette and truncated walks, not " + a.termination);
      for (const char* o : {"--resume", "--epsilon", "--replicates"})
        if (given(app, o)) throw BadCommandLine(std::string("--layout element traces whole arrays in one run: not with ") + o);
    }
    if (given(app, "--analytic-reflectance") || given(app, "--analytic-emission")) a.analytic = true;
    a.seed_given = given(app, "--seed");
    if (!a.quality.empty()) {
      if (given(app, "--epsilon") || a.replicates > 1)
        throw BadCommandLine("--quality sets the paths: not with --epsilon or --replicates (give --paths instead)");
      if (!given(app, "--paths")) a.paths = sv::quality_level(a.quality).paths;
    }
    // Replicates work on the scene's triangles: their default is --refine none.
    if (a.replicates > 1 && !given(app, "--refine")) a.refine = "none";
    try {
      const sv::RefineOptions r = sv::parse_refine(a.refine);
      if (a.replicates > 1 && r.mode != sv::RefineMode::None)
        throw BadCommandLine("--replicates works on the scene's triangles: it needs --refine none");
      for (const char* o : {"--refine-tolerance", "--max-elements", "--refine-paths", "--max-level"})
        only_with(app, o, r.mode == sv::RefineMode::Auto && !given(app, "--resume"), "--refine auto (and no --resume)");
      if (given(app, "--resume") && given(app, "--refine"))
        throw BadCommandLine("--resume goes on on the solution's own elements: --refine cannot change them");
    } catch (const std::invalid_argument& e) {
      throw BadCommandLine(e.what());
    }
  };
  if (const auto exit = qmcrad::apps::parse_command_line(app, argc, argv, "qmcrad-preprocess", rules)) return *exit;
  int code = kFailure;
  std::string message;
  try {
    return Preprocess(a, *group).run();
  } catch (const std::exception& e) {
    using qmcrad::apps::on;
    code = qmcrad::apps::exit_code(e, kFailure, on<qmc::QmcError>(kBadCommandLine), on<sc::SceneError>(kBadInput),
                                   on<sv::SolutionError>(kBadInput),
                                   on<std::invalid_argument>(kBadInput));  // e.g. rho = 1
    message = e.what();
  }
  // Under MPI every failing rank says which it is; then the whole job ends with the code
  // (before rank 0 writes anything, or instead of its reporting).
  if (group->size() > 1)
    std::fprintf(stderr, "qmcrad-preprocess: error: rank %d of %d: %s\n", group->rank(), group->size(), message.c_str());
  else
    std::fprintf(stderr, "qmcrad-preprocess: error: %s\n", message.c_str());
  group->abort(code);
  return code;
}
