// qmcrad-study termination: the paper's Table 1 (docs/ALGORITHM.md section 6): paths needed for
// adaptive termination (dE < epsilon for T windows of delta-N paths) in the realistic
// setting, for M = 6 as the paper and the default M. The scenes named by --analytic-scenes
// (default: cube, as in the paper) and any scene that emits nothing run in the analytic
// setting. One run per sequence answers
// every epsilon: it goes on until the smallest stops it (or --max-paths).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <thread>
#include <tuple>

#include "qmcrad/solver/solve.hpp"
#include "qmcrad/solver/stopping.hpp"
#include "qmcrad/solver/walk.hpp"

#include "common/timing.hpp"
#include "study.hpp"

namespace qmcrad::study {
namespace {

struct PaperN {
  double epsilon;
  const char* sequence;
  std::uint64_t cube, living_room, office, teapot;
};
constexpr PaperN kTable1[] = {
    {1e-3, "lcg", 42000, 36000, 48000, 31000},        {1e-3, "halton", 33000, 36000, 28000, 29000},
    {1e-3, "sobol", 30000, 35000, 30000, 24000},      {3.3e-4, "lcg", 100000, 99000, 149000, 102000},
    {3.3e-4, "halton", 92000, 100000, 72000, 85000},  {1e-4, "lcg", 330000, 343000, 439000, 334000},
    {1e-4, "halton", 266000, 305000, 235000, 238000}, {1e-4, "faure", 276000, 283000, 276000, 219000},
    {1e-4, "sobol", 310000, 298000, 253000, 228000},
};

std::optional<std::uint64_t> paper_n(double epsilon, const std::string& sequence, const std::string& scene) {
  for (const auto& v : kTable1)
    if (std::abs(v.epsilon - epsilon) < 1e-9 && sequence == v.sequence) {
      if (scene == "cube") return v.cube;
      if (scene == "living-room") return v.living_room;
      if (scene == "office") return v.office;
      if (scene == "teapot-box") return v.teapot;
    }
  return std::nullopt;
}

struct Run {
  std::string scene, sequence, bounces_label;
  std::uint32_t bounces = 0, replicate = 0;
  double epsilon = 0;
  std::optional<std::uint64_t> paths;  ///< nothing: not terminated within --max-paths
  double seconds = 0;
  double delta_sigma_w = std::nan("");  ///< at termination, analytic scenes only
};

struct Agg {
  MeanCi paths, seconds, dsw;
  std::uint32_t bounces = 0;
  std::size_t not_terminated = 0;
};
using Key = std::tuple<std::string, std::string, std::string, double>;  // scene, M label, sequence, epsilon
using Aggregates = std::map<Key, Agg>;

// What every step of the mode shares.
struct Plan {
  const Options& o;
  std::vector<double> eps;                 // descending
  std::vector<std::string> bounce_labels;  // numbers or "auto"
  unsigned threads;
};

Plan plan_of(const Options& o) {
  Plan p{o, o.epsilons, o.bounces.empty() ? std::vector<std::string>{"6", "auto"} : o.bounces,
         o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency())};
  std::sort(p.eps.rbegin(), p.eps.rend());
  for (const auto& s : o.sequences)
    if (!qmc::sequence_info(qmc::parse_sequence(s)).extensible)
      throw BadCommandLine("termination: " + s + " is a point set, not extensible: it cannot terminate adaptively");
  return p;
}

// One replicate traced window by window until the rule stops for the smallest epsilon (or
// the cap); the dE history then answers for every epsilon.
void measure_replicate(const Plan& plan, const Prepared& p, const std::string& bl, std::uint32_t bounces, const std::string& seq,
                       std::uint32_t r, std::uint32_t R, std::vector<Run>& runs) {
  const Options& o = plan.o;
  const std::uint32_t dims = solver::walk_dimensions(bounces);
  solver::SolverSettings settings;
  settings.sequence = seq;
  settings.seed = solver::replicate_seed(seq, o.seed, r, R, o.max_paths, dims);  // one run per replicate
  settings.bounces = bounces;
  settings.termination = solver::Termination::Truncated;
  settings.analytic = p.analytic;
  solver::SolveOptions so;
  so.paths = o.max_paths;
  so.refine.mode = solver::RefineMode::None;
  so.epsilon = plan.eps.back();
  so.delta_n = o.delta_n;
  so.window = o.window;
  so.threads = plan.threads;
  so.fingerprint = p.fingerprint;
  solver::Solver solver(p.scene, *p.caster, settings, so);
  std::vector<double> seconds, dsw;  // after each window
  const auto t0 = std::chrono::steady_clock::now();
  solver.run({}, [&](const solver::SolveProgress& pr) {
    seconds.push_back(apps::seconds_since(t0));
    dsw.push_back(p.analytic ? solver::solution_errors(*pr.solution, nullptr).delta_sigma_w : std::nan(""));
  });
  const std::vector<double>& history = solver.report().delta_e;
  for (const double e : plan.eps) {
    Run run;
    run.scene = p.label;
    run.sequence = seq;
    run.bounces_label = bl;
    run.bounces = bounces;
    run.replicate = r;
    run.epsilon = e;
    if (const auto w = solver::DeltaEStop::windows_to_stop(history, e, o.window)) {
      run.paths = *w * o.delta_n;
      run.seconds = seconds[*w - 1];
      run.delta_sigma_w = dsw[*w - 1];
    }
    runs.push_back(run);
  }
}

// Every scene x M x sequence x replicate; the scenes' labels and which ran analytic.
std::vector<Run> measure(const Plan& plan, std::vector<std::string>& labels, std::map<std::string, bool>& analytic_scene) {
  const Options& o = plan.o;
  std::size_t steps = 0;
  for (const auto& seq : o.sequences) steps += replicable(seq) ? o.replicates : 1;
  Progress progress(steps * o.scenes.size() * plan.bounce_labels.size());
  std::vector<Run> runs;
  for (const std::string& path : o.scenes) {
    const bool analytic =
        std::find(o.analytic_scenes.begin(), o.analytic_scenes.end(), scene_label(path)) != o.analytic_scenes.end();
    const auto p = prepare(path, analytic ? Setting::Analytic : Setting::AnalyticIfNoLight);
    labels.push_back(p->label);
    analytic_scene[p->label] = p->analytic;
    for (const std::string& bl : plan.bounce_labels) {
      const std::uint32_t bounces =
          bl == "auto" ? solver::default_bounces(p->scene.max_diffuse_reflectance()) : static_cast<std::uint32_t>(std::stoul(bl));
      for (const std::string& seq : o.sequences) {
        const std::uint32_t R = replicable(seq) ? o.replicates : 1;
        for (std::uint32_t r = 0; r < R; ++r) {
          progress.step(p->label + " M = " + std::to_string(bounces) + " " + seq + " replicate " + std::to_string(r + 1) + "/" +
                        std::to_string(R));
          measure_replicate(plan, *p, bl, bounces, seq, r, R, runs);
        }
      }
    }
  }
  return runs;
}

std::string run_row(const Run& r) {
  return r.scene + "," + r.sequence + "," + std::to_string(r.bounces) + "," + std::to_string(r.replicate) + "," + num(r.epsilon) +
         "," + (r.paths ? std::to_string(*r.paths) : std::string("")) + "," + (r.paths ? num(r.seconds, 6) : std::string("")) +
         "," + (r.paths ? num(r.delta_sigma_w, 6) : std::string("")) + "\n";
}

Aggregates aggregate(const std::vector<Run>& runs) {
  Aggregates agg;
  std::map<Key, std::vector<const Run*>> groups;
  for (const Run& r : runs) groups[{r.scene, r.bounces_label, r.sequence, r.epsilon}].push_back(&r);
  for (const auto& [key, g] : groups) {
    Agg a;
    std::vector<double> n, s, d;
    for (const Run* r : g) {
      a.bounces = r->bounces;
      if (!r->paths) {
        ++a.not_terminated;
        continue;
      }
      n.push_back(static_cast<double>(*r->paths));
      s.push_back(r->seconds);
      if (!std::isnan(r->delta_sigma_w)) d.push_back(r->delta_sigma_w);
    }
    a.paths = mean_ci(n);
    a.seconds = mean_ci(s);
    a.dsw = mean_ci(d);
    agg[key] = a;
  }
  return agg;
}

std::string aggregate_csv(const Aggregates& agg) {
  std::string csv = "scene,bounces,sequence,epsilon,replicates,not_terminated,paths,paths_ci,seconds,delta_sigma_w\n";
  for (const auto& [key, a] : agg) {
    const auto& [scene, bl, seq, e] = key;
    csv += scene + "," + std::to_string(a.bounces) + "," + seq + "," + num(e) + "," +
           std::to_string(a.paths.n + a.not_terminated) + "," + std::to_string(a.not_terminated) + "," + num(a.paths.mean, 8) +
           "," + num(a.paths.half_width, 3) + "," + num(a.seconds.mean, 4) + "," + num(a.dsw.mean, 4) + "\n";
  }
  return csv;
}

// Table 1 for one M: paths to terminate per epsilon and sequence, beside the paper's (M = 6).
std::string table_for(const Plan& plan, const Aggregates& agg, const std::vector<std::string>& labels, const std::string& bl) {
  std::vector<std::string> header{"ε", "sequence"};
  for (const auto& l : labels) {
    std::uint32_t m = 0;
    for (const auto& [key, a] : agg)
      if (std::get<0>(key) == l && std::get<1>(key) == bl) m = a.bounces;
    header.push_back(l + " (M = " + std::to_string(m) + ")");
  }
  std::vector<std::vector<std::string>> rows;
  for (const double e : plan.eps)
    for (const auto& seq : plan.o.sequences) {
      std::vector<std::string> row{num(e), seq};
      for (const auto& l : labels) {
        const auto it = agg.find({l, bl, seq, e});
        std::string cell = "-";
        if (it != agg.end()) {
          const Agg& a = it->second;
          cell = a.paths.n ? count_with_ci(a.paths) : "> max";
          if (a.paths.n && a.not_terminated) cell += " (" + std::to_string(a.not_terminated) + " > max)";
          if (a.paths.n) cell += ", " + num(a.seconds.mean, 2) + " s";
          if (a.dsw.n) cell += ", Δσw " + num(a.dsw.mean, 2);
        }
        if (bl == "6")
          if (const auto v = paper_n(e, seq, l)) cell += " (" + std::to_string(*v) + ")";
        row.push_back(cell);
      }
      rows.push_back(row);
    }
  return "\n## M = " + (bl == "auto" ? std::string("default (ρ_max^(M+2) < 10^-3)") : bl) + "\n\n" + markdown_table(header, rows);
}

// Paths to terminate over epsilon, one line per sequence and M.
Plot plot_for(const Plan& plan, const Aggregates& agg, const std::string& l) {
  const Options& o = plan.o;
  Plot plot{"termination-" + l + ".png",
            l + ": paths to terminate over {/Symbol e} (T = " + std::to_string(o.window) + ")",
            "{/Symbol e}",
            "paths",
            true,
            true,
            {}};
  for (const std::string& bl : plan.bounce_labels)
    for (std::size_t q = 0; q < o.sequences.size(); ++q) {
      const std::string& seq = o.sequences[q];
      Series s{seq + " M = " + bl, {}, {}, bl != plan.bounce_labels.front(), false, static_cast<int>(q + 1)};
      for (const double e : plan.eps)
        if (const auto it = agg.find({l, bl, seq, e}); it != agg.end() && it->second.paths.n) {
          s.x.push_back(e);
          s.y.push_back(it->second.paths.mean);
        }
      plot.series.push_back(s);
    }
  return plot;
}

}  // namespace

