// qmcrad-bench-render: render time and rays/s of the gather pass for the Cornell box at
// 512 x 512, OS = 16, SR = 16, with 1 and 2 threads, against the same scene's Embree ray
// rate (the ceiling) measured in the same run. Prints a Markdown table.
//
//   build/bench/qmcrad-bench-render [--data DIR] [--size N] [--spp OS] [--gather SR]

#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "qmcrad/qmc/sequence.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/solver/particle.hpp"
#include "qmcrad/solver/render.hpp"
#include "qmcrad/solver/walk.hpp"

#include "ceiling.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;
namespace qmc = qmcrad::qmc;

int main(int argc, char** argv) {
  CLI::App app{"qmcrad-bench-render: the gather pass against the ray-casting ceiling"};
  std::string data = QMCRAD_DEFAULT_DATA, scene_name = "cornell-box";
  std::uint32_t size = 512, spp = 16, gather = 16;
  app.add_option("--data", data, "The data/ folder")->capture_default_str();
  app.add_option("--scene", scene_name, "Scene in data/scenes")->capture_default_str();
  app.add_option("--size", size, "Image width and height")->capture_default_str();
  app.add_option("--spp", spp, "OS")->capture_default_str();
  app.add_option("--gather", gather, "SR")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const sc::Scene s = sc::load_scene(data + "/scenes/" + scene_name + "/scene.toml").scene;
  const sc::RayCaster caster(s);
  const sv::ParticlePass pass(s, caster);
  const qmc::Sequence seq({.kind = qmc::SequenceKind::Sobol, .dims = sv::walk_dimensions(26)});
  sv::Solution sol;
  sol.total_power = pass.total_power();
  pass.trace(seq, {26, sv::Termination::Truncated}, 0, 1000000, 2, sol.tallies);
  sol.compute_radiance(s);
  std::printf("| scene | size | OS | SR | threads | seconds | rays | rays/s | ceiling rays/s (1 thread) | ratio |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  const double ceiling = qmcrad::bench::ceiling_rays_per_second(caster, qmcrad::bench::ceiling_rays(s, caster, 2000000));
  for (unsigned threads : {1u, 2u}) {
    const auto img = sv::render(s, caster, sol, s.cameras()[0],
                                {.width = size, .height = size, .spp = spp, .gather = gather, .threads = threads});
    const double rays = static_cast<double>(img.stats.eye_rays + img.stats.shadow_rays + img.stats.gather_rays);
    std::printf("| %s | %ux%u | %u | %u | %u | %.2f | %.3g | %.3g | %.3g | %.2f |\n", scene_name.c_str(), size, size, spp, gather,
                threads, img.stats.seconds, rays, rays / img.stats.seconds, ceiling,
                rays / img.stats.seconds / (ceiling * threads));
    std::fflush(stdout);
  }
  return 0;
}
