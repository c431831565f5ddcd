#include "qmcrad/scene/validate.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <stdexcept>
#include <unordered_map>

#include "../text.hpp"
#include "cgal_soup.hpp"
#include "faces_meet.hpp"

namespace qmcrad::scene {

namespace {

// Area below this fraction of the longest edge squared: a degenerate face (zero area,
// needle or cap). An equilateral triangle has 0.43; 1e-12 is a face whose height is a
// millionth of a millionth of its length, invisible to any ray.
constexpr double kDegenerate = 1e-12;
// Below this fraction of the total area a triangle is "tiny": hit by almost no path.
constexpr double kTiny = 1e-9;

double tolerance_for(const Scene& s, double requested) { return requested > 0 ? requested : 1e-6 * s.bounds().diagonal(); }

// Disjoint sets with path halving; a union keeps the smaller root.
struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// An undirected edge (a, b) as one key.
std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b); }

// Union of vertices within tol (Euclidean), by a grid of cells of size tol: neighbours lie
// in the 27 cells around. Returns the representative (smallest index) of each vertex.
std::vector<std::uint32_t> weld_map(const std::vector<Vec3>& v, double tol) {
  UnionFind sets(v.size());
  const double cell = tol > 0 ? tol : 1.0;
  struct Key {
    long long x, y, z;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      // In unsigned arithmetic (the bits of the signed products, without their overflow,
      // which a coordinate of 1e20 reaches).
      const auto u = [](long long c) { return static_cast<unsigned long long>(c); };
      return std::hash<unsigned long long>()(u(k.x) * 73856093ULL ^ u(k.y) * 19349663ULL ^ u(k.z) * 83492791ULL);
    }
  };
  std::unordered_map<Key, std::vector<std::uint32_t>, KeyHash> grid;
  // A cell's index, clamped to the range of long long (a coordinate of 1e20 over a tolerance
  // of 1e-6 is past it; such far cells merge, and the distance test still decides).
  auto index = [&](double c) { return static_cast<long long>(std::clamp(std::floor(c / cell), -0x1p62, 0x1p62)); };
  auto key_of = [&](const Vec3& p) { return Key{index(p.x), index(p.y), index(p.z)}; };
  const Vec3 origin = v.empty() ? Vec3{} : v[0];
  for (std::uint32_t i = 0; i < v.size(); ++i) {
    const Vec3 p = v[i] - origin;
    const Key k = key_of(p);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          auto it = grid.find({k.x + dx, k.y + dy, k.z + dz});
          if (it == grid.end()) continue;
          for (std::uint32_t j : it->second) {
            const bool near = tol > 0 ? length(v[j] - v[i]) <= tol : v[j] == v[i];
            if (near) sets.unite(i, j);
          }
        }
    grid[k].push_back(i);
  }
  for (std::uint32_t i = 0; i < v.size(); ++i) sets.parent[i] = sets.find(i);
  return std::move(sets.parent);
}

bool degenerate(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double longest = std::max({dot(b - a, b - a), dot(c - b, c - b), dot(a - c, a - c)});
  const double area = triangle_frame(a, b, c).area;
  return !(area > kDegenerate * longest) || longest == 0;
}

std::array<std::uint32_t, 3> sorted(std::array<std::uint32_t, 3> t) {
  std::sort(t.begin(), t.end());
  return t;
}

// Canonical rotation (smallest index first), which keeps the winding.
std::array<std::uint32_t, 3> rotated(std::array<std::uint32_t, 3> t) {
  while (t[0] > t[1] || t[0] > t[2]) t = {t[1], t[2], t[0]};
  return t;
}

struct EdgeCounts {
  std::size_t boundary = 0, non_manifold = 0, inconsistent = 0;
};

EdgeCounts count_edges(const detail::Triangles& tris) {
  // For each undirected edge: how many faces, and how many run from its smaller vertex.
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> edges;
  edges.reserve(tris.size() * 2);
  for (const auto& t : tris)
    for (std::size_t c = 0; c < 3; ++c) {
      const std::uint32_t a = t[c], b = t[(c + 1) % 3];
      auto& e = edges[edge_key(a, b)];
      ++e.first;
      if (a < b) ++e.second;
    }
  EdgeCounts n;
  for (const auto& [key, e] : edges) {
    if (e.first == 1)
      ++n.boundary;
    else if (e.first > 2)
      ++n.non_manifold;
    else if (e.second != 1)
      ++n.inconsistent;
  }
  return n;
}

