// A solution's radiance from its tallies, and its smooth reconstruction (solution.hpp).

#include "qmcrad/solver/solution.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>
#include <unordered_map>

#include "qmcrad/solver/cluster.hpp"
#include "qmcrad/solver/surfaces.hpp"

namespace qmcrad::solver {

namespace {

double channel(const scene::Color& c, std::size_t k) { return k == 0 ? c.r : k == 1 ? c.g : c.b; }

}  // namespace

namespace {

// A tally's power in channel c in units of S_c (power per path).
double tally_power(const Solution& s, const std::array<Tally, 3>& t, std::size_t c) {
  if (s.tallies.paths == 0) return 0;
  // Exact integer to double (one rounding), then the units: S_c / (N 2^60).
  return static_cast<double>(t[c]) / kPowerScale * channel(s.total_power, c) / static_cast<double>(s.tallies.paths);
}

// L_A = rho / (pi |A|) (L, Psi_A) (eq. 8) of a surface of area |A| and its tally.
scene::Color reflected_radiance(const Solution& s, const scene::Color& rho, double area, const std::array<Tally, 3>& t) {
  const double k = 1.0 / (std::numbers::pi * area);
  return {rho.r * k * tally_power(s, t, 0), rho.g * k * tally_power(s, t, 1), rho.b * k * tally_power(s, t, 2)};
}

}  // namespace

double incoming_power(const Solution& s, std::size_t surface, std::size_t c) {
  return tally_power(s, s.tallies.incoming[surface], c);
}

namespace {

// Rule 3's weight of piece i (cluster.hpp): its tallies, both sides, in one path's power.
double hits_of(const Solution& sol, const SurfaceMap& map, std::uint32_t i) {
  double h = 0;
  for (std::size_t c = 0; c < 3; ++c) {
    h += static_cast<double>(sol.tallies.incoming[i][c]);
    if (map.has_back(i)) h += static_cast<double>(sol.tallies.incoming[map.back(i)][c]);
  }
  return h / (3 * kPowerScale);
}

// The clusters of a solution's pieces (cluster.hpp; none when its settings cluster none):
// whole(i) whether piece i is a whole triangle.
template <class TriangleOf, class Whole>
std::vector<std::uint32_t> clusters_of(const Solution& sol, const scene::Scene& scene, const SurfaceMap& map,
                                       TriangleOf triangle_of, Whole whole) {
  if (sol.settings.cluster_hits == 0 || sol.tallies.incoming.size() != map.size()) return {};
  const std::size_t n = map.pieces();
  ClusterInput in;
  in.triangle.resize(n), in.hits.resize(n), in.may_join.resize(n);
  in.area = sol.area;
  for (std::uint32_t i = 0; i < n; ++i) {
    in.triangle[i] = triangle_of(i);
    in.may_join[i] = whole(i) && !sol.mirror[i] && sol.area[i] > 0;
    in.hits[i] = hits_of(sol, map, i);
  }
  ClusterOptions options;
  options.min_hits = sol.settings.cluster_hits;
  return cluster_pieces(scene, in, options);
}

// The radiance of every piece (triangle, or element) from the tallies: piece i of triangle
// triangle_of(i), of area area_of(i), with barycentric corners corners_of(i), has
// surfaces numbered by map; whole(i) says whether it is a whole triangle (which may join
// a cluster). A textured piece's reflectance and emission are their means over it (the
// gather pass puts the texture back at each point: gather/solution_lookup.hpp). A piece's
// reflected radiance is its cluster's tallies (exact sums) over the cluster's summed area,
// with the piece's own reflectance; a piece alone, or every piece when the solution
// clusters none, has its own tallies over its own area (the same numbers to the bit).
template <class TriangleOf, class AreaOf, class CornersOf, class Whole>
void radiance_of_pieces(Solution& sol, const scene::Scene& scene, const SurfaceMap& map, TriangleOf triangle_of, AreaOf area_of,
                        CornersOf corners_of, Whole whole) {
  const std::size_t n = map.pieces();
  sol.emitted.assign(n, {});
  sol.reflected.assign(n, {});
  sol.reflected_back.assign(n, {});
  sol.area.assign(n, 0);
  sol.mirror.assign(n, 0);
  // A sky basis's functions, each over the same pieces (its tallies k surfaces on).
  const std::size_t surfaces = sol.tallies.incoming.size();
  const std::size_t functions = surfaces ? sol.tallies.basis.size() / surfaces : 0;
  sol.basis_reflected.assign(functions * n, {});
  sol.basis_reflected_back.assign(functions * n, {});
  std::vector<scene::Color> rho(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t t = triangle_of(i);
    const scene::Material& m = scene.material_of(t);
    // A cut-out's area is the part of it that is there (what its tally landed on).
    sol.area[i] = m.mask ? area_of(i) * scene.coverage(t, corners_of(i)) : area_of(i);
    sol.mirror[i] = m.diffuse() ? 0 : 1;
    sol.emitted[i] = m.emission_map ? scene.mean_emission(t, corners_of(i)) : m.emission;
    if (m.diffuse()) rho[i] = m.reflectance_map ? scene.mean_reflectance(t, corners_of(i)) : m.reflectance;
  }
  sol.cluster = clusters_of(sol, scene, map, triangle_of, whole);
  if (surfaces != map.size()) return;  // no tallies (yet): nothing reflected
  const auto cluster_of = [&](std::uint32_t i) { return sol.cluster.empty() ? i : sol.cluster[i]; };
  std::vector<double> area(n, 0);
  for (std::uint32_t i = 0; i < n; ++i) area[cluster_of(i)] += sol.area[i];
  std::vector<std::array<Tally, 3>> front(n), back(n);
  // which 0: the sky's (or the only) tallies; k + 1: basis function k's.
  for (std::size_t which = 0; which <= functions; ++which) {
    auto tally = [&](std::uint32_t surface) -> const std::array<Tally, 3>& {
      return which == 0 ? sol.tallies.incoming[surface] : sol.tallies.basis[(which - 1) * surfaces + surface];
    };
    std::fill(front.begin(), front.end(), std::array<Tally, 3>{});
    std::fill(back.begin(), back.end(), std::array<Tally, 3>{});
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::size_t c = 0; c < 3; ++c) {
        front[cluster_of(i)][c] += tally(i)[c];
        if (map.has_back(i)) back[cluster_of(i)][c] += tally(map.back(i))[c];
      }
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t k = cluster_of(i);
      if (sol.mirror[i] || !(area[k] > 0)) continue;  // a mirror's radiance is the view's; no area, no tally
      const scene::Color f = reflected_radiance(sol, rho[i], area[k], front[k]);
      const scene::Color b = map.has_back(i) ? reflected_radiance(sol, rho[i], area[k], back[k]) : scene::Color{};
      if (which == 0) {
        sol.reflected[i] = f;
        if (map.has_back(i)) sol.reflected_back[i] = b;
      } else {
        sol.basis_reflected[i * functions + which - 1] = f;
        if (map.has_back(i)) sol.basis_reflected_back[i * functions + which - 1] = b;
      }
    }
  }
}

}  // namespace

