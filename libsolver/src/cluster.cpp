// Clusters of whole triangles that share one estimate (cluster.hpp).

#include "qmcrad/solver/cluster.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <numeric>
#include <unordered_map>
#include <utility>

namespace qmcrad::solver {

namespace {

// Union-find whose roots are the least member (path halving), so components do not
// depend on the order of the unions.
class Components {
 public:
  explicit Components(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void join(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::uint32_t> parent_;
};

// Vertices numbered by position (bit for bit): triangles that index different copies of
// one point still share their edge.
std::vector<std::uint32_t> vertex_ids(const scene::Scene& scene) {
  struct Hash {
    std::size_t operator()(const std::array<std::uint64_t, 3>& k) const {
      return std::hash<std::uint64_t>()(k[0] * 0x9E3779B97F4A7C15ull ^ (k[1] + 0x632BE59BD9B4E019ull) * 31 ^ k[2]);
    }
  };
  std::unordered_map<std::array<std::uint64_t, 3>, std::uint32_t, Hash> ids;
  ids.reserve(scene.vertices().size());
  std::vector<std::uint32_t> out(scene.vertices().size());
  for (std::size_t v = 0; v < out.size(); ++v) {
    const scene::Vec3& p = scene.vertices()[v];
    std::array<std::uint64_t, 3> k{};
    // +0.0 for -0.0, so that the two zeros are one position.
    const double c[3] = {p.x + 0.0, p.y + 0.0, p.z + 0.0};
    for (std::size_t i = 0; i < 3; ++i) std::memcpy(&k[i], &c[i], sizeof(double));
    out[v] = ids.emplace(k, static_cast<std::uint32_t>(ids.size())).first->second;
  }
  return out;
}

// Rule 1: the surfaces, as components of the pieces that may join.
Components surfaces(const scene::Scene& scene, const ClusterInput& in, const ClusterOptions& options) {
  const std::size_t n = in.triangle.size();
  const std::vector<std::uint32_t> id = vertex_ids(scene);
  struct Edge {
    std::uint64_t key;
    std::uint32_t piece;
  };
  std::vector<Edge> edges;
  edges.reserve(3 * n);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!in.may_join[i]) continue;
    const auto& tri = scene.triangles()[in.triangle[i]];
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint64_t a = id[tri[k]], b = id[tri[(k + 1) % 3]];
      edges.push_back({std::min(a, b) << 32 | std::max(a, b), i});
    }
  }
  std::sort(edges.begin(), edges.end(),
            [](const Edge& a, const Edge& b) { return a.key != b.key ? a.key < b.key : a.piece < b.piece; });
  const double cos_crease = std::cos(options.crease_degrees * std::numbers::pi / 180);
  Components c(n);
  for (std::size_t b = 0, e = 0; b < edges.size(); b = e) {
    for (e = b + 1; e < edges.size() && edges[e].key == edges[b].key;) ++e;
    for (std::size_t x = b; x < e; ++x)
      for (std::size_t y = x + 1; y < e; ++y) {
        const std::uint32_t s = in.triangle[edges[x].piece], t = in.triangle[edges[y].piece];
        if (scene.triangle_material()[s] == scene.triangle_material()[t] && scene.is_two_sided(s) == scene.is_two_sided(t) &&
            dot(scene.normal()[s], scene.normal()[t]) >= cos_crease)
          c.join(edges[x].piece, edges[y].piece);
      }
  }
  return c;
}

struct Piece {
  std::uint32_t index;
  scene::Vec3 centroid;
};

double axis(const scene::Vec3& v, int a) { return a == 0 ? v.x : a == 1 ? v.y : v.z; }

// Rules 2 and 3 on pieces [b, e) of one surface: each cluster's pieces get its first's index.
class Halving {
 public:
  Halving(const ClusterInput& in, const ClusterOptions& options, std::vector<std::uint32_t>& out)
      : in_(in), options_(options), out_(out) {}