// The faces topology is judged on: on welded vertices, without the degenerate ones and
// without copies (the same three vertices wound the same way). Faces on the same three
// vertices wound the other way (back to back) are kept and named.
struct Sifted {
  detail::Triangles faces;
  std::vector<std::uint32_t> origin;  // each face's index in the scene
  std::size_t degenerate = 0, duplicates = 0;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> back_to_back;  // scene indices
};

// Faces overlapping in one plane, told apart (validate): two one-sided faces facing
// opposite ways are a sheet's two sides (the ray caster hits each from its own side:
// RayCaster::settle); any other pair flickers.
struct Overlapping {
  std::set<std::uint32_t> coincident, back_to_back;
  void add(const Scene& s, std::uint32_t a, std::uint32_t b, bool opposite) {
    auto& set = opposite && !s.is_two_sided(a) && !s.is_two_sided(b) ? back_to_back : coincident;
    set.insert(a);
    set.insert(b);
  }
};

// Degeneracy is judged on the input's own positions (validate: what light sees) or on the
// welded ones (clean: what it will write).
enum class Positions { Input, Welded };

Sifted sift(const Scene& s, const std::vector<std::uint32_t>& rep, Positions positions) {
  Sifted out;
  std::unordered_map<std::uint32_t, std::size_t> kept_at;  // a kept face's place in out.faces
  std::map<std::array<std::uint32_t, 3>, std::vector<std::pair<std::array<std::uint32_t, 3>, std::uint32_t>>> by_set;
  for (std::size_t t = 0; t < s.triangle_count(); ++t) {
    const auto& tri = s.triangles()[t];
    const std::array<std::uint32_t, 3> w{rep[tri[0]], rep[tri[1]], rep[tri[2]]};
    const bool flat = positions == Positions::Input ? degenerate(s.vertex(t, 0), s.vertex(t, 1), s.vertex(t, 2))
                                                    : degenerate(s.vertices()[w[0]], s.vertices()[w[1]], s.vertices()[w[2]]);
    if (w[0] == w[1] || w[1] == w[2] || w[2] == w[0] || flat) {
      ++out.degenerate;
      continue;
    }
    auto& same = by_set[sorted(w)];
    const auto rot = rotated(w);
    if (const auto copy = std::find_if(same.begin(), same.end(), [&](const auto& e) { return e.first == rot; });
        copy != same.end()) {
      ++out.duplicates;
      // A copy adds nothing to the topology; the later of two copies is the one kept (its
      // material: a decal is written after the surface it lies on).
      out.origin[kept_at[copy->second]] = static_cast<std::uint32_t>(t);
      continue;
    }
    for (const auto& e : same) out.back_to_back.emplace_back(e.second, static_cast<std::uint32_t>(t));
    same.emplace_back(rot, static_cast<std::uint32_t>(t));
    kept_at[static_cast<std::uint32_t>(t)] = out.faces.size();
    out.faces.push_back(w);
    out.origin.push_back(static_cast<std::uint32_t>(t));
  }
  return out;
}

