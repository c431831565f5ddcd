// qmcrad-study refine: the element mesh's trade, image error against a converged reference
// versus elements versus seconds, for each --refines mode (default none, uniform:1..4 and
// auto), and in closed scenes the analytic furnace per element.
//
// The reference is the mean of two independent halves: Owen-scrambled Sobol particle
// passes of --reference-paths paths (seeds 1 and 2) on every triangle split uniformly
// --reference-level times, each rendered at --reference-spp with its own seed. The halves'
// relative RMSE over 2 is the reference's own error. Pixels where the eye sees a light
// (an emission-only render of the reference's settings is non-zero there) are left out:
// their radiance is the light's own and says nothing of the solution.
//
// Relative RMSE: sqrt(sum (a - b)^2 / sum b^2) over the channels of the other pixels.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <thread>

#include "qmcrad/image/io.hpp"
#include "qmcrad/scene/validate.hpp"
#include "qmcrad/solver/refine.hpp"
#include "qmcrad/solver/render.hpp"
#include "qmcrad/solver/solve.hpp"
#include "qmcrad/solver/walk.hpp"

#include "common/rendered_image.hpp"
#include "common/timing.hpp"
#include "study.hpp"

namespace qmcrad::study {
namespace {

using apps::seconds_since;

struct Row {
  std::string scene, refine;
  std::uint64_t paths = 0, elements = 0;
  std::uint32_t spp = 0, gather = 0;
  double preprocess_seconds = 0, render_seconds = 0, error = 0;
  double furnace = std::nan("");  ///< area-weighted RMSE of L against the exact 1 (closed scenes)
};

// A solution of N paths in one refine mode: its tallies, on its mesh, timed.
struct Solved {
  solver::Solution solution;
  std::uint64_t elements = 0;
  double seconds = 0;
};

Solved solve(const Prepared& p, const std::string& mode, const std::string& sequence, std::uint64_t seed, std::uint64_t paths,
             unsigned threads) {
  solver::SolverSettings settings;
  settings.sequence = sequence;
  settings.seed = seed;
  settings.bounces = solver::default_bounces(p.scene.max_diffuse_reflectance());
  settings.termination = solver::Termination::Truncated;
  settings.analytic = p.analytic;
  solver::SolveOptions o;
  o.paths = paths;
  o.refine = solver::parse_refine(mode);
  o.threads = threads;
  o.fingerprint = p.fingerprint;
  const auto t0 = std::chrono::steady_clock::now();
  solver::Solver solver(p.scene, *p.caster, settings, o);
  Solved s;
  s.solution = solver.run();
  s.elements = solver.mesh() ? solver.mesh()->size() : p.scene.triangle_count();
  s.seconds = seconds_since(t0);
  return s;
}

struct View {
  const scene::Camera& camera;
  std::uint32_t width, height;
  unsigned threads;
};

image::Image render(const Prepared& p, const View& v, const solver::Solution& s, std::uint32_t spp, std::uint32_t gather,
                    std::uint64_t seed, bool emission_only = false) {
  solver::RenderOptions ro;
  ro.width = v.width;
  ro.height = v.height;
  ro.spp = spp;
  ro.gather = gather;
  ro.threads = v.threads;
  ro.seed = seed;
  if (emission_only) ro.direct = ro.indirect = false;
  return apps::to_image(solver::render(p.scene, *p.caster, s, v.camera, ro));
}

// Relative RMSE of a against b over the pixels mask leaves in (mask: nonzero = a light).
double relative_rmse(const image::Image& a, const image::Image& b, const image::Image& mask) {
  double sq = 0, ref = 0;
  for (std::uint32_t y = 0; y < b.height(); ++y)
    for (std::uint32_t x = 0; x < b.width(); ++x) {
      const auto& m = mask.at(x, y);
      if (m.r > 0 || m.g > 0 || m.b > 0) continue;
      const auto &p = a.at(x, y), &q = b.at(x, y);
      const double u[3] = {p.r, p.g, p.b}, v[3] = {q.r, q.g, q.b};
      for (int c = 0; c < 3; ++c) sq += (u[c] - v[c]) * (u[c] - v[c]), ref += v[c] * v[c];
    }
  return ref > 0 ? std::sqrt(sq / ref) : 0;
}

std::string row_csv(const Row& r) {
  return r.scene + "," + r.refine + "," + std::to_string(r.paths) + "," + std::to_string(r.elements) + "," +
         std::to_string(r.spp) + "," + std::to_string(r.gather) + "," + num(r.preprocess_seconds, 5) + "," +
         num(r.render_seconds, 5) + "," + num(r.error, 6) + "," + num(r.furnace, 6) + "\n";
}

}  // namespace

void run_refine(const Options& o, Output& out) {
  const unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  for (const std::string& m : o.refines) (void)solver::parse_refine(m);  // a bad word fails before any work
  Progress progress(o.scenes.size() * (3 + 2 * o.refines.size() * o.paths.size() * (1 + o.spp.size() * o.gather.size())));
  std::vector<Row> rows;
  std::string md = "# qmcrad-study refine\n\n`" + o.command_line + "`\n\nMachine: " + machine_description() + "; " +
                   std::to_string(threads) +
                   " threads. Relative RMSE of the image against the reference (the mean of two halves of " +
                   std::to_string(o.reference_paths) + " Owen-scrambled Sobol paths on every triangle split " +
                   std::to_string(o.reference_level) + " times, OS " + std::to_string(o.reference_spp) + ", SR " +
                   std::to_string(o.reference_gather) +
                   "), over the pixels where no light is seen. Seconds: the particle pass (with the pilot and the "
                   "refinement for auto), then the gather pass. Furnace: in a closed scene, the area-weighted RMSE of L "
                   "per element against the exact 1 of the analytic setting, same N (the truncation at the scene's M "
                   "included).\n";
  for (const std::string& path : o.scenes) {
    const auto p = prepare(path, Setting::Realistic);
    const scene::Camera& camera = p->scene.cameras().front();
    const std::uint32_t width = o.width ? o.width : camera.width;
    const std::uint32_t height =
        o.height ? o.height
                 : std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::lround(static_cast<double>(width) * camera.height /
                                                                                     std::max<std::uint32_t>(1, camera.width))));
    const View view{camera, width, height, threads};
    // The reference.
    std::vector<image::Image> halves;
    const std::string level = "uniform:" + std::to_string(o.reference_level);
    const auto t0 = std::chrono::steady_clock::now();
    for (std::uint64_t h = 1; h <= 2; ++h) {
      progress.step(p->label + " reference " + std::to_string(h) + "/2");
      const Solved s = solve(*p, level, "sobol-owen", h, o.reference_paths, threads);
      halves.push_back(render(*p, view, s.solution, o.reference_spp, o.reference_gather, h));
    }
    progress.step(p->label + " light mask");
    const image::Image mask =
        render(*p, view, solve(*p, "none", "sobol", 0, 1000, threads).solution, o.reference_spp, 0, 0, true);
    const image::Image ref = mean_of(halves[0], halves[1]);
    const double own = relative_rmse(halves[0], halves[1], mask) / 2;
    const double ref_seconds = seconds_since(t0);
    const std::string ref_file = "refine-" + p->label + "-reference.exr";
    image::write_image(ref, (std::filesystem::path(out.dir()) / ref_file).string());
    // The furnace, where it is exact.
    const bool closed = scene::validate(p->scene).closed;
    const auto analytic = closed ? prepare(path, Setting::Analytic) : nullptr;
    std::vector<std::vector<std::string>> table;
    for (const std::string& mode : o.refines)
      for (const std::uint64_t n : o.paths) {
        progress.step(p->label + " " + mode + " N = " + std::to_string(n));
        const Solved s = solve(*p, mode, "sobol", o.seed, n, threads);
        double furnace = std::nan("");
        progress.step(p->label + " " + mode + " furnace");
        if (analytic)
          furnace = solver::solution_errors(solve(*analytic, mode, "sobol", o.seed, n, threads).solution, nullptr).rmse_area;
        for (const std::uint32_t spp : o.spp)
          for (const std::uint32_t gather : o.gather) {
            progress.step(p->label + " " + mode + " OS " + std::to_string(spp) + " SR " + std::to_string(gather));
            Row r;
            r.scene = p->label;
            r.refine = mode;
            r.paths = n;
            r.elements = s.elements;
            r.spp = spp;
            r.gather = gather;
            r.preprocess_seconds = s.seconds;
            const auto t1 = std::chrono::steady_clock::now();
            const image::Image im = render(*p, view, s.solution, spp, gather, o.seed);
            r.render_seconds = seconds_since(t1);
            r.error = relative_rmse(im, ref, mask);
            r.furnace = furnace;
            rows.push_back(r);
            table.push_back({mode, power_of_ten(n), std::to_string(r.elements), std::to_string(spp), std::to_string(gather),
                             num(r.error), num(r.furnace), num(r.preprocess_seconds), num(r.render_seconds),
                             num(r.preprocess_seconds + r.render_seconds)});
          }
      }
    md +=
        "\n## " + p->label + " (" + std::to_string(p->scene.triangle_count()) + " triangles, " + std::to_string(width) + " × " +
        std::to_string(height) + ")\n\nReference: " + num(ref_seconds) + " s; its own relative RMSE is about " + num(own) +
        " (errors near it are not resolved). Written to " + ref_file + "." + (closed ? "" : " Not closed: no furnace.") + "\n\n" +
        markdown_table(
            {"refine", "N", "elements", "OS", "SR", "relative RMSE", "furnace RMSE", "particle s", "gather s", "total s"}, table);
  }
  std::string csv = "scene,refine,paths,elements,spp,gather,preprocess_seconds,render_seconds,relative_rmse,furnace_rmse\n";
  for (const Row& r : rows) csv += row_csv(r);
  out.write("refine.csv", csv);
  out.report("refine", {}, std::move(md));
}

}  // namespace qmcrad::study
