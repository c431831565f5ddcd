// qmcrad-study analytic: the paper's Tables 2 and 3 (docs/ALGORITHM.md section 6). Every scene
// in the furnace setting (rho = L0 = 1/2, exact L = 1 on a closed scene); per sequence,
// walk termination and N: delta sigma, delta sigma_w and seconds, with replicates for the
// randomised and pseudo-random sequences, the slopes of log error over log N, and the
// truncated walks against roulette by error times seconds.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <thread>
#include <tuple>

#include "qmcrad/solver/walk.hpp"

#include "common/timing.hpp"
#include "study.hpp"

namespace qmcrad::study {
namespace {

struct Run {
  std::string scene;
  std::size_t triangles = 0;
  std::string sequence, termination;
  std::uint32_t bounces = 0, replicate = 0;
  std::uint64_t seed = 0, paths = 0, rays = 0;
  double seconds = 0, delta_sigma = 0, delta_sigma_w = 0, rmse_area = 0, max_error = 0, escaped = 0;
  std::size_t unhit = 0;
};

struct Aggregate {
  MeanCi ds, dsw, seconds;
  double rays_per_path = 0, escaped = 0;
  std::size_t unhit = 0;  ///< the largest over the replicates
  double unhit_mean = 0;
};

// The paper's printed values (docs/ALGORITHM.md section 6), by our scene labels.
struct PaperValue {
  const char* scene;
  const char* sequence;
  std::uint64_t n;
  const char* value;
};
constexpr PaperValue kTable2[] = {
    {"cube", "lcg", 1000, "0.0648"},           {"cube", "icg", 1000, "0.0469"},
    {"cube", "halton", 1000, "0.0376"},        {"cube", "faure", 1000, "0.0458"},
    {"cube", "sobol", 1000, "0.0459"},         {"cube", "lcg", 10000, "0.0139"},
    {"cube", "icg", 10000, "0.0150"},          {"cube", "halton", 10000, "0.0101"},
    {"cube", "faure", 10000, "0.0155"},        {"cube", "sobol", 10000, "0.0153"},
    {"cube", "lcg", 100000, "0.00417"},        {"cube", "icg", 100000, "0.00426"},
    {"cube", "halton", 100000, "0.00389"},     {"cube", "faure", 100000, "0.0139 (sic)"},
    {"cube", "sobol", 100000, "0.00347"},      {"living-room", "lcg", 100000, "0.641"},
    {"living-room", "icg", 100000, "0.551"},   {"living-room", "halton", 100000, "0.525"},
    {"living-room", "faure", 100000, "0.727"}, {"living-room", "sobol", 100000, "0.574"},
    {"office", "lcg", 100000, "0.137"},        {"office", "icg", 100000, "0.127"},
    {"office", "halton", 100000, "0.137"},     {"office", "faure", 100000, "0.136"},
    {"office", "sobol", 100000, "0.140"},      {"teapot-box", "lcg", 100000, "0.461"},
    {"teapot-box", "icg", 100000, "0.438"},    {"teapot-box", "halton", 100000, "0.435"},
    {"teapot-box", "faure", 100000, "0.413"},  {"teapot-box", "sobol", 100000, "0.422"},
};
constexpr PaperValue kTable3[] = {
    {"cube", "lcg", 100000, "4.8e-4"},
    {"cube", "halton", 100000, "4.0e-4"},
    {"cube", "faure", 100000, "4.0e-4"},
    {"living-room", "lcg", 100000, "2.8e-3"},
    {"living-room", "icg", 100000, "2.8e-3"},
    {"living-room", "halton", 100000, "2.8e-3"},
    {"living-room", "faure", 100000, "2.8e-3"},
    {"living-room", "sobol", 100000, "2.8e-3"},
    {"office", "lcg", 100000, "6.6e-3"},
    {"office", "icg", 100000, "6.6e-3"},
    {"office", "halton", 100000, "6.6e-3"},
    {"office", "faure", 100000, "6.6e-3"},
    {"office", "sobol", 100000, "6.6e-3"},
    {"teapot-box", "lcg", 100000, "5.4e-4 .. 6.1e-4"},
    {"teapot-box", "icg", 100000, "5.4e-4 .. 6.1e-4"},
    {"teapot-box", "halton", 100000, "5.4e-4 .. 6.1e-4"},
    {"teapot-box", "faure", 100000, "5.4e-4 .. 6.1e-4"},
    {"teapot-box", "sobol", 100000, "5.4e-4 .. 6.1e-4"},
};

template <std::size_t K>
const char* paper(const PaperValue (&table)[K], const std::string& scene, const std::string& sequence, std::uint64_t n) {
  for (const auto& v : table)
    if (scene == v.scene && sequence == v.sequence && n == v.n) return v.value;
  return nullptr;
}

std::uint32_t bounces_of(const Options& o) {
  if (o.bounces.empty()) return 29;  // the paper's M for the analytic test
  if (o.bounces.size() > 1) throw BadCommandLine("analytic: give one --bounces (the analytic test uses one M)");
  if (o.bounces[0] == "auto") return solver::default_bounces(0.5);
  return static_cast<std::uint32_t>(std::stoul(o.bounces[0]));
}

std::string csv_header() {
  return "scene,triangles,sequence,termination,bounces,paths,replicates,delta_sigma,delta_sigma_ci,delta_sigma_w,"
         "delta_sigma_w_ci,rms,seconds,seconds_ci,rays_per_path,unhit_triangles,escaped_fraction\n";
}

}  // namespace

namespace {

using Key = std::tuple<std::string, std::string, std::string, std::uint64_t>;  // scene, sequence, termination, N
using Aggregates = std::map<Key, Aggregate>;

// What every step of the mode shares.
struct Plan {
  const Options& o;
  std::uint32_t bounces, dims;
  std::vector<std::uint64_t> ns;  // sorted, distinct
  unsigned threads;
};

Plan plan_of(const Options& o) {
  Plan p{o, bounces_of(o), 0, o.paths, o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency())};
  p.dims = solver::walk_dimensions(p.bounces);
  std::sort(p.ns.begin(), p.ns.end());
  p.ns.erase(std::unique(p.ns.begin(), p.ns.end()), p.ns.end());
  return p;
}

// One replicate of one sequence and termination on one scene, at every N: an extensible
// sequence goes on from the previous N (the tallies do not depend on the split, so the time
// to reach N is a run of N paths); a point set (Hammersley) is a new set of N points.
void measure_replicate(const Plan& plan, const Prepared& p, const std::string& seq, const std::string& term, std::uint32_t r,
                       std::uint32_t R, Progress& progress, std::vector<Run>& runs) {
  const bool extensible = qmc::sequence_info(qmc::parse_sequence(seq)).extensible;
  const solver::WalkOptions walk{plan.bounces, solver::parse_termination(term)};
  const std::uint32_t dims = solver::walk_dimensions(plan.bounces, walk.termination == solver::Termination::Discrete);
  const std::uint64_t seed = solver::replicate_seed(seq, plan.o.seed, r, R, plan.ns.back(), dims);
  solver::Tallies t;
  std::uint64_t done = 0;
  double seconds = 0;
  std::optional<qmc::Sequence> sequence;
  for (const std::uint64_t n : plan.ns) {
    progress.step(p.label + " " + seq + " " + term + " replicate " + std::to_string(r + 1) + "/" + std::to_string(R) +
                  " N = " + std::to_string(n));
    if (!extensible || !sequence) {
      sequence.emplace(solver::walk_sequence(seq, dims, seed, extensible ? plan.ns.back() : n));
      t = {};
      done = 0;
      seconds = 0;
    }
    const auto t0 = std::chrono::steady_clock::now();
    p.pass->trace(*sequence, walk, done, n - done, plan.threads, t);
    seconds += apps::seconds_since(t0);
    done = n;
    const solver::Solution s = solution_of(p, t);
    const solver::SolutionErrors e = solver::solution_errors(s, nullptr);
    Run run;
    run.scene = p.label;
    run.triangles = p.scene.triangle_count();
    run.sequence = seq;
    run.termination = term;
    run.bounces = plan.bounces;
    run.replicate = r;
    run.seed = seed;
    run.paths = n;
    run.rays = t.rays;
    run.seconds = seconds;
    run.delta_sigma = e.delta_sigma;
    run.delta_sigma_w = e.delta_sigma_w;
    run.rmse_area = e.rmse_area;
    run.max_error = e.max_error;
    run.unhit = s.unhit_triangles(p.scene);
    run.escaped = t.fraction_of_emitted(t.escaped);
    runs.push_back(run);
  }
}

// Every scene x sequence x termination x replicate x N.
std::vector<Run> measure(const Plan& plan, std::vector<std::pair<std::string, std::size_t>>& scene_sizes) {
  const Options& o = plan.o;
  std::size_t steps = 0;
  for (const auto& seq : o.sequences) steps += (replicable(seq) ? o.replicates : 1) * plan.ns.size();
  Progress progress(steps * o.scenes.size() * o.terminations.size());
  std::vector<Run> runs;
  for (const std::string& path : o.scenes) {
    const auto p = prepare(path, Setting::Analytic);
    scene_sizes.emplace_back(p->label, p->scene.triangle_count());
    for (const std::string& seq : o.sequences) {
      const std::uint32_t R = replicable(seq) ? o.replicates : 1;
      for (const std::string& term : o.terminations)
        for (std::uint32_t r = 0; r < R; ++r) measure_replicate(plan, *p, seq, term, r, R, progress, runs);
    }
  }
  return runs;
}

std::string run_row(const Run& r) {
  return r.scene + "," + std::to_string(r.triangles) + "," + r.sequence + "," + r.termination + "," + std::to_string(r.bounces) +
         "," + std::to_string(r.replicate) + "," + std::to_string(r.seed) + "," + std::to_string(r.paths) + "," +
         std::to_string(r.rays) + "," + num(r.seconds, 6) + "," + num(r.delta_sigma, 6) + "," + num(r.delta_sigma_w, 6) + "," +
         num(r.rmse_area, 6) + "," + num(r.max_error, 6) + "," + std::to_string(r.unhit) + "," + num(r.escaped, 6) + "\n";
}

// The replicates of each (scene, sequence, termination, N), aggregated.
Aggregates aggregate(const std::vector<Run>& runs) {
  Aggregates agg;
  std::map<Key, std::vector<const Run*>> groups;
  for (const Run& r : runs) groups[{r.scene, r.sequence, r.termination, r.paths}].push_back(&r);
  for (const auto& [key, g] : groups) {
    std::vector<double> ds, dsw, sec;
    Aggregate a;
    double rays = 0;
    for (const Run* r : g) {
      ds.push_back(r->delta_sigma);
      dsw.push_back(r->delta_sigma_w);
      sec.push_back(r->seconds);
      rays += static_cast<double>(r->rays) / static_cast<double>(r->paths);
      a.escaped += r->escaped / static_cast<double>(g.size());
      a.unhit = std::max(a.unhit, r->unhit);
      a.unhit_mean += static_cast<double>(r->unhit) / static_cast<double>(g.size());
    }
    a.ds = mean_ci(ds);
    a.dsw = mean_ci(dsw);
    a.seconds = mean_ci(sec);
    a.rays_per_path = rays / static_cast<double>(g.size());
    agg[key] = a;
  }
  return agg;
}

std::string aggregate_csv(const Plan& plan, const Aggregates& agg,
                          const std::vector<std::pair<std::string, std::size_t>>& sizes) {
  std::string csv = csv_header();
  for (const auto& [key, a] : agg) {
    const auto& [scene, seq, term, n] = key;
    std::size_t k = 0;
    for (const auto& [label, size] : sizes)
      if (label == scene) k = size;
    csv += scene + "," + std::to_string(k) + "," + seq + "," + term + "," + std::to_string(plan.bounces) + "," +
           std::to_string(n) + "," + std::to_string(a.ds.n) + "," + num(a.ds.mean, 6) + "," + num(a.ds.half_width, 3) + "," +
           num(a.dsw.mean, 6) + "," + num(a.dsw.half_width, 3) + "," + num(std::sqrt(a.ds.mean), 6) + "," +
           num(a.seconds.mean, 6) + "," + num(a.seconds.half_width, 3) + "," + num(a.rays_per_path, 4) + "," +
           std::to_string(a.unhit) + "," + num(a.escaped, 4) + "\n";
  }
  return csv;
}

// A scene's notes: the power an open scene loses, and the triangles no particle reached.
std::string scene_notes(const Plan& plan, const Aggregates& agg, const std::string& label) {
  const Options& o = plan.o;
  std::string md;
  double escaped = 0;
  bool any_unhit = false;
  for (const auto& [key, a] : agg)
    if (std::get<0>(key) == label) {
      escaped = std::max(escaped, a.escaped);
      any_unhit = any_unhit || a.unhit > 0;
    }
  if (escaped > 0)
    md += "\nThe scene is open: up to " + num(100 * escaped) + "% of the power escapes, so L = 1 is not its exact solution.\n";
  if (any_unhit) {
    // Triangles no particle reached have L_A = 0: an error of 1/2 each, which dominates
    // delta sigma (unweighted) until N is large enough to reach the smallest triangle.
    std::vector<std::string> header{"N"};
    for (const auto& s : o.sequences) header.push_back(s);
    std::vector<std::vector<std::string>> rows;
    for (const std::uint64_t n : plan.ns) {
      std::vector<std::string> row{power_of_ten(n)};
      for (const auto& s : o.sequences) {
        const auto it = agg.find({label, s, o.terminations.front(), n});
        row.push_back(it == agg.end() ? "-" : num(it->second.unhit_mean, 4));
      }
      rows.push_back(row);
    }
    md += "\n### Triangles no particle reached (mean over replicates), " + o.terminations.front() +
          " walks\n\nEach has L_A = 0, an error of 1/2.\n\n" + markdown_table(header, rows);
  }
  return md;
}

// Delta sigma, delta sigma_w and seconds per N and sequence, beside the paper's values.
std::string error_tables(const Plan& plan, const Aggregates& agg, const std::string& label, const std::string& term) {
  const Options& o = plan.o;
  std::vector<std::string> header{"N"};
  for (const auto& s : o.sequences) header.push_back(s);
  std::vector<std::vector<std::string>> rows_ds, rows_dsw, rows_sec;
  for (const std::uint64_t n : plan.ns) {
    std::vector<std::string> a{power_of_ten(n)}, b{power_of_ten(n)}, c{power_of_ten(n)};
    for (const auto& s : o.sequences) {
      const auto it = agg.find({label, s, term, n});
      if (it == agg.end()) {
        a.push_back("-"), b.push_back("-"), c.push_back("-");
        continue;
      }
      std::string cell = with_ci(it->second.ds) + " (√ " + num(std::sqrt(it->second.ds.mean)) + ")";
      if (const char* v = paper(kTable2, label, s, n)) cell += "; paper " + std::string(v);
      a.push_back(cell);
      std::string cellw = with_ci(it->second.dsw);
      if (const char* v = paper(kTable3, label, s, n)) cellw += "; paper " + std::string(v);
      b.push_back(cellw);
      c.push_back(num(it->second.seconds.mean) + " (" + num(it->second.rays_per_path) + " rays/path)");
    }
    rows_ds.push_back(a);
    rows_dsw.push_back(b);
    rows_sec.push_back(c);
  }
  return "\n### Δσ (√Δσ), " + term + " walks\n\n" + markdown_table(header, rows_ds) + "\n### Δσw, " + term + " walks\n\n" +
         markdown_table(header, rows_dsw) + "\n### Seconds per run, " + term + " walks\n\n" + markdown_table(header, rows_sec);
}

// The slopes of log error over log N.
std::string slope_table(const Plan& plan, const Aggregates& agg, const std::string& label) {
  const Options& o = plan.o;
  std::vector<std::string> header{"sequence"};
  for (const auto& term : o.terminations) {
    header.push_back("slope Δσ, " + term);
    header.push_back("slope Δσw, " + term);
  }
  std::vector<std::vector<std::string>> rows;
  for (const auto& s : o.sequences) {
    std::vector<std::string> row{s};
    for (const auto& term : o.terminations) {
      std::vector<double> x, y, yw;
      for (const std::uint64_t n : plan.ns)
        if (const auto it = agg.find({label, s, term, n}); it != agg.end()) {
          x.push_back(static_cast<double>(n));
          y.push_back(it->second.ds.mean);
          yw.push_back(it->second.dsw.mean);
        }
      row.push_back(num(log_slope(x, y)));
      row.push_back(num(log_slope(x, yw)));
    }
    rows.push_back(row);
  }
  return "\n### Convergence rate: slope of log error over log N (−1 is Monte Carlo's for a mean square)\n\n" +
         markdown_table(header, rows);
}

// Truncated walks against roulette by error x seconds (lower is better), when both ran.
std::string truncated_vs_roulette(const Plan& plan, const Aggregates& agg, const std::string& label) {
  const Options& o = plan.o;
  if (std::find(o.terminations.begin(), o.terminations.end(), "truncated") == o.terminations.end() ||
      std::find(o.terminations.begin(), o.terminations.end(), "roulette") == o.terminations.end())
    return "";
  std::vector<std::string> header{"sequence"};
  for (const std::uint64_t n : plan.ns) header.push_back(power_of_ten(n));
  std::vector<std::vector<std::string>> rows, rows_n;
  for (const auto& s : o.sequences) {
    std::vector<std::string> row{s}, row_n{s};
    for (const std::uint64_t n : plan.ns) {
      const auto a = agg.find({label, s, "truncated", n}), b = agg.find({label, s, "roulette", n});
      if (a == agg.end() || b == agg.end()) {
        row.push_back("-");
        row_n.push_back("-");
        continue;
      }
      row.push_back(num(a->second.ds.mean * a->second.seconds.mean / (b->second.ds.mean * b->second.seconds.mean)));
      row_n.push_back(num(a->second.ds.mean / b->second.ds.mean));
    }
    rows.push_back(row);
    rows_n.push_back(row_n);
  }
  return "\n### Truncated over roulette: Δσ × seconds (above 1: roulette is cheaper for the same error)\n\n" +
         markdown_table(header, rows) +
         "\n### Truncated over roulette: Δσ at the same N (below 1: truncated walks are better per path)\n\n" +
         markdown_table(header, rows_n);
}

// Error over N and over seconds, one line per sequence (roulette dashed).
void scene_plots(const Plan& plan, const Aggregates& agg, const std::string& label, std::vector<Plot>& plots) {
  const Options& o = plan.o;
  Plot by_n{"analytic-" + label + "-error.png",
            label + ": {/Symbol Ds} over N (furnace, M = " + std::to_string(plan.bounces) + ")",
            "paths N",
            "{/Symbol Ds}",
            true,
            true,
            {}};
  Plot by_t{"analytic-" + label + "-time.png",
            label + ": {/Symbol Ds} over seconds (" + std::to_string(plan.threads) + " threads)",
            "seconds",
            "{/Symbol Ds}",
            true,
            true,
            {}};
  for (const auto& term : o.terminations)
    for (std::size_t q = 0; q < o.sequences.size(); ++q) {
      const std::string& s = o.sequences[q];
      Series a{s + (o.terminations.size() > 1 ? " " + term : ""), {}, {}, term == "roulette", false, static_cast<int>(q + 1)};
      Series b = a;
      for (const std::uint64_t n : plan.ns)
        if (const auto it = agg.find({label, s, term, n}); it != agg.end()) {
          a.x.push_back(static_cast<double>(n));
          a.y.push_back(it->second.ds.mean);
          b.x.push_back(it->second.seconds.mean);
          b.y.push_back(it->second.ds.mean);
        }
      by_n.series.push_back(a);
      by_t.series.push_back(b);
    }
  plots.push_back(by_n);
  plots.push_back(by_t);
}

}  // namespace

