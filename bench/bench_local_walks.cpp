// Where a walk takes its quasi-random numbers from, on the 4 x 4 furnace cube (the unit cube,
// each face cut into 4 x 4 squares, 96 of them or 192 triangles; --cells sets the 4; rho = 1/2, L0 = 1/2, exact
// L = 1 everywhere), roulette walks and the collision estimator, as RenderPark's random-walk
// radiosity and qmcrad's particle pass. The cube is cast analytically, so this measures the
// error of each sampling layout, not a ray caster (docs/RESULTS.md section 7):
//   path            qmcrad's: path i takes point i of one (2M + 4)-dimensional sequence
//                   (u0 the element by power and, by its remainder, one coordinate of the
//                   point; u1 the other; u2, u3 the direction; two a bounce, the first's
//                   remainder after the roulette reused)
//   element         RenderPark's: each element has its own 5-dimensional sequence; the
//                   element's k-th outgoing ray (a birth or a bounce) takes its point k
//                   (point on the element, direction, survival). Births are spread over the
//                   elements systematically; bounces are taken a generation at a time, in
//                   path order. The walk is continuous: a bounce leaves from the hit.
//   element-discrete  the same, each bounce leaving from its point's position on the
//                   element hit (RenderPark's discrete walk: the element-wise system)
//   element-sorted  array-RQMC per element: a generation's hits on an element are sorted
//                   along a Hilbert curve of the face, and matched to the element's next
//                   points sorted by a sixth coordinate; continuous
// Plain Sobol and Halton are the same sequence on every element (as RenderPark's); the
// randomised kinds are seeded per element.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "qmcrad/qmc/error.hpp"
#include "qmcrad/qmc/hilbert.hpp"
#include "qmcrad/qmc/sequence.hpp"

namespace {

using qmcrad::qmc::Sequence;
using qmcrad::qmc::SequenceOptions;

constexpr double kRho = 0.5;      // every face's reflectance, and the roulette's survival
constexpr double kL0 = 0.5;       // every face's emission (the exact L is L0 / (1 - rho) = 1)
constexpr std::uint32_t kM = 52;  // the cap: rho^(M+2) < 2^-53, as qmcrad's roulette default

struct Point {
  double x[3];
};

struct Cube {
  bool quads;
  int kCells;  // squares per face side
  std::size_t elements() const { return static_cast<std::size_t>(quads ? 6 * kCells * kCells : 12 * kCells * kCells); }

  // Face f lies in x_a = f % 2 (a = f / 2), its coordinates x_b, x_c (b, c the next axes).
  static void axes(int f, int& a, int& b, int& c) {
    a = f / 2;
    b = (a + 1) % 3;
    c = (a + 2) % 3;
  }

  // The element holding face coordinates (s, t) of face f: the square, or the triangle of
  // it (each square cut along its diagonal s + t = 1, as qmcrad's uniform refinement of
  // the cube's two triangles a face).
  std::size_t element_of(int f, double s, double t) const {
    const int i = std::min(kCells - 1, static_cast<int>(s * kCells));
    const int j = std::min(kCells - 1, static_cast<int>(t * kCells));
    const auto square = static_cast<std::size_t>((f * kCells + i) * kCells + j);
    if (quads) return square;
    return 2 * square + (s * kCells - i + t * kCells - j < 1 ? 0 : 1);
  }

  // A uniform point of element e from (u, v), and its face.
  Point point_on(std::size_t e, double u, double v, int& face) const {
    const int square = static_cast<int>(quads ? e : e / 2);
    const int j = square % kCells, i = (square / kCells) % kCells;
    face = square / (kCells * kCells);
    double s = u, t = v;
    if (!quads) {  // the square-root map onto the triangle (0,0),(1,0),(0,1), or its opposite
      const double r = std::sqrt(u);
      s = r * (1 - v);
      t = r * v;
      if (e % 2) {
        const double b0 = 1 - r;
        s = b0 + r * v;
        t = b0 + r * (1 - v);
      }
    }
    int a, b, c;
    axes(face, a, b, c);
    Point p;
    p.x[a] = face % 2 ? 1.0 : 0.0;
    p.x[b] = (i + s) / kCells;
    p.x[c] = (j + t) / kCells;
    return p;
  }