void run_termination(const Options& o, Output& out) {
  const Plan plan = plan_of(o);
  std::vector<std::string> labels;
  std::map<std::string, bool> analytic_scene;
  const std::vector<Run> runs = measure(plan, labels, analytic_scene);

  std::string all = "scene,sequence,bounces,replicate,epsilon,paths,seconds,delta_sigma_w\n";
  for (const Run& r : runs) all += run_row(r);
  out.write("termination-runs.csv", all);
  const Aggregates agg = aggregate(runs);
  out.write("termination.csv", aggregate_csv(agg));

  std::string md = "# qmcrad-study termination\n\n`" + o.command_line + "`\n\nMachine: " + machine_description() + "; " +
                   std::to_string(plan.threads) + " threads. ΔN = " + std::to_string(o.delta_n) +
                   ", T = " + std::to_string(o.window) + ", at most " + std::to_string(o.max_paths) +
                   " paths. Randomised and pseudo-random sequences: " + std::to_string(o.replicates) +
                   " replicates, mean ± 95% half-width. Cells: paths to terminate (the paper's Table 1 value); "
                   "\"> max\": not terminated within the cap.\n";
  for (const auto& [label, analytic] : analytic_scene)
    if (analytic)
      md += "\n" + label +
            " runs in the analytic setting (ρ = L0 = 1/2 everywhere), as the paper's cube; "
            "its cells add Δσw at termination.\n";
  for (const std::string& bl : plan.bounce_labels) md += table_for(plan, agg, labels, bl);
  std::vector<Plot> plots;
  for (const auto& l : labels) plots.push_back(plot_for(plan, agg, l));
  out.report("termination", plots, std::move(md));
}

}  // namespace qmcrad::study
