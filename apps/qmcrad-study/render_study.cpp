// qmcrad-study render: image error against a high-sample reference rendered by qmcrad
// itself, over paths x OS x SR, with the seconds each costs (particle pass + gather pass):
// the speed/accuracy frontier a user picks from.
//
// The reference is the mean of two independent renders (Owen-scrambled Sobol particle
// passes of --reference-paths paths with different seeds, gathered with --reference-spp
// and --reference-gather, every light at every eye sample, no neighbour reuse). Their
// RMSE over 2 estimates the error of the mean (two independent estimates A, B with the
// same variance: RMSE(A, B) = sqrt(2) sigma, the mean's error is sigma / sqrt(2)), which
// bounds how small a measured error can be trusted.
//
// Both are estimates of the same model (piecewise-constant L_A per triangle): the error
// measured is the estimator's, not the model's distance to the true radiance.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include "qmcrad/image/compare.hpp"
#include "qmcrad/image/io.hpp"
#include "qmcrad/solver/render.hpp"
#include "qmcrad/solver/walk.hpp"

#include "common/rendered_image.hpp"
#include "common/timing.hpp"
#include "study.hpp"

namespace qmcrad::study {
namespace {

// Every channel clipped to [0, 1]: what a display shows at exposure 0. The lights' own
// pixels (radiance well above 1) dominate the linear RMSE through their edges; clipped,
// the error of the lit surfaces shows.
image::Image clipped(const image::Image& im) {
  image::Image c(im.width(), im.height());
  for (std::uint32_t y = 0; y < im.height(); ++y)
    for (std::uint32_t x = 0; x < im.width(); ++x) {
      const auto& p = im.at(x, y);
      c.at(x, y) = {std::clamp(p.r, 0.0f, 1.0f), std::clamp(p.g, 0.0f, 1.0f), std::clamp(p.b, 0.0f, 1.0f)};
    }
  return c;
}

using apps::seconds_since;

struct Point {
  std::string scene, sequence;
  std::uint64_t paths = 0;
  std::uint32_t spp = 0, gather = 0;
  double preprocess_seconds = 0, render_seconds = 0, rmse = 0, rmse_clipped = 0, rmse_indirect = 0, relative_mse = 0, ssim = 0;
  bool frontier = false;
  double total_seconds() const { return preprocess_seconds + render_seconds; }
};

// A scene as the mode renders it: its image size and walk.
struct Setup {
  const Prepared& p;
  const scene::Camera& camera;
  std::uint32_t width, height, bounces, dims;
  solver::WalkOptions walk;
  unsigned threads;
};

Setup setup_of(const Options& o, const Prepared& p, unsigned threads) {
  const scene::Camera& camera = p.scene.cameras().front();
  const std::uint32_t width = o.width;
  const std::uint32_t height =
      o.height ? o.height
               : std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::lround(static_cast<double>(width) * camera.height /
                                                                                   std::max<std::uint32_t>(1, camera.width))));
  const std::uint32_t bounces = solver::default_bounces(p.scene.max_diffuse_reflectance());
  return {p,      camera, width, height, bounces, solver::walk_dimensions(bounces), {bounces, solver::Termination::Truncated},
          threads};
}

// The reference: the mean of two independent halves (their difference is its own error),
// full and of the reflected light alone.
struct Reference {
  image::Image full, clipped, indirect;
  double seconds = 0, error = 0, error_clipped = 0, error_indirect = 0;
};

Reference reference_of(const Options& o, const Setup& u, Progress& progress) {
  std::vector<image::Image> halves, indirect_halves;
  Reference ref;
  for (std::uint64_t h = 0; h < 2; ++h) {
    progress.step(u.p.label + " reference " + std::to_string(h + 1) + "/2");
    const auto t0 = std::chrono::steady_clock::now();
    const qmc::Sequence seq = solver::walk_sequence("sobol-owen", u.dims, 1000003 + h, o.reference_paths);
    solver::Tallies t;
    u.p.pass->trace(seq, u.walk, 0, o.reference_paths, u.threads, t);
    const solver::Solution s = solution_of(u.p, t);
    solver::RenderOptions ro;
    ro.width = u.width;
    ro.height = u.height;
    ro.spp = o.reference_spp;
    ro.gather = o.reference_gather;
    ro.light_choice = solver::LightChoice::All;
    ro.neighbours = false;
    ro.threads = u.threads;
    ro.seed = 1000003 + h;
    halves.push_back(apps::to_image(solver::render(u.p.scene, *u.p.caster, s, u.camera, ro)));
    ro.direct = ro.emission = false;
    indirect_halves.push_back(apps::to_image(solver::render(u.p.scene, *u.p.caster, s, u.camera, ro)));
    ref.seconds += seconds_since(t0);
  }
  ref.full = mean_of(halves[0], halves[1]);
  ref.indirect = mean_of(indirect_halves[0], indirect_halves[1]);
  ref.error = image::compare(halves[0], halves[1]).rmse / 2;
  ref.error_indirect = image::compare(indirect_halves[0], indirect_halves[1]).rmse / 2;
  ref.error_clipped = image::compare(clipped(halves[0]), clipped(halves[1])).rmse / 2;
  ref.clipped = clipped(ref.full);
  return ref;
}