  // The ray from p on face f, cosine-distributed from (u, v) about the inward normal, to
  // the face it hits: the element, the hit point and its face.
  std::size_t cast(const Point& p, int f, double u, double v, Point& q, int& hit_face) const {
    int a, b, c;
    axes(f, a, b, c);
    const double r = std::sqrt(u), phi = 2 * std::numbers::pi * v;
    double d[3];
    d[a] = std::sqrt(std::max(0.0, 1 - u)) * (f % 2 ? -1 : 1);
    d[b] = r * std::cos(phi);
    d[c] = r * std::sin(phi);
    double best = 1e300;
    int axis = a, side = f % 2 ? 0 : 1;
    for (int k = 0; k < 3; ++k) {
      if (d[k] == 0) continue;
      const double t = d[k] > 0 ? (1 - p.x[k]) / d[k] : -p.x[k] / d[k];
      if (t > 0 && t < best) {
        best = t;
        axis = k;
        side = d[k] > 0 ? 1 : 0;
      }
    }
    for (int k = 0; k < 3; ++k) q.x[k] = std::clamp(p.x[k] + best * d[k], 0.0, std::nextafter(1.0, 0.0));
    q.x[axis] = static_cast<double>(side);
    hit_face = 2 * axis + side;
    int a2, b2, c2;
    axes(hit_face, a2, b2, c2);
    return element_of(hit_face, q.x[b2], q.x[c2]);
  }