// Coincident faces that clean resolves (README, "qmcrad-mesh"): of two faces overlapping
// in one plane and facing the same way (z-fighting copies of one surface), one that lies
// wholly within the other (its corners within tol of the other's edges, inside) and has
// the same material is dropped: the surface is then one face thick and nothing of its
// look is lost. A pair of different materials (a decal on a wall), a partial overlap and a
// pair back to back (one-sided, the two sides of a sheet) are left; all but the last are
// counted.
std::vector<std::uint8_t> covered_faces(const Scene& s, const detail::Triangles& tris, const std::vector<std::uint32_t>& origin,
                                        double tol, CleanCounts& out) {
  std::vector<std::uint8_t> covered(tris.size(), 0);
  const auto point = [&](std::uint32_t f, std::size_t k) { return s.vertices()[tris[f][k]]; };
  const auto normal = [&](std::uint32_t f) {
    const Vec3 n = cross(point(f, 1) - point(f, 0), point(f, 2) - point(f, 0));
    return (1 / length(n)) * n;
  };
  // Whether every corner of b lies in a, within tol of its edges.
  const auto within = [&](std::uint32_t b, std::uint32_t a) {
    const Vec3 n = normal(a);
    for (std::size_t k = 0; k < 3; ++k)
      for (std::size_t e = 0; e < 3; ++e) {
        const Vec3 p = point(a, e), q = point(a, (e + 1) % 3);
        if (dot(cross(q - p, point(b, k) - p), n) / length(q - p) < -tol) return false;
      }
    return true;
  };
  for (const auto& [a, b] : detail::self_intersecting_pairs(s.vertices(), tris)) {
    const Vec3 na = normal(a), nb = normal(b);
    if (!detail::in_one_plane(point(a, 0), na, point(b, 0), nb, tol)) continue;
    if (covered[a] || covered[b]) continue;
    if (!detail::overlaps({point(a, 0), point(a, 1), point(a, 2)}, {point(b, 0), point(b, 1), point(b, 2)}, tol)) continue;
    const bool same_material = s.triangle_material()[origin[a]] == s.triangle_material()[origin[b]];
    if (dot(na, nb) > 0 && same_material && within(b, a)) {
      covered[b] = 1;
    } else if (dot(na, nb) > 0 && same_material && within(a, b)) {
      covered[a] = 1;
    } else {
      // A sheet's two one-sided sides, back to back, are as they should be (validate).
      const bool sheet = dot(na, nb) < 0 && !s.is_two_sided(origin[a]) && !s.is_two_sided(origin[b]);
      if (!sheet) ++out.coincident_left;
      continue;
    }
    ++out.dropped_coincident;
  }
  return covered;
}

// The faces (and their origins and turns) that covered_faces does not drop.
void drop_covered(const std::vector<std::uint8_t>& covered, detail::Triangles& tris, std::vector<std::uint32_t>& origin,
                  std::vector<std::uint8_t>& turned) {
  std::size_t n = 0;
  for (std::size_t f = 0; f < tris.size(); ++f)
    if (!covered[f]) tris[n] = tris[f], origin[n] = origin[f], turned[n] = turned[f], ++n;
  tris.resize(n), origin.resize(n), turned.resize(n);
}

// What a cleaned scene keeps of the input as it is: everything that is not geometry.
void carry_all_but_geometry(const Scene& s, SceneDescription& c) {
  c.surface_names = s.surface_names();
  c.cameras = s.cameras();
  c.light_sources = s.light_sources();
  c.grids = s.grids();
  c.portals = s.portals();
  c.site = s.site();
  c.solver_defaults = s.solver_defaults();
  c.render_defaults = s.render_defaults();
}

}  // namespace

bool ValidationReport::has_warnings() const {
  return degenerate_faces || duplicate_vertices || duplicate_faces || coincident_faces || non_manifold_edges || boundary_edges ||
         inconsistent_edges || self_crossings || tiny_triangles || lights + light_sources == 0;
}