// One setting rendered from solution s and scored against the reference.
Point measure_point(const Options& o, const Setup& u, const Reference& ref, const solver::Solution& s, const std::string& sq,
                    std::uint64_t n, double pre, std::uint32_t spp, std::uint32_t gather) {
  solver::RenderOptions ro;
  ro.width = u.width;
  ro.height = u.height;
  ro.spp = spp;
  ro.gather = gather;
  ro.threads = u.threads;
  ro.seed = o.seed;
  const auto t1 = std::chrono::steady_clock::now();
  const image::Image im = apps::to_image(solver::render(u.p.scene, *u.p.caster, s, u.camera, ro));
  Point pt;
  pt.scene = u.p.label;
  pt.sequence = sq;
  pt.paths = n;
  pt.spp = spp;
  pt.gather = gather;
  pt.preprocess_seconds = pre;
  pt.render_seconds = seconds_since(t1);
  const image::CompareResult c = image::compare(im, ref.full);
  pt.rmse = c.rmse;
  pt.relative_mse = c.relative_mse;
  pt.ssim = c.ssim;
  pt.rmse_clipped = image::compare(clipped(im), ref.clipped).rmse;
  // The same settings on reflected light alone (no emission, no direct light): where the
  // particle pass's N and the gather's SR show.
  ro.direct = ro.emission = false;
  pt.rmse_indirect = image::compare(apps::to_image(solver::render(u.p.scene, *u.p.caster, s, u.camera, ro)), ref.indirect).rmse;
  return pt;
}

// Every sequence x N x OS x SR of one scene, into points.
void measure_scene(const Options& o, const Setup& u, const Reference& ref, const std::vector<std::uint64_t>& ns,
                   Progress& progress, std::vector<Point>& points) {
  for (const std::string& sq : o.sequences) {
    const qmc::Sequence seq = solver::walk_sequence(sq, u.dims, o.seed, ns.back());
    solver::Tallies t;
    double pre = 0;
    for (const std::uint64_t n : ns) {
      progress.step(u.p.label + " " + sq + " particle pass to N = " + std::to_string(n));
      const auto t0 = std::chrono::steady_clock::now();
      u.p.pass->trace(seq, u.walk, t.paths, n - t.paths, u.threads, t);
      pre += seconds_since(t0);
      const solver::Solution s = solution_of(u.p, t);
      for (const std::uint32_t spp : o.spp)
        for (const std::uint32_t gather : o.gather) {
          progress.step(u.p.label + " " + sq + " N = " + std::to_string(n) + " OS " + std::to_string(spp) + " SR " +
                        std::to_string(gather));
          points.push_back(measure_point(o, u, ref, s, sq, n, pre, spp, gather));
        }
    }
  }
}

// The frontier, by the clipped RMSE: no other point is at most as slow and strictly more
// accurate (or strictly faster and at most as inaccurate). Returns the points by time.
std::vector<std::size_t> mark_frontier(std::vector<Point>& points, std::size_t first) {
  for (std::size_t i = first; i < points.size(); ++i) {
    const double ti = points[i].total_seconds();
    bool dominated = false;
    for (std::size_t j = first; j < points.size() && !dominated; ++j) {
      const double tj = points[j].total_seconds();
      const double ei = points[i].rmse_clipped, ej = points[j].rmse_clipped;
      dominated = j != i && tj <= ti && ej <= ei && (tj < ti || ej < ei);
    }
    points[i].frontier = !dominated;
  }
  std::vector<std::size_t> order;
  for (std::size_t i = first; i < points.size(); ++i) order.push_back(i);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return points[a].total_seconds() < points[b].total_seconds(); });
  return order;
}

std::string scene_section(const Setup& u, const Reference& ref, const std::string& ref_file, const std::vector<Point>& points,
                          const std::vector<std::size_t>& order) {
  std::vector<std::vector<std::string>> rows;
  for (const std::size_t i : order) {
    const Point& q = points[i];
    rows.push_back({q.sequence, power_of_ten(q.paths), std::to_string(q.spp), std::to_string(q.gather), num(q.rmse),
                    num(q.rmse_clipped), num(q.rmse_indirect), num(q.relative_mse), num(q.ssim, 4), num(q.preprocess_seconds),
                    num(q.render_seconds), num(q.total_seconds()), q.frontier ? "★" : ""});
  }
  return "\n## " + u.p.label + " (" + std::to_string(u.width) + " × " + std::to_string(u.height) +
         ", M = " + std::to_string(u.bounces) + ")\n\nReference: " + num(ref.seconds) + " s; its own RMSE is about " +
         num(ref.error) + " (clipped " + num(ref.error_clipped) + ", indirect " + num(ref.error_indirect) +
         "; errors near it are not resolved). Written to " + ref_file + ".\n\n" +
         markdown_table({"sequence", "N", "OS", "SR", "RMSE", "RMSE clipped", "RMSE indirect", "relMSE", "SSIM", "particle s",
                         "gather s", "total s", ""},
                        rows);
}

