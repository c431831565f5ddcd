// A solution's radiance from its tallies, and its smooth reconstruction (solution.hpp).

#include "qmcrad/solver/solution.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>
#include <unordered_map>

#include "qmcrad/solver/surfaces.hpp"

namespace qmcrad::solver {

namespace {

double channel(const scene::Color& c, std::size_t k) { return k == 0 ? c.r : k == 1 ? c.g : c.b; }

}  // namespace

double incoming_power(const Solution& s, std::size_t surface, std::size_t c) {
  if (s.tallies.paths == 0) return 0;
  // Exact integer to double (one rounding), then the units: S_c / (N 2^60).
  return static_cast<double>(s.tallies.incoming[surface][c]) / kPowerScale * channel(s.total_power, c) /
         static_cast<double>(s.tallies.paths);
}

namespace {

// L_A = rho / (pi |A|) (L, Psi_A) (eq. 8) of a surface of area |A| and its tally.
scene::Color reflected_radiance(const Solution& s, const scene::Material& m, double area, std::size_t surface) {
  const double k = 1.0 / (std::numbers::pi * area);
  return {m.reflectance.r * k * incoming_power(s, surface, 0), m.reflectance.g * k * incoming_power(s, surface, 1),
          m.reflectance.b * k * incoming_power(s, surface, 2)};
}

}  // namespace

namespace {

// The radiance of every piece (triangle, or element) from the tallies: piece i of triangle
// triangle_of(i), of area area_of(i), has surfaces numbered by map.
template <class TriangleOf, class AreaOf>
void radiance_of_pieces(Solution& sol, const scene::Scene& scene, const SurfaceMap& map, TriangleOf triangle_of, AreaOf area_of) {
  const std::size_t n = map.pieces();
  sol.emitted.assign(n, {});
  sol.reflected.assign(n, {});
  sol.reflected_back.assign(n, {});
  sol.area.assign(n, 0);
  sol.mirror.assign(n, 0);
  for (std::uint32_t i = 0; i < n; ++i) {
    const scene::Material& m = scene.material_of(triangle_of(i));
    sol.area[i] = area_of(i);
    sol.mirror[i] = m.mirror ? 1 : 0;
    sol.emitted[i] = m.emission;
    if (m.mirror || !(sol.area[i] > 0)) continue;  // a mirror's radiance is the view's; no area, no tally
    sol.reflected[i] = reflected_radiance(sol, m, sol.area[i], i);
    if (map.has_back(i)) sol.reflected_back[i] = reflected_radiance(sol, m, sol.area[i], map.back(i));
  }
}

}  // namespace

void Solution::compute_radiance(const scene::Scene& scene) {
  if (!per_triangle()) throw SolutionError("compute_radiance: the tallies are per triangle, the solution holds an element mesh");
  radiance_of_pieces(
      *this, scene, SurfaceMap(scene), [](std::uint32_t t) { return t; }, [&](std::uint32_t t) { return scene.area[t]; });
}

void Solution::compute_radiance(const scene::Scene& scene, const ElementMesh& mesh) {
  elements = mesh.elements();
  const std::vector<Element>& e = *elements;
  radiance_of_pieces(
      *this, scene, SurfaceMap(scene, mesh), [&](std::uint32_t i) { return e[i].triangle; },
      [&](std::uint32_t i) { return scene.area[e[i].triangle] * area_fraction(e[i]); });
}

void check_matches(const Solution& s, const scene::Scene& scene, const std::string& path) {
  if (s.fingerprint != scene.fingerprint() || s.triangle_count() != scene.triangle_count()) {
    char a[20], b[20];
    std::snprintf(a, sizeof a, "%016llx", static_cast<unsigned long long>(s.fingerprint));
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(scene.fingerprint()));
    throw SolutionError(path + ": the solution is of another scene (fingerprint " + a + ", the scene's is " + b + ")");
  }
}

std::vector<Element> elements_of(const Solution& s) {
  return s.per_triangle() ? ElementMesh::whole(s.emitted.size()).elements() : *s.elements;
}

