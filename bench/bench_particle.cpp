// qmcrad-bench-particle: the particle pass's rays/s against plain Embree's closest-hit
// rays/s on the same BVH (the ceiling, bench/ceiling.hpp), on the same threads, in the same
// run. Prints a Markdown table, one row per scene.
//
//   build/bench/qmcrad-bench-particle [SCENE ...] [--paths N] [--threads T] [--sequence NAME]
//                                     [--termination T] [--own-materials] [--repeat K]
//   bench/particle_ceiling.sh      # the closed halls of 10^2 .. 10^6 triangles, then the data scenes
//
// By default every scene is in the analytic furnace (rho = 1/2 everywhere, M = 8), where
// every path runs its M + 1 segments: the pass's own cost per ray is what is measured.
// Each figure is the best of --repeat runs, the pass and the ceiling interleaved.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "qmcrad/qmc/sequence.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/solver/particle.hpp"
#include "qmcrad/solver/solution.hpp"
#include "qmcrad/solver/walk.hpp"

#include "ceiling.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;
namespace qmc = qmcrad::qmc;

int main(int argc, char** argv) {
  CLI::App app{"qmcrad-bench-particle: the particle pass against the ray-casting ceiling"};
  std::vector<std::string> scenes;
  std::string data = QMCRAD_DEFAULT_DATA, sequence = "sobol", termination = "truncated";
  std::uint64_t paths = 1000000;
  unsigned threads = 2, repeat = 3;
  bool own = false;
  app.add_option("SCENE", scenes, "Scene files (default: the data scenes)");
  app.add_option("--data", data, "The data/ folder")->capture_default_str();
  app.add_option("--paths", paths, "Paths per measurement")->capture_default_str();
  app.add_option("--threads", threads, "Threads, for the pass and the ceiling alike")->capture_default_str();
  app.add_option("--sequence", sequence, "Sequence")->capture_default_str();
  app.add_option("--termination", termination, "Walk termination")->capture_default_str();
  app.add_option("--repeat", repeat, "Runs of each, the best kept")->capture_default_str();
  app.add_flag("--own-materials", own, "The scenes' own materials and lights, not the analytic furnace");
  CLI11_PARSE(app, argc, argv);
  if (scenes.empty())
    for (const char* name : {"cube", "office", "cornell-box", "teapot-box", "living-room"})
      scenes.push_back(data + "/scenes/" + name + "/scene.toml");

  std::printf(
      "| scene | triangles | M | rays/path | Embree rays/s | Embree streams of 256 | RayCaster::intersect rays/s | batches of 64 "
      "| pass rays/s | pass / Embree |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const std::string& file : scenes) {
    sc::Scene s = sc::load_scene(file).scene;
    if (!own) sc::make_analytic(s, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
    const sc::RayCaster caster(s);
    const sv::ParticlePass pass(s, caster);
    double rho = 0;
    for (const auto& m : s.materials())
      if (m.diffuse()) rho = std::max(rho, m.reflectance.max());
    rho = std::min(rho, 0.999);
    const sv::Termination kind = sv::parse_termination(termination);
    const sv::WalkOptions walk{sv::default_walk_bounces(rho, kind), kind};
    const qmc::Sequence seq(sv::walk_sequence_options(sequence,
                                                      sv::walk_dimensions(walk.bounces, kind == sv::Termination::Discrete), 1,
                                                      paths, sv::walk_native_dimensions(rho, kind)));
    double pass_rate = 0, ceiling = 0, wrapped = 0, batched = 0, streamed = 0;
    std::uint64_t rays = 0;
    std::vector<sc::Ray> sample;
    for (unsigned r = 0; r < repeat; ++r) {
      sv::Tallies t;
      const auto t0 = std::chrono::steady_clock::now();
      pass.trace(seq, walk, 0, paths, threads, t);
      pass_rate = std::max(pass_rate, static_cast<double>(t.rays) / qmcrad::bench::seconds(t0));
      rays = t.rays;
      if (sample.empty()) sample = qmcrad::bench::ceiling_rays(s, caster, std::min<std::uint64_t>(rays, 4000000));
      ceiling = std::max(ceiling, qmcrad::bench::ceiling_rays_per_second(caster, sample, threads));
      wrapped = std::max(wrapped, qmcrad::bench::caster_rays_per_second(caster, sample, threads));
      batched = std::max(batched, qmcrad::bench::caster_rays_per_second(caster, sample, threads, 64));
      streamed = std::max(streamed, qmcrad::bench::ceiling_rays_per_second(caster, sample, threads, 256));
    }
    const std::string name = std::filesystem::path(file).parent_path().filename().string();  // the scene's folder
    std::printf("| %s | %zu | %u | %.2f | %.3g | %.3g | %.3g | %.3g | %.3g | %.2f |\n", name.c_str(), s.triangle_count(),
                walk.bounces, static_cast<double>(rays) / static_cast<double>(paths), ceiling, streamed, wrapped, batched,
                pass_rate, pass_rate / ceiling);
    std::fflush(stdout);
  }
  return 0;
}