// One line per (OS, SR) of the first sequence, N rising along it: error over seconds.
Plot plot_by_setting(const Options& o, const std::vector<Point>& points, std::size_t first, const std::string& png,
                     const std::string& title, const std::string& ylabel, double Point::*error) {
  Plot plot{png, title, "seconds", ylabel, true, true, {}};
  for (const std::uint32_t spp : o.spp)
    for (const std::uint32_t gather : o.gather) {
      Series s{"OS " + std::to_string(spp) + " SR " + std::to_string(gather) + " (N rising)", {}, {}, false, false};
      for (std::size_t i = first; i < points.size(); ++i)
        if (points[i].spp == spp && points[i].gather == gather && points[i].sequence == o.sequences.front()) {
          s.x.push_back(points[i].total_seconds());
          s.y.push_back(points[i].*error);
        }
      plot.series.push_back(s);
    }
  return plot;
}

std::string point_row(const Point& q) {
  return q.scene + "," + q.sequence + "," + std::to_string(q.paths) + "," + std::to_string(q.spp) + "," +
         std::to_string(q.gather) + "," + num(q.rmse, 6) + "," + num(q.rmse_clipped, 6) + "," + num(q.rmse_indirect, 6) + "," +
         num(q.relative_mse, 6) + "," + num(q.ssim, 6) + "," + num(q.preprocess_seconds, 5) + "," + num(q.render_seconds, 5) +
         "," + num(q.total_seconds(), 5) + "," + (q.frontier ? "1" : "0") + "\n";
}

}  // namespace

void run_render(const Options& o, Output& out) {
  const unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::uint64_t> ns = o.paths;
  std::sort(ns.begin(), ns.end());
  ns.erase(std::unique(ns.begin(), ns.end()), ns.end());
  for (const auto& s : o.sequences)
    if (!qmc::sequence_info(qmc::parse_sequence(s)).extensible)
      throw BadCommandLine("render: " + s + " is a point set; give extensible sequences");
  Progress progress(o.scenes.size() * (2 + o.sequences.size() * ns.size() * (1 + o.spp.size() * o.gather.size())));

  std::vector<Point> points;
  std::string md = "# qmcrad-study render\n\n`" + o.command_line + "`\n\nMachine: " + machine_description() + "; " +
                   std::to_string(threads) +
                   " threads. RMSE of linear radiance against the reference (the mean of two independent qmcrad renders "
                   "of " +
                   std::to_string(o.reference_paths) + " paths, OS " + std::to_string(o.reference_spp) + ", SR " +
                   std::to_string(o.reference_gather) +
                   ", all lights at every sample, no neighbour reuse). Seconds: particle pass to N plus the gather pass. "
                   "RMSE clipped: every channel clipped to [0, 1] first (a display at exposure 0; the light's own "
                   "pixels dominate the linear RMSE through their edges). RMSE indirect: the same settings rendering "
                   "reflected light only (no emission, no direct light; the render time column is the full render's), against a "
                   "reference of the same. ★: on the frontier by clipped RMSE "
                   "(no other setting is both faster and more accurate).\n";
  std::vector<Plot> plots;
  for (const std::string& path : o.scenes) {
    const auto p = prepare(path, Setting::Realistic);
    const Setup u = setup_of(o, *p, threads);
    const Reference ref = reference_of(o, u, progress);
    const std::string ref_file = "render-" + p->label + "-reference.exr";
    image::write_image(ref.full, (std::filesystem::path(out.dir()) / ref_file).string());
    const std::size_t first = points.size();
    measure_scene(o, u, ref, ns, progress, points);
    const std::vector<std::size_t> order = mark_frontier(points, first);
    md += scene_section(u, ref, ref_file, points, order);
    Plot plot = plot_by_setting(o, points, first, "render-" + p->label + ".png",
                                p->label + ": image RMSE over seconds (particle + gather pass)", "RMSE, clipped at 1",
                                &Point::rmse_clipped);
    Series frontier{"frontier", {}, {}, true, false};
    for (const std::size_t i : order)
      if (points[i].frontier) {
        frontier.x.push_back(points[i].total_seconds());
        frontier.y.push_back(points[i].rmse_clipped);
      }
    plot.series.push_back(frontier);
    plots.push_back(plot);
    plots.push_back(plot_by_setting(o, points, first, "render-" + p->label + "-indirect.png",
                                    p->label + ": RMSE of the reflected light alone over seconds", "RMSE, indirect",
                                    &Point::rmse_indirect));
  }
  std::string csv =
      "scene,sequence,paths,spp,gather,rmse,rmse_clipped,rmse_indirect,relative_mse,ssim,preprocess_seconds,render_seconds,total_"
      "seconds,frontier\n";
  for (const Point& q : points) csv += point_row(q);
  out.write("render.csv", csv);
  out.report("render", plots, std::move(md));
}

}  // namespace qmcrad::study