ValidationReport validate(const Scene& s, const ValidationOptions& options) {
  ValidationReport r;
  r.vertices = s.vertices().size();
  r.triangles = s.triangle_count();
  r.materials = s.materials().size();
  r.lights = s.lights().size();
  r.light_sources = s.light_sources().size();
  r.total_area = s.total_area();
  r.weld_tolerance = tolerance_for(s, options.weld_tolerance);

  const auto rep = weld_map(s.vertices(), r.weld_tolerance);
  for (std::uint32_t i = 0; i < rep.size(); ++i) r.duplicate_vertices += rep[i] != i;

  for (std::size_t t = 0; t < s.triangle_count(); ++t)
    if (s.area()[t] < kTiny * s.total_area()) ++r.tiny_triangles;
  Sifted sifted = sift(s, rep, Positions::Input);
  const detail::Triangles& welded = sifted.faces;
  const std::vector<std::uint32_t>& origin = sifted.origin;
  r.degenerate_faces = sifted.degenerate;
  r.duplicate_faces = sifted.duplicates;
  Overlapping overlapping;  // faces on one vertex set wound both ways, and below, faces overlapping in their plane
  for (const auto& [a, b] : sifted.back_to_back) overlapping.add(s, a, b, true);
  const EdgeCounts edges = count_edges(welded);
  r.boundary_edges = edges.boundary;
  r.non_manifold_edges = edges.non_manifold;
  r.inconsistent_edges = edges.inconsistent;
  // Closed, for light: the one-sided faces enclose (a two-sided sheet inside may have
  // edges of its own); a scene of two-sided faces only must enclose by itself.
  detail::Triangles one_sided;
  for (std::size_t k = 0; k < welded.size(); ++k)
    if (!s.is_two_sided(origin[k])) one_sided.push_back(welded[k]);
  const EdgeCounts enclosure = one_sided.empty() ? edges : count_edges(one_sided);
  r.closed = !welded.empty() && enclosure.boundary == 0 && enclosure.non_manifold == 0;

  if (options.self_intersections && !welded.empty()) {
    r.self_intersections_checked = true;
    for (const auto& [a, b] : detail::self_intersecting_pairs(s.vertices(), welded)) {
      // Coplanar overlapping faces are coincident rather than crossing.
      const Vec3 na = s.normal()[origin[a]], nb = s.normal()[origin[b]];
      if (detail::in_one_plane(s.vertex(origin[a], 0), na, s.vertex(origin[b], 0), nb, r.weld_tolerance)) {
        const std::uint32_t fa = origin[a], fb = origin[b];
        if (detail::overlaps({s.vertex(fa, 0), s.vertex(fa, 1), s.vertex(fa, 2)},
                             {s.vertex(fb, 0), s.vertex(fb, 1), s.vertex(fb, 2)}, r.weld_tolerance)) {
          overlapping.add(s, fa, fb, dot(na, nb) < 0);
        } else {  // side by side in one plane: in contact only
          ++r.self_intersections;
          ++r.self_touchings;
        }
      } else {
        ++r.self_intersections;
        ++(detail::crossing(s, origin[a], origin[b], r.weld_tolerance) ? r.self_crossings : r.self_touchings);
      }
    }
  }
  r.coincident_faces = overlapping.coincident.size();
  r.back_to_back_faces = overlapping.back_to_back.size();
  if (welded.empty()) {
    r.unusable = true;
    r.unusable_reason = "no face has a positive area";
  }
  return r;
}

using Barycentric3 = std::array<double, 3>;

// The corners' values at barycentric coordinates w.
Vec3 weighted(const Barycentric3& w, const std::array<Vec3, 3>& v) { return w[0] * v[0] + w[1] * v[1] + w[2] * v[2]; }
TexCoord weighted(const Barycentric3& w, const std::array<TexCoord, 3>& v) {
  TexCoord out{};
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = w[0] * v[0][i] + w[1] * v[1][i] + w[2] * v[2][i];
  return out;
}