void Solution::compute_radiance(const scene::Scene& scene) {
  if (!per_triangle()) throw SolutionError("compute_radiance: the tallies are per triangle, the solution holds an element mesh");
  radiance_of_pieces(
      *this, scene, SurfaceMap(scene), [](std::uint32_t t) { return t; }, [&](std::uint32_t t) { return scene.area()[t]; },
      [](std::uint32_t) { return scene::Scene::kWholeTriangle; }, [](std::uint32_t) { return true; });
}

void Solution::compute_radiance(const scene::Scene& scene, const ElementMesh& mesh) {
  elements = mesh.elements();
  const std::vector<Element>& e = *elements;
  radiance_of_pieces(
      *this, scene, SurfaceMap(scene, mesh), [&](std::uint32_t i) { return e[i].triangle; },
      [&](std::uint32_t i) { return scene.area()[e[i].triangle] * area_fraction(e[i]); },
      [&](std::uint32_t i) { return element_corners(e[i]); }, [&](std::uint32_t i) { return e[i].level == 0; });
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

namespace {

// The element mesh's vertices: one where position (to 1e-9 of the scene's size: midpoints
// computed from two triangles differ in the last bits), material and plane agree, so that
// material boundaries and creases keep their discontinuities. A hash map (the first-seen
// order numbers the vertices, so the output does not depend on it): a tree of 3 x 10^6
// keys cost twice the time and memory.
class VertexIndex {
 public:
  using Key = std::array<long long, 7>;
  VertexIndex(const scene::Scene& scene, std::size_t expected) : scene_(scene) {
    lo_ = scene.vertices().empty() ? scene::Vec3{} : scene.vertices()[0];
    scene::Vec3 hi = lo_;
    for (const scene::Vec3& v : scene.vertices()) {
      lo_ = {std::min(lo_.x, v.x), std::min(lo_.y, v.y), std::min(lo_.z, v.z)};
      hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
    }
    q_ = std::max({hi.x - lo_.x, hi.y - lo_.y, hi.z - lo_.z, 1e-300}) * 1e-9;
    map_.reserve(expected);
  }
  // The vertex at p on triangle t's plane and material, numbered next when new.
  std::pair<std::uint32_t, bool> insert(const scene::Vec3& p, std::uint32_t t, std::uint32_t next) {
    const auto [it, fresh] = map_.emplace(key(p, t), next);
    return {it->second, fresh};
  }
  std::optional<std::uint32_t> find(const scene::Vec3& p, std::uint32_t t) const {
    const auto it = map_.find(key(p, t));
    return it == map_.end() ? std::nullopt : std::optional<std::uint32_t>(it->second);
  }

 private:
  Key key(const scene::Vec3& p, std::uint32_t t) const {
    const scene::Vec3 n = scene_.normal()[t];
    return {std::llround((p.x - lo_.x) / q_), std::llround((p.y - lo_.y) / q_),
            std::llround((p.z - lo_.z) / q_), static_cast<long long>(scene_.triangle_material()[t]),
            std::llround(n.x * 1e6),          std::llround(n.y * 1e6),
            std::llround(n.z * 1e6)};
  }
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = 0x9E3779B97F4A7C15ull;
      for (long long v : k) h = (h ^ static_cast<std::uint64_t>(v)) * 0xBF58476D1CE4E5B9ull, h ^= h >> 31;
      return static_cast<std::size_t>(h);
    }
  };
  const scene::Scene& scene_;
  scene::Vec3 lo_{};
  double q_ = 1;
  std::unordered_map<Key, std::uint32_t, KeyHash> map_;
};

