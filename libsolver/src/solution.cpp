#include "qmcrad/solver/solution.hpp"

#include <nlohmann/json.hpp>

#include "qmcrad/solver/photometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <unordered_map>
#include <sstream>
#include <stdexcept>

#include "qmcrad/scene/export.hpp"
#include "qmcrad/scene/files.hpp"
#include "qmcrad/solver/surfaces.hpp"

namespace qmcrad::solver {

namespace {

constexpr char kMagic[8] = {'Q', 'M', 'C', 'R', 'A', 'D', 'S', 'L'};
constexpr std::uint32_t kVersion = 3;  // 2: the replicate count; 3: areas and mirror flags
constexpr std::uint32_t kVersionElements = 4;  // 3 plus the element table of an element mesh
constexpr double kPi = 3.14159265358979323846;

std::uint64_t fnv1a(const std::string& bytes, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t k = 0; k < n; ++k) h = (h ^ static_cast<unsigned char>(bytes[k])) * 0x100000001b3ULL;
  return h;
}

// Little-endian fields (the machines this runs on are little-endian; memcpy keeps it exact).
// Streams to a file in 1 MB pieces, keeping the FNV-1a hash of everything written, so a
// large scene's solution is never held twice in memory.
class Writer {
 public:
  explicit Writer(scene::AtomicFile& sink) : sink_(sink) {}
  template <class T>
  void put(const T& v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out_.append(b, sizeof(T));
    if (out_.size() >= kPiece) drain();
  }
  void put_bytes(const char* p, std::size_t n) {
    out_.append(p, n);
    if (out_.size() >= kPiece) drain();
  }
  void put_string(const std::string& s) {
    put(static_cast<std::uint32_t>(s.size()));
    put_bytes(s.data(), s.size());
  }
  void put_color(const scene::Color& c) {
    put(c.r);
    put(c.g);
    put(c.b);
  }
  /// Writes what is pending; returns the hash of every byte written so far.
  std::uint64_t drain() {
    for (const char c : out_) hash_ = (hash_ ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
    sink_.write(out_);
    out_.clear();
    return hash_;
  }

 private:
  static constexpr std::size_t kPiece = std::size_t{1} << 20;
  scene::AtomicFile& sink_;
  std::string out_;
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;  // FNV-1a's offset basis, as fnv1a()
};

class Reader {
 public:
  Reader(const std::string& b, std::size_t end, std::string path) : b_(b), end_(end), path_(std::move(path)) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, b_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::string get_string() {
    const auto n = get<std::uint32_t>();
    need(n);
    std::string s = b_.substr(at_, n);
    at_ += n;
    return s;
  }
  scene::Color get_color() {
    const double r = get<double>(), g = get<double>(), b = get<double>();
    return {r, g, b};
  }
  void need(std::size_t n) const {
    if (n > end_ - at_) throw SolutionError(path_ + ": truncated solution file");
  }
  std::size_t left() const { return end_ - at_; }

