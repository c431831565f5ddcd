// qmcrad-bench-rays: BVH build time and closest-hit / occlusion rays per second for the
// scenes of data/scenes/ and a synthetic scene of about 10^6 triangles. Rays are
// incoherent: cosine-distributed from area-sampled surface points, as the particle pass
// casts them. Prints a Markdown table; ratios are to the first scene (the cube), measured
// in the same run.
//
//   build/bench/qmcrad-bench-rays [--data DIR] [--rays N] [--threads K] [--synthetic N]

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/ray_caster.hpp"

namespace sc = qmcrad::scene;

namespace {

// A closed room with a fine grid on its walls and many small boxes inside: about n triangles.
sc::Scene synthetic(std::size_t n) {
  sc::SceneDescription s_d;
  s_d.materials = {sc::default_material()};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  auto box = [&](sc::Vec3 lo, sc::Vec3 hi, bool inward, int cells) {
    const sc::Vec3 e = hi - lo;
    struct F {
      sc::Vec3 o, a, b;
    };
    const F faces[6] = {{{hi.x, lo.y, lo.z}, {0, e.y, 0}, {0, 0, e.z}}, {lo, {0, 0, e.z}, {0, e.y, 0}},
                        {{lo.x, hi.y, lo.z}, {0, 0, e.z}, {e.x, 0, 0}}, {lo, {e.x, 0, 0}, {0, 0, e.z}},
                        {{lo.x, lo.y, hi.z}, {e.x, 0, 0}, {0, e.y, 0}}, {lo, {0, e.y, 0}, {e.x, 0, 0}}};
    for (const F& f : faces) {
      const sc::Vec3 a = inward ? f.b : f.a, b = inward ? f.a : f.b;
      const auto base = static_cast<std::uint32_t>(s_d.vertices.size());
      for (int i = 0; i <= cells; ++i)
        for (int j = 0; j <= cells; ++j) s_d.vertices.push_back(f.o + (double(i) / cells) * a + (double(j) / cells) * b);
      for (int i = 0; i < cells; ++i)
        for (int j = 0; j < cells; ++j) {
          const std::uint32_t v00 = base + static_cast<std::uint32_t>(i * (cells + 1) + j),
                              v10 = v00 + static_cast<std::uint32_t>(cells + 1);
          s_d.triangles.push_back({v00, v10, v10 + 1});
          s_d.triangles.push_back({v00, v10 + 1, v00 + 1});
        }
    }
  };
  const int room_cells = 100;
  box({0, 0, 0}, {20, 10, 20}, true, room_cells);
  while (s_d.triangles.size() + 12 <= n) {
    const sc::Vec3 lo{0.5 + 18.5 * u(rng), 0.5 + 8.5 * u(rng), 0.5 + 18.5 * u(rng)};
    box(lo, lo + sc::Vec3{0.05 + 0.2 * u(rng), 0.05 + 0.2 * u(rng), 0.05 + 0.2 * u(rng)}, false, 1);
  }
  s_d.triangle_material.assign(s_d.triangles.size(), 0);
  s_d.source = "synthetic";
  sc::Scene s(std::move(s_d));
  return s;
}

sc::Vec3 cosine_direction(sc::Vec3 n, double u1, double u2) {
  const sc::Vec3 a = std::abs(n.x) > 0.5 ? sc::Vec3{0, 1, 0} : sc::Vec3{1, 0, 0};
  const sc::Vec3 t = (1.0 / sc::length(sc::cross(a, n))) * sc::cross(a, n);
  const sc::Vec3 b = sc::cross(n, t);
  const double r = std::sqrt(u1), phi = 6.283185307179586 * u2;
  return (r * std::cos(phi)) * t + (r * std::sin(phi)) * b + std::sqrt(std::max(0.0, 1 - u1)) * n;
}

std::vector<sc::Ray> make_rays(const sc::Scene& s, const sc::RayCaster& caster, std::size_t n) {
  std::vector<double> cdf(s.triangle_count());
  double sum = 0;
  for (std::size_t t = 0; t < s.triangle_count(); ++t) cdf[t] = sum += s.area()[t];
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<sc::Ray> rays;
  rays.reserve(n);
  while (rays.size() < n) {
    const auto t = static_cast<std::size_t>(std::lower_bound(cdf.begin(), cdf.end(), u(rng) * sum) - cdf.begin());
    if (t >= s.triangle_count() || s.area()[t] == 0) continue;
    double a = u(rng), b = u(rng);
    if (a + b > 1) {
      a = 1 - a;
      b = 1 - b;
    }
    const sc::Vec3 p = s.vertex(t, 0) + a * (s.vertex(t, 1) - s.vertex(t, 0)) + b * (s.vertex(t, 2) - s.vertex(t, 0));
    rays.push_back(caster.spawn(p, s.normal()[t], cosine_direction(s.normal()[t], u(rng), u(rng))));
  }
  return rays;
}

struct Row {
  std::string name;
  std::size_t triangles;
  double build_s, closest, closest_mt, occluded, hit_fraction;
};

double rate(std::size_t n, double seconds) { return static_cast<double>(n) / seconds; }

Row measure(const std::string& name, const sc::Scene& s, std::size_t n_rays, unsigned threads) {
  const sc::RayCaster caster(s);
  const auto rays = make_rays(s, caster, n_rays);
  std::vector<sc::Hit> hits(rays.size());
  auto timed = [](auto&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const double closest_s = timed([&] { caster.intersect(rays, hits); });
  std::size_t hit = 0;
  for (const auto& h : hits) hit += h.hit();
  std::vector<std::uint8_t> blocked(rays.size());
  const double occluded_s = timed([&] { caster.occluded(rays, blocked); });
  const double mt_s = timed([&] {
    std::vector<std::thread> pool;
    const std::size_t chunk = (rays.size() + threads - 1) / threads;
    for (unsigned k = 0; k < threads; ++k)
      pool.emplace_back([&, k] {
        const std::size_t b = k * chunk, e = std::min(rays.size(), b + chunk);
        if (b < e) caster.intersect(std::span(rays).subspan(b, e - b), std::span(hits).subspan(b, e - b));
      });
    for (auto& t : pool) t.join();
  });
  return {name,
          s.triangle_count(),
          caster.build_seconds(),
          rate(rays.size(), closest_s),
          rate(rays.size(), mt_s),
          rate(rays.size(), occluded_s),
          static_cast<double>(hit) / static_cast<double>(rays.size())};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"qmcrad-bench-rays: BVH build time and rays/s per scene"};
  std::string data = QMCRAD_DEFAULT_DATA;
  std::size_t n_rays = 1000000, synthetic_triangles = 1000000;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  app.add_option("--data", data, "The data/ folder")->capture_default_str();
  app.add_option("--rays", n_rays, "Rays per measurement")->capture_default_str();
  app.add_option("--threads", threads, "Threads for the multi-threaded column")->capture_default_str();
  app.add_option("--synthetic", synthetic_triangles, "Triangles of the synthetic scene (0: none)")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::vector<Row> rows;
  for (const char* name : {"cube", "cornell-box", "office", "teapot-box", "living-room"}) {
    const auto s = sc::load_scene(data + "/scenes/" + name + "/scene.toml").scene;
    rows.push_back(measure(name, s, n_rays, threads));
    std::fprintf(stderr, "%s done\n", name);
  }
  if (synthetic_triangles) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto s = synthetic(synthetic_triangles);
    std::fprintf(stderr, "synthetic scene made in %.2f s\n",
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    rows.push_back(measure("synthetic", s, n_rays, threads));
  }
  std::printf(
      "| scene | triangles | BVH build s | closest hit rays/s (1 thread) | ratio to cube | rays/s (%u threads) | occlusion "
      "rays/s | hit fraction |\n",
      threads);
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Row& r : rows)
    std::printf("| %s | %zu | %.4f | %.3g | %.2f | %.3g | %.3g | %.4f |\n", r.name.c_str(), r.triangles, r.build_s, r.closest,
                r.closest / rows[0].closest, r.closest_mt, r.occluded, r.hit_fraction);
  return 0;
}