void run_analytic(const Options& o, Output& out) {
  const Plan plan = plan_of(o);
  std::vector<std::pair<std::string, std::size_t>> scene_sizes;
  const std::vector<Run> runs = measure(plan, scene_sizes);

  std::string all =
      "scene,triangles,sequence,termination,bounces,replicate,seed,paths,rays,seconds,delta_sigma,delta_sigma_w,"
      "rmse_area,max_error,unhit_triangles,escaped_fraction\n";
  for (const Run& r : runs) all += run_row(r);
  out.write("analytic-runs.csv", all);
  const Aggregates agg = aggregate(runs);
  out.write("analytic.csv", aggregate_csv(plan, agg, scene_sizes));

  std::string md = "# qmcrad-study analytic\n\n`" + o.command_line + "`\n\nMachine: " + machine_description() + "; " +
                   std::to_string(plan.threads) + " threads. M = " + std::to_string(plan.bounces) + " (" +
                   std::to_string(plan.dims) +
                   " dimensions). Randomised and pseudo-random sequences: " + std::to_string(o.replicates) +
                   " replicates, mean ± 95% Student-t half-width; the deterministic ones are one run.\n\n"
                   "Δσ = Σ_k (L_k − 1)² / K and Δσw = Σ_k (L_k − 1)² |A_k| / (K Σ|A|), the formulas of the paper's "
                   "section 4 (mean squares). √Δσ is an RMS error: the paper's printed Table 2 values fall like N^−1/2, "
                   "as an RMS does, so they are set beside √Δσ (docs/RESULTS.md discusses it).\n";
  std::vector<Plot> plots;
  for (const auto& [label, k] : scene_sizes) {
    md += "\n## " + label + " (K = " + std::to_string(k) + ")\n";
    md += scene_notes(plan, agg, label);
    for (const std::string& term : o.terminations) md += error_tables(plan, agg, label, term);
    md += slope_table(plan, agg, label);
    md += truncated_vs_roulette(plan, agg, label);
    scene_plots(plan, agg, label, plots);
  }
  out.report("analytic", plots, std::move(md));
}

}  // namespace qmcrad::study
