#include "qmcrad/solver/photometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace qmcrad::solver {

std::vector<scene::Color> irradiance(const Solution& s) {
  const std::size_t n = s.emitted.size();
  std::vector<scene::Color> out(n);
  // A cluster's irradiance is its members' power over their area (cluster.hpp); a piece
  // alone is its own cluster.
  const bool clustered = s.cluster.size() == n;
  std::vector<scene::Color> power(n);
  std::vector<double> area(n, 0);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (s.mirror[i] || !(s.area[i] > 0) || i >= s.tallies.incoming.size()) continue;
    const std::uint32_t c = clustered ? s.cluster[i] : i;
    power[c] = power[c] + scene::Color{incoming_power(s, i, 0), incoming_power(s, i, 1), incoming_power(s, i, 2)};
    area[c] += s.area[i];
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t c = clustered ? s.cluster[i] : i;
    if (s.mirror[i] || !(area[c] > 0)) continue;
    out[i] = (1 / area[c]) * power[c];
  }
  return out;
}

namespace {

// Accumulates one set's figures; finish() makes the means and U0.
struct Accumulator {
  PhotometrySummary s;
  double e_area = 0, l_area = 0;  // sums of value x area
  void add(double e, double l, double a) {
    if (s.elements == 0) s.e_min = s.e_max = e;
    s.e_min = std::min(s.e_min, e);
    s.e_max = std::max(s.e_max, e);
    e_area += e * a, l_area += l * a, s.area += a;
    ++s.elements;
  }
  PhotometrySummary finish() {
    if (s.area > 0) s.e_mean = e_area / s.area, s.l_mean = l_area / s.area;
    s.u0 = s.e_mean > 0 ? s.e_min / s.e_mean : 0;
    return s;
  }
};

}  // namespace

Photometry photometry(const Solution& sol, const scene::Scene& scene) {
  const std::vector<Element> elements = elements_of(sol);
  const std::vector<scene::Color> E = irradiance(sol);
  Accumulator all;
  all.s.name = "all";
  std::vector<Accumulator> by_material(scene.materials().size()), by_surface(scene.surface_names().size());
  for (std::size_t m = 0; m < by_material.size(); ++m) by_material[m].s.name = scene.materials()[m].name;
  for (std::size_t k = 0; k < by_surface.size(); ++k) by_surface[k].s.name = scene.surface_names()[k];
  for (std::size_t i = 0; i < elements.size(); ++i) {
    if (sol.mirror[i]) continue;
    const std::uint32_t t = elements[i].triangle;
    const double e = illuminance_lux(E[i]), l = luminance_cd(sol.emitted[i] + sol.reflected[i]), a = sol.area[i];
    all.add(e, l, a);
    by_material[scene.triangle_material()[t]].add(e, l, a);
    if (t < scene.triangle_surface().size()) by_surface[scene.triangle_surface()[t]].add(e, l, a);
  }
  Photometry p;
  p.all = all.finish();
  for (Accumulator& a : by_material)
    if (a.s.elements) p.by_material.push_back(a.finish());
  for (Accumulator& a : by_surface)
    if (a.s.elements) p.by_surface.push_back(a.finish());
  return p;
}

std::string photometry_csv(const Photometry& p) {
  std::string out =
      "kind,name,elements,area_m2,illuminance_min_lux,illuminance_mean_lux,illuminance_max_lux,uniformity_u0,luminance_mean_cd_"
      "m2\n";
  auto row = [&out](const char* kind, const PhotometrySummary& s) {
    // A name with a comma or a quote is quoted, its quotes doubled (RFC 4180).
    std::string name = s.name;
    if (name.find_first_of(",\"\n") != std::string::npos) {
      std::string q = "\"";
      for (char c : name) q += c == '"' ? std::string("\"\"") : std::string(1, c);
      name = q + "\"";
    }
    char buf[256];
    std::snprintf(buf, sizeof buf, ",%zu,%.9g,%.6g,%.6g,%.6g,%.4f,%.6g\n", s.elements, s.area, s.e_min, s.e_mean, s.e_max, s.u0,
                  s.l_mean);
    out += std::string(kind) + "," + name + buf;
  };
  row("all", p.all);
  for (const auto& s : p.by_material) row("material", s);
  for (const auto& s : p.by_surface) row("surface", s);
  return out;
}

}  // namespace qmcrad::solver