// s with the faces cut_faces replaced by their pieces (corners in cut_points, appended to
// the vertices), each with its face's attributes, interpolated at its corners.
Scene with_pieces(const Scene& s, const std::set<std::uint32_t>& cut_faces, const std::vector<Vec3>& cut_points,
                  const std::vector<std::pair<std::uint32_t, std::array<std::uint32_t, 3>>>& pieces) {
  SceneDescription d = s.description();
  SceneDescription kept = d;
  kept.triangles.clear(), kept.triangle_material.clear(), kept.two_sided.clear(), kept.corner_normals.clear();
  kept.triangle_surface.clear();
  for (auto& set : kept.texcoords) set.clear();
  const auto base = static_cast<std::uint32_t>(d.vertices.size());
  kept.vertices.insert(kept.vertices.end(), cut_points.begin(), cut_points.end());
  // Appends face f of d (or a piece of it with corners p, interpolated from f's).
  auto add = [&](std::uint32_t f, std::array<std::uint32_t, 3> tri, const std::array<Barycentric3, 3>* w) {
    kept.triangles.push_back(tri);
    kept.triangle_material.push_back(d.triangle_material[f]);
    if (!d.two_sided.empty()) kept.two_sided.push_back(d.two_sided[f]);
    if (d.triangle_surface.size() == d.triangles.size()) kept.triangle_surface.push_back(d.triangle_surface[f]);
    auto mix = [&](const auto& corners) {
      auto c = corners;
      if (w)
        for (std::size_t k = 0; k < 3; ++k) c[k] = weighted((*w)[k], corners);
      return c;
    };
    if (d.corner_normals.size() == d.triangles.size()) kept.corner_normals.push_back(mix(d.corner_normals[f]));
    for (std::size_t set = 0; set < d.texcoords.size(); ++set)
      if (d.texcoords[set].size() == d.triangles.size()) kept.texcoords[set].push_back(mix(d.texcoords[set][f]));
  };
  for (std::uint32_t f = 0; f < d.triangles.size(); ++f)
    if (!cut_faces.count(f)) add(f, d.triangles[f], nullptr);
  for (const auto& [f, corners] : pieces) {
    std::array<std::uint32_t, 3> tri{base + corners[0], base + corners[1], base + corners[2]};
    const Vec3 a = s.vertex(f, 0), b = s.vertex(f, 1), c = s.vertex(f, 2), n = s.normal()[f];
    // Wound as the face it lies in (flattened along a negative axis, the cut turns it).
    const Vec3 p0 = kept.vertices[tri[0]], p1 = kept.vertices[tri[1]], p2 = kept.vertices[tri[2]];
    if (dot(cross(p1 - p0, p2 - p0), n) < 0) std::swap(tri[1], tri[2]);
    std::array<Barycentric3, 3> w{};
    const double whole = dot(cross(b - a, c - a), n);
    for (std::size_t k2 = 0; k2 < 3; ++k2) {
      const Vec3 p = kept.vertices[tri[k2]];
      w[k2] = {dot(cross(b - p, c - p), n) / whole, dot(cross(c - p, a - p), n) / whole, 0};
      w[k2][2] = 1 - w[k2][0] - w[k2][1];
    }
    add(f, tri, &w);
  }
  return Scene(std::move(kept));
}

// clean --split-crossings: the faces that cross another (detail::crossing(): they pass
// through each other) are cut along the lines where they meet, and faces that
// overlap in one plane facing the same way along each other's edges, the earlier's part
// under the later dropped (cut_soup, one face at a time); each piece keeps its face's
// material, sidedness and surface, and its corners' texture coordinates and shading normals
// are interpolated. Faces around keep their edges (where a cut ends on one there is a
// T-junction: the new vertex lies on the edge, no gap). Returns the scene to clean; none
// when nothing was cut (nothing crosses, or no group could be: out.split_left says so).
std::optional<Scene> split_crossings(const Scene& s, double tol, CleanCounts& out) {
  const std::vector<std::uint32_t> rep = weld_map(s.vertices(), tol);
  const Sifted sifted = sift(s, rep, Positions::Welded);
  std::vector<detail::CutPair> pairs;  // input indices, a < b
  for (const auto& [x, y] : detail::self_intersecting_pairs(s.vertices(), sifted.faces)) {
    const std::uint32_t fa = std::min(sifted.origin[x], sifted.origin[y]), fb = std::max(sifted.origin[x], sifted.origin[y]);
    const Vec3 na = s.normal()[fa], nb = s.normal()[fb];
    const bool coplanar = dot(na, nb) > 0 && detail::in_one_plane(s.vertex(fa, 0), na, s.vertex(fb, 0), nb, tol);
    if (coplanar ? detail::overlaps({s.vertex(fa, 0), s.vertex(fa, 1), s.vertex(fa, 2)},
                                    {s.vertex(fb, 0), s.vertex(fb, 1), s.vertex(fb, 2)}, tol)
                 : detail::crossing(s, fa, fb, tol))
      pairs.push_back({fa, fb, coplanar});
  }
  if (pairs.empty()) return std::nullopt;
  // Groups of faces joined by pairs, each cut on its own: one that fails is left.
  UnionFind groups(s.triangle_count());
  for (const detail::CutPair& p : pairs) groups.unite(p.a, p.b);
  std::map<std::uint32_t, std::vector<std::uint32_t>> members;  // group -> faces, in order
  std::map<std::uint32_t, std::vector<detail::CutPair>> pairs_of;
  {
    std::set<std::uint32_t> faces;
    for (const detail::CutPair& p : pairs) faces.insert(p.a), faces.insert(p.b), pairs_of[groups.find(p.a)].push_back(p);
    for (const std::uint32_t f : faces) members[groups.find(f)].push_back(f);
  }
  std::set<std::uint32_t> cut_faces;
  std::vector<Vec3> cut_points;
  std::vector<std::pair<std::uint32_t, std::array<std::uint32_t, 3>>> pieces;  // (input face, corners in cut_points)
  for (const auto& [group, faces_of_group] : members) {
    // The group's faces on their own points (welded: shared where the model shares them).
    std::vector<Vec3> points;
    std::unordered_map<std::uint32_t, std::uint32_t> local_point, local_face;
    detail::Triangles faces;
    for (const std::uint32_t f : faces_of_group) {
      std::array<std::uint32_t, 3> t{};
      for (std::size_t k = 0; k < 3; ++k) {
        const std::uint32_t v = rep[s.triangles()[f][k]];
        auto [it, fresh] = local_point.try_emplace(v, static_cast<std::uint32_t>(points.size()));
        if (fresh) points.push_back(s.vertices()[v]);
        t[k] = it->second;
      }
      local_face[f] = static_cast<std::uint32_t>(faces.size());
      faces.push_back(t);
    }
    std::vector<detail::CutPair> local_pairs;
    for (const detail::CutPair& p : pairs_of[group]) local_pairs.push_back({local_face.at(p.a), local_face.at(p.b), p.coplanar});
    try {
      const detail::Refinement cut = detail::cut_soup(points, faces, local_pairs);
      const auto base = static_cast<std::uint32_t>(cut_points.size());
      cut_points.insert(cut_points.end(), cut.points.begin(), cut.points.end());
      for (std::size_t k = 0; k < cut.pieces.size(); ++k)
        pieces.push_back(
            {faces_of_group[cut.origin[k]], {base + cut.pieces[k][0], base + cut.pieces[k][1], base + cut.pieces[k][2]}});
      cut_faces.insert(faces_of_group.begin(), faces_of_group.end());
      out.split_covered += cut.covered;
    } catch (const std::exception& e) {  // CGAL's assertions (CGAL::Failure_exception)
      out.split_left += faces_of_group.size();
      if (out.split_error.empty()) out.split_error = e.what();
    }
  }
  if (cut_faces.empty()) return std::nullopt;
  out.split_faces = cut_faces.size();
  out.split_pieces = pieces.size();
  return with_pieces(s, cut_faces, cut_points, pieces);
}