// The T-junctions: a vertex v at the midpoint of an element's edge (a, b), which the
// element does not have as a corner, is a corner of finer elements across that edge (a
// neighbour refined more); and again at the midpoints of (a, v) and (v, b). Each as
// (v, a, b), coarse edges first (longest first; then by vertex, to be deterministic), so
// that an edge's ends have their final values before the points on it take theirs.
std::vector<std::array<std::uint32_t, 3>> t_junctions(const std::vector<Element>& elements, const scene::Scene& scene,
                                                      const std::vector<std::array<std::uint32_t, 3>>& corners,
                                                      const VertexIndex& index) {
  struct Found {
    double length;
    std::array<std::uint32_t, 3> vab;
  };
  std::vector<Found> found;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const std::uint32_t t = elements[i].triangle;
    const scene::Vec3 A = scene.vertex(t, 0), B = scene.vertex(t, 1), C = scene.vertex(t, 2);
    const auto at = [&](const Barycentric& w) { return w[0] * A + w[1] * B + w[2] * C; };
    const auto bary = element_corners(elements[i]);
    // Barycentric midpoints are exact (dyadic), so a point of this triangle is computed
    // as its own finer elements compute their corners.
    const auto walk = [&](auto&& self, std::uint32_t a, std::uint32_t b, const Barycentric& wa, const Barycentric& wb,
                          int depth) -> void {
      const Barycentric wm{0.5 * (wa[0] + wb[0]), 0.5 * (wa[1] + wb[1]), 0.5 * (wa[2] + wb[2])};
      const auto m = depth < kMaxElementLevel ? index.find(at(wm), t) : std::nullopt;
      if (!m || *m == a || *m == b) return;
      found.push_back({scene::length(at(wa) - at(wb)), {*m, a, b}});
      self(self, a, *m, wa, wm, depth + 1);
      self(self, *m, b, wm, wb, depth + 1);
    };
    for (unsigned k = 0; k < 3; ++k) walk(walk, corners[i][k], corners[i][(k + 1) % 3], bary[k], bary[(k + 1) % 3], 0);
  }
  std::sort(found.begin(), found.end(),
            [](const Found& x, const Found& y) { return x.length != y.length ? x.length > y.length : x.vab < y.vab; });
  std::vector<std::array<std::uint32_t, 3>> out;
  out.reserve(found.size());
  for (const Found& f : found) out.push_back(f.vab);
  return out;
}

}  // namespace