  void run(std::vector<Piece>& p, std::size_t b, std::size_t e) {
    if (e - b == 1) return assign(p, b, e);
    scene::Vec3 lo = p[b].centroid, hi = lo;
    for (std::size_t i = b; i < e; ++i) {
      const scene::Vec3& c = p[i].centroid;
      lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
      hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
    }
    const scene::Vec3 d = hi - lo;
    const int a = d.x >= d.y && d.x >= d.z ? 0 : d.y >= d.z ? 1 : 2;
    std::sort(p.begin() + static_cast<std::ptrdiff_t>(b), p.begin() + static_cast<std::ptrdiff_t>(e),
              [&](const Piece& x, const Piece& y) {
                const double u = axis(x.centroid, a), v = axis(y.centroid, a);
                return u != v ? u < v : x.index < y.index;
              });
    double area = 0;
    for (std::size_t i = b; i < e; ++i) area += in_.area[p[i].index];
    // The cut: the first piece past half the area, at least one piece on either side.
    std::size_t m = b;
    double area_a = 0, hits_a = 0, hits = 0;
    for (std::size_t i = b; i < e; ++i) hits += in_.hits[p[i].index];
    while (m < e - 1 && (m == b || area_a < 0.5 * area)) {
      area_a += in_.area[p[m].index];
      hits_a += in_.hits[p[m].index];
      ++m;
    }
    if (apart(hits_a, hits - hits_a, area_a, area - area_a)) {
      run(p, b, m);
      run(p, m, e);
    } else {
      assign(p, b, e);
    }
  }

 private:
  bool apart(double na, double nb, double aa, double ab) const {
    if (na >= options_.min_hits && nb >= options_.min_hits) return true;
    const double n = na + nb, q = aa / (aa + ab);
    if (!(aa > 0 && ab > 0) || !(n > 0)) return false;
    // Under one irradiance, na is binomial (n, q): its deviation in standard deviations.
    const double sd = std::sqrt(n * q * (1 - q));
    return std::abs(na - n * q) > options_.significance * sd;
  }
  void assign(const std::vector<Piece>& p, std::size_t b, std::size_t e) {
    std::uint32_t first = p[b].index;
    for (std::size_t i = b; i < e; ++i) first = std::min(first, p[i].index);
    for (std::size_t i = b; i < e; ++i) out_[p[i].index] = first;
  }
  const ClusterInput& in_;
  const ClusterOptions& options_;
  std::vector<std::uint32_t>& out_;
};

}  // namespace

std::vector<std::uint32_t> cluster_pieces(const scene::Scene& scene, const ClusterInput& in, const ClusterOptions& options) {
  const std::size_t n = in.triangle.size();
  std::vector<std::uint32_t> out(n);
  std::iota(out.begin(), out.end(), 0u);
  Components c = surfaces(scene, in, options);
  // The pieces of each surface together, surfaces in order of their least piece.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> order;  // (root, piece)
  for (std::uint32_t i = 0; i < n; ++i)
    if (in.may_join[i]) order.push_back({c.find(i), i});
  std::sort(order.begin(), order.end());
  Halving halving(in, options, out);
  std::vector<Piece> p;
  for (std::size_t b = 0, e = 0; b < order.size(); b = e) {
    for (e = b + 1; e < order.size() && order[e].first == order[b].first;) ++e;
    if (e - b == 1) continue;
    p.clear();
    for (std::size_t i = b; i < e; ++i) {
      const auto& tri = scene.triangles()[in.triangle[order[i].second]];
      const auto& v = scene.vertices();
      p.push_back({order[i].second, (1.0 / 3) * (v[tri[0]] + v[tri[1]] + v[tri[2]])});
    }
    halving.run(p, 0, p.size());
  }
  return out;
}

ClusterCounts count_clusters(const std::vector<std::uint32_t>& cluster) {
  std::vector<std::uint32_t> size(cluster.size(), 0);
  for (const std::uint32_t c : cluster) ++size[c];
  ClusterCounts n;
  for (const std::uint32_t k : size)
    if (k > 1) ++n.clusters, n.pieces += k;
  return n;
}

}  // namespace qmcrad::solver