 private:
  const std::string& b_;
  std::size_t end_, at_ = 0;
  std::string path_;
};

void put_tally(Writer& w, const std::array<u128, 3>& t) {
  for (const u128 v : t) {
    w.put(static_cast<std::uint64_t>(v));
    w.put(static_cast<std::uint64_t>(v >> 64));
  }
}

std::array<u128, 3> get_tally(Reader& r) {
  std::array<u128, 3> t{};
  for (u128& v : t) {
    const auto lo = r.get<std::uint64_t>(), hi = r.get<std::uint64_t>();
    v = (static_cast<u128>(hi) << 64) | lo;
  }
  return t;
}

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
  const double k = 1.0 / (kPi * area);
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
  radiance_of_pieces(*this, scene, SurfaceMap(scene), [](std::uint32_t t) { return t; },
                     [&](std::uint32_t t) { return scene.area[t]; });
}

void Solution::compute_radiance(const scene::Scene& scene, const ElementMesh& mesh) {
  elements = mesh.elements();
  radiance_of_pieces(*this, scene, SurfaceMap(scene, mesh), [&](std::uint32_t i) { return elements[i].triangle; },
                     [&](std::uint32_t i) { return scene.area[elements[i].triangle] * area_fraction(elements[i]); });
}

void write_solution(const Solution& s, const std::string& path) {
  // Atomic: a crash leaves the old file or none, never half of the new one.
  try {
    scene::AtomicFile out(path);
    Writer w(out);
    w.put_bytes(kMagic, 8);
    w.put(s.per_triangle() ? kVersion : kVersionElements);
    w.put(std::uint32_t{s.settings.layout == Layout::Element ? 1u : 0u});  // flags (0 before the element layout)
    w.put(s.fingerprint);
    w.put_string(s.settings.sequence);
    w.put(s.settings.seed);
    w.put(s.settings.bounces);
    w.put(static_cast<std::uint32_t>(s.settings.termination));
    w.put(s.settings.replicates);
    w.put(static_cast<std::uint8_t>(s.settings.analytic));
    w.put_color(s.settings.analytic_reflectance);
    w.put_color(s.settings.analytic_emission);
    w.put_color(s.total_power);
    w.put(s.seconds);
    w.put(s.tallies.paths);
    w.put(s.tallies.rays);
    w.put(s.tallies.back_face_hits);
    for (const auto* t : {&s.tallies.emitted, &s.tallies.absorbed, &s.tallies.escaped, &s.tallies.truncated}) put_tally(w, *t);
    w.put(static_cast<std::uint64_t>(s.triangle_count()));
    w.put(static_cast<std::uint64_t>(s.tallies.incoming.size()));
    if (!s.per_triangle()) {
      w.put(static_cast<std::uint64_t>(s.elements.size()));
      for (const Element& e : s.elements) {
        w.put(e.triangle);
        w.put(e.level);
        w.put(e.path);
      }
    }
    for (const auto& t : s.tallies.incoming) put_tally(w, t);
    for (std::size_t t = 0; t < s.emitted.size(); ++t) {
      w.put_color(s.emitted[t]);
      w.put_color(s.reflected[t]);
      w.put_color(s.reflected_back[t]);
      w.put(t < s.area.size() ? s.area[t] : 0.0);
      w.put(static_cast<std::uint8_t>(t < s.mirror.size() ? s.mirror[t] : 0));
    }
    const std::uint64_t checksum = w.drain();
    char b[sizeof checksum];
    std::memcpy(b, &checksum, sizeof checksum);
    out.write(std::string_view(b, sizeof b));
    out.commit();
  } catch (const scene::WriteError& e) {
    throw SolutionError(std::string(e.what()) + " (the solution file)");
  }
}

namespace {

// An element table must partition every triangle (elements.hpp says how it is checked).
void check_elements(const std::vector<Element>& elements, std::uint64_t triangles, const std::string& path) {
  if (const std::string why = partition_error(elements, triangles); !why.empty())
    throw SolutionError(path + ": " + why + ": a damaged element table");
}

}  // namespace

Solution read_solution(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SolutionError(path + ": cannot open the solution file");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string b = std::move(ss).str();
  if (b.size() < 8 + 8 || std::memcmp(b.data(), kMagic, 8) != 0) throw SolutionError(path + ": not a qmcrad solution file");
  std::uint64_t stored = 0;
  std::memcpy(&stored, b.data() + b.size() - 8, 8);
  Reader r(b, b.size() - 8, path);
  r.get<std::uint64_t>();  // magic
  const auto version = r.get<std::uint32_t>();
  if (version != kVersion && version != kVersionElements)
    throw SolutionError(path + ": solution file version " + std::to_string(version) + ", this build reads " +
                        std::to_string(kVersion) + " and " + std::to_string(kVersionElements));
  if (fnv1a(b, b.size() - 8) != stored) throw SolutionError(path + ": checksum mismatch: the solution file is corrupt");
  const auto flags = r.get<std::uint32_t>();
  if (flags > 1) throw SolutionError(path + ": unknown flags " + std::to_string(flags) + " (this build knows bit 0, the element layout)");
  Solution s;
  s.settings.layout = flags & 1 ? Layout::Element : Layout::Path;
  s.fingerprint = r.get<std::uint64_t>();
  s.settings.sequence = r.get_string();
  s.settings.seed = r.get<std::uint64_t>();
  s.settings.bounces = r.get<std::uint32_t>();
  s.settings.termination = static_cast<Termination>(r.get<std::uint32_t>());
  s.settings.replicates = r.get<std::uint32_t>();
  s.settings.analytic = r.get<std::uint8_t>() != 0;
  s.settings.analytic_reflectance = r.get_color();
  s.settings.analytic_emission = r.get_color();
  s.total_power = r.get_color();
  s.seconds = r.get<double>();
  s.tallies.paths = r.get<std::uint64_t>();
  s.tallies.rays = r.get<std::uint64_t>();
  s.tallies.back_face_hits = r.get<std::uint64_t>();
  for (auto* t : {&s.tallies.emitted, &s.tallies.absorbed, &s.tallies.escaped, &s.tallies.truncated}) *t = get_tally(r);
  const auto triangles = r.get<std::uint64_t>(), surfaces = r.get<std::uint64_t>();
  std::uint64_t values = triangles;  // one per element
  if (version == kVersionElements) {
    values = r.get<std::uint64_t>();
    if (values > r.left() / (13 + 81)) throw SolutionError(path + ": inconsistent sizes in the solution file");
    s.elements.resize(values);
    for (Element& e : s.elements) {
      e.triangle = r.get<std::uint32_t>();
      e.level = r.get<std::uint8_t>();
      e.path = r.get<std::uint64_t>();
    }
    check_elements(s.elements, triangles, path);
  }
  // Sizes are checked against what is left before anything is allocated.
  if (surfaces > r.left() / 48 || values > r.left() / 81 || surfaces * 48 + values * 81 != r.left())
    throw SolutionError(path + ": inconsistent sizes in the solution file");
  s.tallies.incoming.resize(surfaces);
  for (auto& t : s.tallies.incoming) t = get_tally(r);
  s.emitted.resize(values);
  s.reflected.resize(values);
  s.reflected_back.resize(values);
  s.area.resize(values);
  s.mirror.resize(values);
  for (std::size_t t = 0; t < values; ++t) {
    s.emitted[t] = r.get_color();
    s.reflected[t] = r.get_color();
    s.reflected_back[t] = r.get_color();
    s.area[t] = r.get<double>();
    s.mirror[t] = r.get<std::uint8_t>();
  }
  return s;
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
  return s.per_triangle() ? ElementMesh::whole(s.emitted.size()).elements() : s.elements;
}

std::string solution_csv(const Solution& s, const scene::Scene& scene) {
  char buf[800];
  // Illuminance of the front side (photometry.hpp); a mirror's is not tallied: empty.
  const std::vector<scene::Color> E = irradiance(s);
  auto lux = [&](std::size_t i) {
    if (s.mirror[i]) return std::string();
    char v[32];
    std::snprintf(v, sizeof v, "%.9g", illuminance_lux(E[i]));
    return std::string(v);
  };
  if (s.per_triangle()) {
    std::string out = "triangle,area,emitted_r,emitted_g,emitted_b,reflected_r,reflected_g,reflected_b,illuminance_lux\n";
    for (std::size_t t = 0; t < s.emitted.size(); ++t) {
      std::snprintf(buf, sizeof buf, "%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%s\n", t, scene.area[t], s.emitted[t].r,
                    s.emitted[t].g, s.emitted[t].b, s.reflected[t].r, s.reflected[t].g, s.reflected[t].b, lux(t).c_str());
      out += buf;
    }
    return out;
  }
  // Per element: its triangle, level and corners in the triangle's barycentric coordinates
  // (the weights of vertices 1 and 2; vertex 0's is 1 minus both), and both sides.
  std::string out =
      "element,triangle,level,area,corner0_w1,corner0_w2,corner1_w1,corner1_w2,corner2_w1,corner2_w2,"
      "emitted_r,emitted_g,emitted_b,reflected_r,reflected_g,reflected_b,reflected_back_r,reflected_back_g,reflected_back_b,"
      "illuminance_lux\n";
  for (std::size_t i = 0; i < s.elements.size(); ++i) {
    const Element& e = s.elements[i];
    const auto c = element_corners(e);
    std::snprintf(buf, sizeof buf,
                  "%zu,%u,%u,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%s\n", i,
                  e.triangle, unsigned{e.level}, s.area[i], c[0][1], c[0][2], c[1][1], c[1][2], c[2][1], c[2][2], s.emitted[i].r,
                  s.emitted[i].g, s.emitted[i].b, s.reflected[i].r, s.reflected[i].g, s.reflected[i].b, s.reflected_back[i].r,
                  s.reflected_back[i].g, s.reflected_back[i].b, lux(i).c_str());
    out += buf;
  }
  return out;
}

namespace {

// Display colours: radiance over the brightest face's, through a 2.2 gamma.
std::array<int, 3> display(const scene::Color& L, double peak) {
  auto d = [peak](double v) { return peak > 0 ? static_cast<int>(std::lround(255 * std::pow(std::clamp(v / peak, 0.0, 1.0), 1 / 2.2))) : 0; };
  return {d(L.r), d(L.g), d(L.b)};
}

}  // namespace

std::string solution_ply(const Solution& s, const scene::Scene& scene) {
  double peak = 0;
  for (std::size_t t = 0; t < s.emitted.size(); ++t) peak = std::max(peak, (s.emitted[t] + s.reflected[t]).max());
  // The element mesh (a per-triangle solution's is the scene's triangles): per face its
  // radiance; per vertex the smooth (linear) reconstruction, with display colours, which
  // are what Blender and MeshLab show of a PLY.
  const SmoothRadiance smooth = smooth_radiance(s, scene);
  scene::FaceValues f;
  f.comment = s.per_triangle() ? "qmcrad solution: radiance per face (emitted + reflected), and per vertex the area-weighted mean "
                                 "of the faces that share it (same material and plane)"
                               : "qmcrad solution on its element mesh: radiance per element (emitted + reflected), and per vertex the "
                                 "area-weighted mean of the elements that share it (same material and plane)";
  f.name = "radiance";
  for (std::size_t i = 0; i < s.emitted.size(); ++i) {
    const scene::Color L = s.emitted[i] + s.reflected[i];
    f.values.push_back(L);
    f.colors.push_back(display(L, peak));
  }
  std::vector<std::array<int, 3>> vertex_colors;
  vertex_colors.reserve(smooth.values.size());
  for (const scene::Color& L : smooth.values) vertex_colors.push_back(display(L, peak));
  return scene::ply_text(smooth.positions, smooth.corners, f, "vertex_radiance", smooth.values, vertex_colors);
}

scene::GltfExport solution_gltf(const Solution& s, const scene::Scene& scene) {
  const std::vector<scene::Color> E = irradiance(s);
  const SmoothRadiance smooth = smooth_radiance(s, scene, true, &E);
  const std::vector<Element> elements = elements_of(s);
  scene::GltfExport e;
  e.name = "qmcrad solution";
  e.generator = "qmcrad-preprocess";
  e.unlit = true;
  e.positions = smooth.positions;
  // COLOR_0 must lie in [0, 1]: the radiance over the brightest non-emitting element's, so
  // that every reflecting surface keeps its value and only emitters (and anything
  // brighter than every reflector) clip at 1. _RADIANCE holds the radiance itself.
  double scale = 0;
  for (std::size_t i = 0; i < s.emitted.size(); ++i)
    if (s.emitted[i].max() == 0) scale = std::max(scale, s.reflected[i].max());
  if (!(scale > 0)) scale = 1;
  std::size_t clipped = 0;
  for (const scene::Color& L : smooth.values) {
    const scene::Color c = (1 / scale) * L;
    if (c.max() > 1) ++clipped;
    e.vertex_colors.push_back({std::min(c.r, 1.0), std::min(c.g, 1.0), std::min(c.b, 1.0)});
  }
  e.vertex_attributes.emplace_back("_RADIANCE", smooth.values);
  e.vertex_attributes.emplace_back("_IRRADIANCE", smooth.irradiance);
  e.cameras = scene.cameras;
  // One-sided elements, then two-sided ones: the order the writer's primitives take.
  std::vector<std::size_t> order;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < elements.size(); ++i) {
      const std::uint32_t t = elements[i].triangle;
      const bool two = !scene.two_sided.empty() && scene.two_sided[t];
      if (two == (pass == 1)) order.push_back(i);
    }
  scene::GltfExport::TriangleArray element{"element", 1, true, {}}, triangle{"triangle", 1, true, {}}, area{"area", 1, false, {}},
      radiance{"radiance", 3, false, {}}, irr{"irradiance", 3, false, {}}, lux{"illuminance_lux", 1, false, {}},
      mirror{"mirror", 1, true, {}};
  for (std::size_t i : order) {
    const std::uint32_t t = elements[i].triangle;
    e.triangles.push_back(smooth.corners[i]);
    e.triangle_two_sided.push_back(!scene.two_sided.empty() && scene.two_sided[t] ? 1 : 0);
    element.values.push_back(static_cast<double>(i));
    triangle.values.push_back(t);
    area.values.push_back(s.area[i]);
    const scene::Color L = s.emitted[i] + s.reflected[i];
    radiance.values.insert(radiance.values.end(), {L.r, L.g, L.b});
    irr.values.insert(irr.values.end(), {E[i].r, E[i].g, E[i].b});
    lux.values.push_back(illuminance_lux(E[i]));
    mirror.values.push_back(scene.material_of(t).mirror ? 1 : 0);
  }
  e.triangle_arrays = {element, triangle, area, radiance, irr, lux, mirror};
  char fingerprint[20];
  std::snprintf(fingerprint, sizeof fingerprint, "%016llx", static_cast<unsigned long long>(s.fingerprint));
  nlohmann::json q = {{"format", 1},
                      {"quantity", "radiance (emitted + reflected, front side), linear RGB, the scene's unit (W/(sr m^2))"},
                      {"color_0", "min(1, radiance / color_scale) per vertex (the smooth reconstruction); _RADIANCE: the radiance"},
                      {"color_scale", scale},
                      {"color_0_clipped_vertices", clipped},
                      {"paths", s.tallies.paths},
                      {"sequence", s.settings.sequence},
                      {"walk", termination_name(s.settings.termination)},
                      {"scene_fingerprint", fingerprint},
                      {"photometry", "Y = 0.2126 R + 0.7152 G + 0.0722 B (Rec.709, D65), 179 lm/W"},
                      {"arrays_order", "per glTF triangle: the primitives in order, each one's triangles in order"}};
  e.extras = nlohmann::json{{"qmcrad", q}}.dump();
  return e;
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
                                            std::llround(n.x * 1e6), std::llround(n.y * 1e6), std::llround(n.z * 1e6)};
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
      per_triangle() ? std::nullopt : std::optional<ElementMesh>(ElementMesh(elements, triangle_count()));
  const SurfaceMap map = mesh ? SurfaceMap(scene, *mesh) : SurfaceMap(scene);
  auto empty = [&](std::size_t surface) {
    if (surface >= tallies.incoming.size()) return true;
    const auto& in = tallies.incoming[surface];
    return in[0] == 0 && in[1] == 0 && in[2] == 0;
  };
  std::size_t n = 0;
  for (std::uint32_t i = 0; i < map.pieces(); ++i)
    if (!scene.material_of(mesh ? elements[i].triangle : i).mirror && empty(i) && empty(map.back(i))) ++n;
  return n;
}