SmoothRadiance smooth_radiance(const Solution& s, const scene::Scene& scene, bool with_emission,
                               const std::vector<scene::Color>* per_element_irradiance) {
  SmoothRadiance out;
  const std::vector<Element> elements = elements_of(s);
  static const std::vector<scene::Color> kNone;
  const std::vector<scene::Color>& E = per_element_irradiance ? *per_element_irradiance : kNone;
  if (!E.empty() && E.size() != elements.size())
    throw std::invalid_argument("smooth_radiance: the irradiance is not one value per element");
  VertexIndex index(scene, 3 * elements.size());
  std::vector<double> weight;
  out.corners.resize(elements.size());
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const std::uint32_t t = elements[i].triangle;
    const auto bary = element_corners(elements[i]);
    const scene::Vec3 A = scene.vertex(t, 0), B = scene.vertex(t, 1), C = scene.vertex(t, 2);
    for (unsigned k = 0; k < 3; ++k) {
      const scene::Vec3 p = bary[k][0] * A + bary[k][1] * B + bary[k][2] * C;
      const auto [v, fresh] = index.insert(p, t, static_cast<std::uint32_t>(out.positions.size()));
      if (fresh) {
        out.positions.push_back(p);
        out.values.push_back({});
        if (!E.empty()) out.irradiance.push_back({});
        weight.push_back(0);
      }
      out.corners[i][k] = v;
      const double a = s.area[i];
      out.values[v] = out.values[v] + a * (with_emission ? s.emitted[i] + s.reflected[i] : s.reflected[i]);
      if (!E.empty()) out.irradiance[v] = out.irradiance[v] + a * E[i];
      weight[v] += a;
    }
  }
  for (std::size_t v = 0; v < out.values.size(); ++v)
    if (weight[v] > 0) {
      out.values[v] = (1 / weight[v]) * out.values[v];
      if (!E.empty()) out.irradiance[v] = (1 / weight[v]) * out.irradiance[v];
    }
  // A T-vertex takes what the coarse edge interpolates there: the reconstruction is then
  // continuous across the edge (otherwise the fine side shows the vertex's own mean and
  // the coarse side the mean of the edge's ends, a jump a viewer shows as a band).
  for (const auto& [v, a, b] : t_junctions(elements, scene, out.corners, index)) {
    out.values[v] = 0.5 * (out.values[a] + out.values[b]);
    if (!E.empty()) out.irradiance[v] = 0.5 * (out.irradiance[a] + out.irradiance[b]);
  }
  return out;
}

std::vector<std::uint32_t> Solution::clusters(const scene::Scene& scene) const {
  if (settings.cluster_hits == 0) return {};
  if (cluster.size() == emitted.size()) return cluster;
  const std::optional<ElementMesh> mesh =
      per_triangle() ? std::nullopt : std::optional<ElementMesh>(ElementMesh(*elements, triangle_count()));
  const SurfaceMap map = mesh ? SurfaceMap(scene, *mesh) : SurfaceMap(scene);
  return clusters_of(
      *this, scene, map, [&](std::uint32_t i) { return mesh ? (*elements)[i].triangle : i; },
      [&](std::uint32_t i) { return !mesh || (*elements)[i].level == 0; });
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
  auto triangle_of = [&](std::uint32_t i) { return mesh ? (*elements)[i].triangle : i; };
  // A clustered piece is hit when any of its cluster is: their radiance is the cluster's.
  const std::vector<std::uint32_t> grouping = clusters(scene);
  auto group = [&](std::uint32_t i) { return grouping.empty() ? i : grouping[i]; };
  std::vector<std::uint8_t> hit(map.pieces(), 0);
  for (std::uint32_t i = 0; i < map.pieces(); ++i)
    if (!empty(i) || !empty(map.back(i))) hit[group(i)] = 1;
  std::size_t n = 0;
  for (std::uint32_t i = 0; i < map.pieces(); ++i)
    if (scene.material_of(triangle_of(i)).diffuse() && !hit[group(i)]) ++n;
  return n;
}

}  // namespace qmcrad::solver