SmoothRadiance smooth_radiance(const Solution& s, const scene::Scene& scene, bool with_emission,
                               const std::vector<scene::Color>* per_element_irradiance) {
  SmoothRadiance out;
  const std::vector<Element> elements = elements_of(s);
  static const std::vector<scene::Color> kNone;
  const std::vector<scene::Color>& E = per_element_irradiance ? *per_element_irradiance : kNone;
  if (!E.empty() && E.size() != elements.size())
    throw std::invalid_argument("smooth_radiance: the irradiance is not one value per element");
  // Vertices are one where position (to 1e-9 of the scene's size: midpoints computed from
  // two triangles differ in the last bits), material and plane agree: material
  // boundaries and creases keep their discontinuities.
  scene::Vec3 lo = scene.vertices.empty() ? scene::Vec3{} : scene.vertices[0], hi = lo;
  for (const scene::Vec3& v : scene.vertices) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  const double q = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-300}) * 1e-9;
  // A hash map (the first-seen order numbers the vertices, so the output does not depend
  // on it): a tree of 3 x 10^6 keys cost twice the time and memory.
  struct KeyHash {
    std::size_t operator()(const std::array<long long, 7>& k) const {
      std::uint64_t h = 0x9E3779B97F4A7C15ull;
      for (long long v : k) h = (h ^ static_cast<std::uint64_t>(v)) * 0xBF58476D1CE4E5B9ull, h ^= h >> 31;
      return static_cast<std::size_t>(h);
    }
  };
  std::unordered_map<std::array<long long, 7>, std::uint32_t, KeyHash> index;
  index.reserve(3 * elements.size());
  std::vector<double> weight;
  out.corners.resize(elements.size());
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const std::uint32_t t = elements[i].triangle;
    const auto bary = element_corners(elements[i]);
    const scene::Vec3 A = scene.vertex(t, 0), B = scene.vertex(t, 1), C = scene.vertex(t, 2), n = scene.normal[t];
    for (unsigned k = 0; k < 3; ++k) {
      const scene::Vec3 p = bary[k][0] * A + bary[k][1] * B + bary[k][2] * C;
      const std::array<long long, 7> key = {std::llround((p.x - lo.x) / q), std::llround((p.y - lo.y) / q),
                                            std::llround((p.z - lo.z) / q), static_cast<long long>(scene.triangle_material[t]),
                                            std::llround(n.x * 1e6),        std::llround(n.y * 1e6),
                                            std::llround(n.z * 1e6)};
      const auto [it, fresh] = index.emplace(key, static_cast<std::uint32_t>(out.positions.size()));
      if (fresh) {
        out.positions.push_back(p);
        out.values.push_back({});
        if (!E.empty()) out.irradiance.push_back({});
        weight.push_back(0);
      }
      out.corners[i][k] = it->second;
      const double a = s.area[i];
      out.values[it->second] = out.values[it->second] + a * (with_emission ? s.emitted[i] + s.reflected[i] : s.reflected[i]);
      if (!E.empty()) out.irradiance[it->second] = out.irradiance[it->second] + a * E[i];
      weight[it->second] += a;
    }
  }
  for (std::size_t v = 0; v < out.values.size(); ++v)
    if (weight[v] > 0) {
      out.values[v] = (1 / weight[v]) * out.values[v];
      if (!E.empty()) out.irradiance[v] = (1 / weight[v]) * out.irradiance[v];
    }
  return out;
}

std::size_t Solution::unhit_triangles(const scene::Scene& scene) const {
  // The pieces (triangles, or the elements on which nothing landed) neither of whose sides
  // holds a deposit.
  const std::optional<ElementMesh> mesh =
      per_triangle() ? std::nullopt : std::optional<ElementMesh>(ElementMesh(*elements, triangle_count()));
  const SurfaceMap map = mesh ? SurfaceMap(scene, *mesh) : SurfaceMap(scene);
  auto empty = [&](std::size_t surface) {
    if (surface >= tallies.incoming.size()) return true;
    const auto& in = tallies.incoming[surface];
    return in[0] == 0 && in[1] == 0 && in[2] == 0;
  };
  std::size_t n = 0;
  for (std::uint32_t i = 0; i < map.pieces(); ++i)
    if (!scene.material_of(mesh ? (*elements)[i].triangle : i).mirror && empty(i) && empty(map.back(i))) ++n;
  return n;
}

}  // namespace qmcrad::solver