SolutionErrors solution_errors(const Solution& s, const Solution* ref) {
  if (!ref && !s.settings.analytic)
    throw SolutionError("the solution is not an analytic one (qmcrad-preprocess --analytic): give a reference solution");
  if (ref && (ref->fingerprint != s.fingerprint || ref->triangle_count() != s.triangle_count()))
    throw SolutionError("the two solutions are of different scenes");
  const double exact[3] = {s.settings.analytic_emission.r / (1 - s.settings.analytic_reflectance.r),
                           s.settings.analytic_emission.g / (1 - s.settings.analytic_reflectance.g),
                           s.settings.analytic_emission.b / (1 - s.settings.analytic_reflectance.b)};
  SolutionErrors e;
  double sq = 0, sq_area = 0, total_area = 0;
  // One piece: value L of s against R over area a (of triangle t).
  auto piece = [&](const scene::Color& L, const scene::Color& R, double a, std::size_t t) {
    const scene::Color diff = L - R;
    const double d[3] = {diff.r, diff.g, diff.b};
    const double d2 = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / 3;
    sq += d2;
    sq_area += d2 * a;
    total_area += a;
    for (const double x : d)
      if (std::abs(x) > e.max_error) {
        e.max_error = std::abs(x);
        e.max_triangle = t;
      }
    ++e.triangles;
  };
  const std::vector<Element> mine = elements_of(s);
  auto mirror = [](const Solution& x, std::size_t i) { return i < x.mirror.size() && x.mirror[i]; };
  if (!ref) {
    for (std::size_t i = 0; i < mine.size(); ++i)
      if (!mirror(s, i)) piece(s.emitted[i] + s.reflected[i], {exact[0], exact[1], exact[2]}, i < s.area.size() ? s.area[i] : 0, mine[i].triangle);
  } else {
    // On the common refinement: quadtree cells either nest or are disjoint, so walking
    // both element lists in order, each overlap is the smaller of the two cells.
    const std::vector<Element> theirs = elements_of(*ref);
    auto span = [](const Element& x) { return std::uint64_t{1} << (2u * (kMaxElementLevel - unsigned{x.level})); };
    std::size_t i = 0, j = 0;
    while (i < mine.size() && j < theirs.size()) {
      const Element &a = mine[i], &b = theirs[j];
      const bool a_finer = a.level >= b.level;
      const double area = (a_finer ? s.area[i] : ref->area[j]);
      if (!mirror(s, i)) piece(s.emitted[i] + s.reflected[i], ref->emitted[j] + ref->reflected[j], area, a.triangle);
      // Advance whichever ends first (both when they end together).
      const std::uint64_t end_a = (a.path << (2u * (kMaxElementLevel - unsigned{a.level}))) + span(a);
      const std::uint64_t end_b = (b.path << (2u * (kMaxElementLevel - unsigned{b.level}))) + span(b);
      if (end_a <= end_b) ++i;
      if (end_b <= end_a) ++j;
    }
  }
  if (e.triangles == 0) return e;
  const double k = static_cast<double>(e.triangles);
  e.delta_sigma = sq / k;
  e.delta_sigma_w = total_area > 0 ? sq_area / (k * total_area) : 0;
  e.rmse_area = total_area > 0 ? std::sqrt(sq_area / total_area) : 0;
  return e;
}

void make_analytic(scene::Scene& scene, const scene::Color& rho, const scene::Color& emission) {
  for (scene::Material& m : scene.materials) {
    if (m.mirror) {
      m.reflectance = {1, 1, 1};
      m.emission = {};
    } else {
      m.reflectance = rho;
      m.emission = emission;
    }
  }
  scene.finalize();
}

}  // namespace qmcrad::solver