namespace {

CleanResult clean_pass(const Scene& input, const CleanOptions& options) {
  CleanCounts out;
  std::optional<Scene> split;
  if (options.split_crossings) split = split_crossings(input, tolerance_for(input, options.weld_tolerance), out);
  const Scene& s = split ? *split : input;
  const double tol = tolerance_for(s, options.weld_tolerance);
  const auto rep = weld_map(s.vertices(), tol);
  for (std::uint32_t i = 0; i < rep.size(); ++i) out.welded_vertices += rep[i] != i;

  Sifted sifted = sift(s, rep, Positions::Welded);
  detail::Triangles& tris = sifted.faces;
  const std::vector<std::uint32_t>& origin = sifted.origin;
  out.dropped_degenerate = sifted.degenerate;
  out.dropped_duplicates = sifted.duplicates;
  if (tris.empty()) throw detail::invalid({s.source(), 0}, "nothing left after clean-up: every face is degenerate");

  // Orient each connected part; keep the winding of the larger area of the input.
  const auto flipped = detail::orient_soup(s.vertices(), tris);
  std::vector<std::uint32_t> part(tris.size());
  {
    // Parts: faces joined through shared (welded) edges.
    UnionFind parts(tris.size());
    std::unordered_map<std::uint64_t, std::uint32_t> edge_face;
    for (std::uint32_t f = 0; f < tris.size(); ++f)
      for (std::size_t c = 0; c < 3; ++c) {
        auto [it, inserted] = edge_face.try_emplace(edge_key(tris[f][c], tris[f][(c + 1) % 3]), f);
        if (!inserted) parts.unite(f, it->second);
      }
    for (std::uint32_t f = 0; f < tris.size(); ++f) part[f] = parts.find(f);
  }
  std::unordered_map<std::uint32_t, double> flipped_area, kept_area;
  for (std::uint32_t f = 0; f < tris.size(); ++f) (flipped[f] ? flipped_area : kept_area)[part[f]] += s.area()[origin[f]];
  std::vector<std::uint8_t> turned(tris.size(), 0);
  for (std::uint32_t f = 0; f < tris.size(); ++f) {
    const bool reverse_part = flipped_area[part[f]] > kept_area[part[f]];
    const bool flip = flipped[f] != (reverse_part ? 1 : 0);
    if (flip) {
      std::swap(tris[f][1], tris[f][2]);
      turned[f] = 1;
      ++out.flipped_faces;
    }
  }

  drop_covered(covered_faces(s, tris, origin, tol, out), tris, sifted.origin, turned);

  // Compact the vertices; carry materials, textures, sidedness, the shading normals,
  // cameras, lights, grids, portals, the site and defaults: everything but the geometry.
  SceneDescription c;
  c.source = s.source();
  c.materials = s.materials();
  c.textures = s.textures();
  // Texture coordinates follow their corners when a face is turned.
  c.texcoords.resize(s.texcoords().size());
  for (std::size_t set = 0; set < s.texcoords().size(); ++set) {
    if (s.texcoords()[set].size() != s.triangle_count()) continue;
    for (std::uint32_t f = 0; f < tris.size(); ++f) {
      std::array<TexCoord, 3> k = s.texcoords()[set][origin[f]];
      if (turned[f]) std::swap(k[1], k[2]);
      c.texcoords[set].push_back(k);
    }
  }
  // Shading normals follow their corners when a face is turned, as the coordinates do (and
  // keep their sense: a face turned to agree with its neighbours was wound wrongly, its
  // normals, shared with theirs, were not).
  if (s.corner_normals().size() == s.triangle_count())
    for (std::uint32_t f = 0; f < tris.size(); ++f) {
      std::array<Vec3, 3> k = s.corner_normals()[origin[f]];
      if (turned[f]) std::swap(k[1], k[2]);
      c.corner_normals.push_back(k);
    }
  carry_all_but_geometry(s, c);
  std::vector<std::uint32_t> remap(s.vertices().size(), kNoVertex);
  for (std::uint32_t f = 0; f < tris.size(); ++f) {
    std::array<std::uint32_t, 3> t{};
    for (std::size_t k = 0; k < 3; ++k) {
      std::uint32_t& m = remap[tris[f][k]];
      if (m == kNoVertex) {
        m = static_cast<std::uint32_t>(c.vertices.size());
        c.vertices.push_back(s.vertices()[tris[f][k]]);
      }
      t[k] = m;
    }
    c.triangles.push_back(t);
    c.triangle_material.push_back(s.triangle_material()[origin[f]]);
    c.two_sided.push_back(s.is_two_sided(origin[f]) ? 1 : 0);
    if (!s.triangle_surface().empty()) c.triangle_surface.push_back(s.triangle_surface()[origin[f]]);
  }
  out.unused_vertices_removed = s.vertices().size() - out.welded_vertices - c.vertices.size();
  return {Scene(std::move(c)), out};
}

}  // namespace