  // Position along a Hilbert curve of the face (2^16 cells a side).
  static std::uint64_t hilbert(const Point& q, int face) {
    int a, b, c;
    axes(face, a, b, c);
    return qmcrad::qmc::hilbert_index(q.x[b], q.x[c], 16);
  }
};

struct Result {
  double error, first;  // area-weighted RMS error of L; the first hits' share of it
};

// Radiance from hit counts: L_j = L0 + rho (power in) / A_j, each path carrying
// (L0 x 6) / N (the total emitted power over N).
double rms(const std::vector<double>& hits, std::uint64_t n, std::size_t elements, bool reflected_only) {
  double sum = 0;
  for (const double h : hits) {
    const double l =
        (reflected_only ? 0.0 : kL0) + kRho * h * (kL0 * 6.0 / static_cast<double>(n)) / (6.0 / static_cast<double>(elements));
    const double exact = reflected_only ? kRho * kL0 : 1.0;  // the first hits: rho L0
    sum += (l - exact) * (l - exact);
  }
  return std::sqrt(sum / static_cast<double>(elements));
}

SequenceOptions options(const std::string& kind, std::uint32_t dims, std::uint64_t seed, std::uint64_t points) {
  SequenceOptions o;
  o.kind = qmcrad::qmc::parse_sequence(kind);
  o.dims = dims;
  o.seed = seed;
  o.points = points;
  if (dims > qmcrad::qmc::sequence_info(o.kind).max_dims) o.padding = qmcrad::qmc::Padding::ScrambledSobol;
  return o;
}

Result path_walks(const Cube& cube, const std::string& kind, std::uint64_t n) {
  const std::size_t E = cube.elements();
  const std::uint32_t dims = 2 * kM + 4;
  SequenceOptions o = options(kind, dims, 1, n);
  // qmcrad's rule for unrandomised kinds in roulette walks: native up to the 10^-3 walk's
  // 20 dimensions, padding past them.
  if (qmcrad::qmc::sequence_info(o.kind).randomisation == qmcrad::qmc::Randomisation::None) {
    o.native_limit = 20;
    o.padding = qmcrad::qmc::Padding::ScrambledSobol;
  }
  const Sequence seq(o);
  std::vector<double> hits(E, 0), first(E, 0), u(dims);
  for (std::uint64_t i = 0; i < n; ++i) {
    seq.point(i, u);
    const double x = u[0] * static_cast<double>(E);
    const std::size_t e = std::min(E - 1, static_cast<std::size_t>(x));
    int f;
    Point p = cube.point_on(e, std::min(x - static_cast<double>(e), std::nextafter(1.0, 0.0)), u[1], f);
    double u1 = u[2], u2 = u[3];
    for (std::uint32_t b = 0;; ++b) {
      Point q;
      int g;
      const std::size_t j = cube.cast(p, f, u1, u2, q, g);
      hits[j] += 1;
      if (b == 0) first[j] += 1;
      if (b == kM || !(u[2 * b + 4] < kRho)) break;
      u1 = std::min(u[2 * b + 4] / kRho, std::nextafter(1.0, 0.0));
      u2 = u[2 * b + 5];
      p = q;
      f = g;
    }
  }
  return {rms(hits, n, E, false), rms(first, n, E, true)};
}

Result element_walks(const Cube& cube, const std::string& kind, std::uint64_t n, const std::string& layout) {
  const std::size_t E = cube.elements();
  const bool discrete = layout == "element-discrete", sorted = layout == "element-sorted";
  std::vector<Sequence> seqs;
  const bool randomised = qmcrad::qmc::sequence_info(qmcrad::qmc::parse_sequence(kind)).randomised;
  for (std::size_t e = 0; e < E; ++e) seqs.emplace_back(options(kind, 6, randomised ? e + 1 : 0, 4 * n));
  std::vector<std::uint64_t> next(E, 0);  // each element's next point
  std::vector<double> hits(E, 0), first(E, 0);
  struct Walker {
    Point p;
    int face;
    std::size_t element;
    std::uint64_t key, path;
  };
  std::vector<Walker> now, after;
  std::array<double, 6> u{};
  for (std::size_t e = 0; e < E; ++e) {  // births: element e's share of n, systematically
    const std::uint64_t count = n * (e + 1) / E - n * e / E;
    for (std::uint64_t k = 0; k < count; ++k) {
      seqs[e].point(next[e]++, u);
      int f, g;
      const Point p = cube.point_on(e, u[0], u[1], f);
      Point q;
      const std::size_t j = cube.cast(p, f, u[2], u[3], q, g);
      hits[j] += 1;
      first[j] += 1;
      after.push_back({q, g, j, Cube::hilbert(q, g), after.size()});
    }
  }
  std::vector<std::array<double, 6>> points;
  for (std::uint32_t b = 1; b <= kM && !after.empty(); ++b) {
    now.swap(after);
    after.clear();
    std::stable_sort(now.begin(), now.end(), [&](const Walker& x, const Walker& y) {
      if (x.element != y.element) return x.element < y.element;
      return sorted && x.key != y.key ? x.key < y.key : x.path < y.path;
    });
    for (std::size_t lo = 0; lo < now.size();) {
      std::size_t hi = lo;
      const std::size_t e = now[lo].element;
      while (hi < now.size() && now[hi].element == e) ++hi;
      points.resize(hi - lo);
      for (auto& x : points) seqs[e].point(next[e]++, x);
      if (sorted) std::stable_sort(points.begin(), points.end(), [](const auto& x, const auto& y) { return x[5] < y[5]; });
      for (std::size_t k = lo; k < hi; ++k) {
        const auto& x = points[k - lo];
        if (!(x[4] < kRho)) continue;
        Walker w = now[k];
        if (discrete) w.p = cube.point_on(e, x[0], x[1], w.face);
        Point q;
        int g;
        const std::size_t j = cube.cast(w.p, w.face, x[2], x[3], q, g);
        hits[j] += 1;
        after.push_back({q, g, j, Cube::hilbert(q, g), w.path});
      }
      lo = hi;
    }
  }
  return {rms(hits, n, E, false), rms(first, n, E, true)};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The 4 x 4 furnace cube's error for each layout of the quasi-random numbers (analytic caster)"};
  std::uint64_t paths = 1000000;
  int cells = 4;
  std::vector<std::string> sequences{"sobol", "halton", "sobol-owen", "random"};
  std::vector<std::string> layouts{"path", "element", "element-discrete", "element-sorted"};
  app.add_option("--paths", paths, "Paths")->capture_default_str()->check(CLI::Range(std::uint64_t{192}, std::uint64_t{1} << 26));
  app.add_option("--cells", cells, "Squares per face side (4: the 4 x 4 cube)")->capture_default_str()->check(CLI::Range(1, 64));
  app.add_option("--sequences", sequences, "Sequences")->delimiter(',');
  app.add_option("--layouts", layouts, "path, element, element-discrete, element-sorted")->delimiter(',');
  CLI11_PARSE(app, argc, argv);
  for (const auto& l : layouts)
    if (l != "path" && l != "element" && l != "element-discrete" && l != "element-sorted") {
      std::fprintf(stderr, "qmcrad-bench-local-walks: error: unknown layout '%s'\n", l.c_str());
      return 3;
    }
  try {
    std::printf("| elements | layout | sequence | RMS error of L | its first hits' |\n|---|---|---|---:|---:|\n");
    for (const bool quads : {true, false}) {
      const Cube cube{quads, cells};
      for (const auto& l : layouts)
        for (const auto& s : sequences) {
          const Result r = l == "path" ? path_walks(cube, s, paths) : element_walks(cube, s, paths, l);
          std::printf("| %zu %s | %s | %s | %.3e | %.3e |\n", cube.elements(), quads ? "squares" : "triangles", l.c_str(),
                      s.c_str(), r.error, r.first);
          std::fflush(stdout);
        }
    }
  } catch (const qmcrad::qmc::QmcError& e) {
    std::fprintf(stderr, "qmcrad-bench-local-walks: error: %s\n", e.what());
    return 3;
  }
  return 0;
}
