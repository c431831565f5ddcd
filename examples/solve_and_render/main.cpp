// Loads a scene, solves it (the particle pass, with qmcrad-preprocess's defaults), renders
// its first camera (the gather pass, with qmcrad-render's defaults) and writes the image:
// what `qmcrad-preprocess SCENE --paths PATHS` then `qmcrad-render SCENE SOLUTION --spp SPP`
// compute, pixel for pixel.
//
//   solve_and_render SCENE OUT.{exr,pfm,png} [PATHS (100000)] [SPP (4)]

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>

#include "qmcrad/image/io.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/solver/photometry.hpp"
#include "qmcrad/solver/render.hpp"
#include "qmcrad/solver/solve.hpp"
#include "qmcrad/version.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;

int main(int argc, char** argv) try {
  if (argc < 3) {
    std::fprintf(stderr, "usage: solve_and_render SCENE OUT.exr [PATHS] [SPP]   (qmcrad %s)\n", qmcrad::kVersion);
    return 3;
  }
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());

  // The scene and its ray caster (Embree).
  const sc::LoadedScene loaded = sc::load_scene(argv[1]);
  const sc::Scene& scene = loaded.scene;
  const sc::RayCaster caster(scene);

  // The particle pass: the default sequence (Sobol), walk (roulette) and element mesh (auto).
  sv::SolveOptions options;
  options.paths = argc > 3 ? std::stoull(argv[3]) : 100000;
  options.threads = threads;
  sv::Solver solver(scene, caster, sv::SolverSettings{}, options);
  const sv::Solution solution = solver.run();

  // The gather pass from the scene's first camera.
  if (scene.cameras().empty()) throw std::runtime_error(std::string(argv[1]) + " has no camera");
  sv::RenderOptions render;
  render.spp = argc > 4 ? static_cast<std::uint32_t>(std::stoul(argv[4])) : 4;
  render.threads = threads;
  const sv::RenderedImage r = sv::render(scene, caster, solution, scene.cameras().front(), render);

  const qmcrad::image::Image image(r.width, r.height, r.rgb);
  qmcrad::image::write_image(image, argv[2]);

  // The solution's figures.
  const sv::Photometry light = sv::photometry(solution, scene);
  std::printf("triangles %zu\nelements %zu\npaths %llu\n", scene.triangle_count(), solution.area.size(),
              static_cast<unsigned long long>(solution.tallies.paths));
  std::printf("total power %.6g %.6g %.6g W\n", solution.total_power.r, solution.total_power.g, solution.total_power.b);
  std::printf("illuminance mean %.6g lux, min %.6g, max %.6g; luminance mean %.6g cd/m^2\n", light.all.e_mean, light.all.e_min,
              light.all.e_max, light.all.l_mean);
  std::printf("image %ux%u, %llu eye rays, written to %s\n", r.width, r.height, static_cast<unsigned long long>(r.stats.eye_rays),
              argv[2]);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "solve_and_render: error: %s\n", e.what());
  return 1;
}