// With split_crossings, clean runs again on its own result while a pass still cuts, three
// passes at most: welding the pieces' corners moves them by up to the tolerance, which can
// open new slivers of overlap along the cuts (assimp's regr01.obj: 40 faces overlapping
// one facing the same way after one pass, 1 after three). Counts of what was done add up
// over the passes; what is left is the last pass's.
CleanResult clean(const Scene& input, const CleanOptions& options) {
  CleanResult r = clean_pass(input, options);
  bool cut = r.counts.split_faces > 0;
  for (int pass = 1; options.split_crossings && cut && pass < 3; ++pass) {
    CleanResult next = clean_pass(r.scene, options);
    cut = next.counts.split_faces > 0;
    CleanCounts& a = next.counts;
    const CleanCounts& b = r.counts;
    a.welded_vertices += b.welded_vertices, a.dropped_degenerate += b.dropped_degenerate;
    a.dropped_duplicates += b.dropped_duplicates, a.flipped_faces += b.flipped_faces;
    a.unused_vertices_removed += b.unused_vertices_removed, a.dropped_coincident += b.dropped_coincident;
    a.split_faces += b.split_faces, a.split_pieces += b.split_pieces, a.split_covered += b.split_covered;
    r = std::move(next);
  }
  return r;
}

}  // namespace qmcrad::scene
