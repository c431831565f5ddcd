// qmcrad-bench-particle: the particle pass's rays/s against plain Embree closest-hit rays/s
// for the same kind of incoherent rays (the ceiling), in the same run, and paths/s with 1
// and 2 threads. Prints a Markdown table.
//
//   build/bench/qmcrad-bench-particle [--data DIR] [--paths N] [--sequence NAME]

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "qmcrad/qmc/sequence.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/solver/particle.hpp"
#include "qmcrad/solver/walk.hpp"
#include "ceiling.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;
namespace qmc = qmcrad::qmc;

namespace {

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"qmcrad-bench-particle: the particle pass against the ray-casting ceiling"};
  std::string data = QMCRAD_DEFAULT_DATA, sequence = "sobol";
  std::uint64_t paths = 200000;
  app.add_option("--data", data, "The data/ folder")->capture_default_str();
  app.add_option("--paths", paths, "Paths per measurement")->capture_default_str();
  app.add_option("--sequence", sequence, "Sequence")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::printf("| scene | triangles | M | ceiling rays/s | pass rays/s (1 thread) | pass / ceiling | paths/s (1 thread) | paths/s (2 threads) | 2 / 1 threads |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const char* name : {"cornell-box", "office", "living-room", "teapot-box"}) {
    const sc::Scene s = sc::load_scene(data + "/scenes/" + name + "/scene.toml").scene;
    const sc::RayCaster caster(s);
    const sv::ParticlePass pass(s, caster);
    double rho = 0;
    for (const auto& m : s.materials)
      if (!m.mirror) rho = std::max(rho, m.reflectance.max());
    const std::uint32_t m = sv::default_bounces(rho);
    const qmc::Sequence seq({.kind = qmc::parse_sequence(sequence), .dims = sv::walk_dimensions(m), .seed = 1,
                             .points = paths, .padding = qmc::Padding::ScrambledSobol});
    double pass_rate[3] = {0, 0, 0};
    std::uint64_t rays = 0;
    for (unsigned threads : {1u, 2u}) {
      sv::Tallies t;
      const auto t0 = std::chrono::steady_clock::now();
      pass.trace(seq, {m}, 0, paths, threads, t);
      const double secs = qmcrad::bench::seconds(t0);
      pass_rate[threads] = static_cast<double>(paths) / secs;
      rays = t.rays;
      if (threads == 1) pass_rate[0] = static_cast<double>(t.rays) / secs;
    }
    const double ceiling = qmcrad::bench::ceiling_rays_per_second(s, caster, static_cast<std::size_t>(rays));
    std::printf("| %s | %zu | %u | %.3g | %.3g | %.2f | %.3g | %.3g | %.2f |\n", name, s.triangle_count(), m, ceiling,
                pass_rate[0], pass_rate[0] / ceiling, pass_rate[1], pass_rate[2], pass_rate[2] / pass_rate[1]);
    std::fflush(stdout);
  }
  return 0;
}
