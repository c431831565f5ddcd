// The solution file (solution_file.hpp): little-endian records after a magic and a version,
// an FNV-1a checksum of everything before it at the end, written atomically.

#include "qmcrad/solver/solution_file.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "qmcrad/scene/files.hpp"

namespace qmcrad::solver {

namespace {

constexpr char kMagic[8] = {'Q', 'M', 'C', 'R', 'A', 'D', 'S', 'L'};
constexpr std::uint32_t kVersion = 3;          // 2: the replicate count; 3: areas and mirror flags
constexpr std::uint32_t kVersionElements = 4;  // 3 plus the element table of an element mesh
// Record sizes in bytes: a tally (three 128-bit integers), an element of the element table
// (triangle u32, level u8, path u64), a value (emitted, reflected and reflected_back as
// three doubles each, the area, the mirror flag).
constexpr std::uint64_t kTallyBytes = 3 * 16;
constexpr std::uint64_t kElementBytes = 4 + 1 + 8;
constexpr std::uint64_t kValueBytes = 3 * 24 + 8 + 1;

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

void put_tally(Writer& w, const std::array<Tally, 3>& t) {
  for (const Tally v : t) {
    w.put(v.low());
    w.put(v.high());
  }
}

std::array<Tally, 3> get_tally(Reader& r) {
  std::array<Tally, 3> t{};
  for (Tally& v : t) {
    const auto lo = r.get<std::uint64_t>(), hi = r.get<std::uint64_t>();
    v = Tally::from_words(lo, hi);
  }
  return t;
}

}  // namespace

void write_solution(const Solution& s, const std::string& path) {
  // Atomic: a crash leaves the old file or none, never half of the new one.
  try {
    scene::AtomicFile out(path);
    Writer w(out);
    w.put_bytes(kMagic, 8);
    w.put(s.per_triangle() ? kVersion : kVersionElements);
    // Flags (0 before the element layout): bit 0 the element layout, bit 1 a sky basis,
    // bits 8-15 the clusters' min_hits (0: none; files before clusters have none).
    w.put(std::uint32_t{(s.settings.layout == Layout::Element ? 1u : 0u) | (s.basis ? 2u : 0u) |
                        std::uint32_t{s.settings.cluster_hits} << 8});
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
      w.put(static_cast<std::uint64_t>(s.elements->size()));
      for (const Element& e : *s.elements) {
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
    // With clusters (flags bits 8-15), each piece's cluster (its first piece's index).
    if (s.settings.cluster_hits > 0)
      for (std::size_t t = 0; t < s.emitted.size(); ++t)
        w.put(static_cast<std::uint32_t>(s.cluster.size() == s.emitted.size() ? s.cluster[t] : t));
    if (s.basis) {  // the patches' MF, their frame (up, north), the suns and their grid, the basis's tallies
      w.put(static_cast<std::uint32_t>(s.basis->patches.mf()));
      w.put(static_cast<std::uint64_t>(s.basis->suns.size()));
      w.put(s.basis->sun_illuminance);
      std::vector<scene::Vec3> vectors = {s.basis->site.up, s.basis->site.north};
      vectors.insert(vectors.end(), s.basis->suns.begin(), s.basis->suns.end());
      for (const scene::Vec3& v : vectors) {
        w.put(v.x);
        w.put(v.y);
        w.put(v.z);
      }
      // The suns' grid: rows, columns (0 x 0 without one), latitude, each node's sun.
      w.put(static_cast<std::uint32_t>(s.basis->sun_grid.asked_rows()));
      w.put(static_cast<std::uint32_t>(s.basis->sun_grid.columns()));
      w.put(s.basis->sun_grid.latitude());
      for (const std::int32_t n : s.basis->sun_nodes) w.put(n);
      w.put(static_cast<std::uint64_t>(s.tallies.basis.size()));
      for (const auto& t : s.tallies.basis) put_tally(w, t);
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

namespace {

// A sky basis's trailer (after the values): MF, the suns' count, up, north, the suns, their
// grid (rows, columns, latitude, each node's sun or -1), the tallies' count, the tallies.
void read_basis(Reader& r, Solution& s, const std::string& path) {
  const auto mf = r.get<std::uint32_t>();
  const auto suns = r.get<std::uint64_t>();
  const auto sun_lx = r.get<double>();
  if (mf < 1 || mf > 16) throw SolutionError(path + ": a sky basis of MF " + std::to_string(mf) + " (1 to 16)");
  if (suns > r.left() / 24) throw SolutionError(path + ": inconsistent sizes in the solution file (its sky basis)");
  std::vector<scene::Vec3> v(2 + suns);
  for (scene::Vec3& x : v) {
    x.x = r.get<double>();
    x.y = r.get<double>();
    x.z = r.get<double>();
  }
  const auto rows = r.get<std::uint32_t>(), columns = r.get<std::uint32_t>();
  const auto latitude = r.get<double>();
  const auto bad = [&] { return SolutionError(path + ": inconsistent sizes in the solution file (its sky basis)"); };
  if (static_cast<std::uint64_t>(rows) * columns > r.left() / 4) throw bad();
  if ((rows == 0) != (columns == 0) || (suns > 0 && rows == 0)) throw bad();  // suns lie on a grid
  SkyBasis b;
  if (rows != 0) {
    try {
      b.sun_grid = scene::SunPathGrid(static_cast<int>(rows), static_cast<int>(columns), latitude);
    } catch (const std::invalid_argument& e) {
      throw SolutionError(path + ": its sky basis has " + e.what());
    }
    b.sun_nodes.resize(b.sun_grid.size());
    for (std::int32_t& n : b.sun_nodes) {
      n = r.get<std::int32_t>();
      if (n < -1 || n >= static_cast<std::int64_t>(suns)) throw bad();
    }
  }
  const auto count = r.get<std::uint64_t>();
  b.patches = scene::SkyPatches(static_cast<int>(mf));
  b.site.up = v[0];
  b.site.north = v[1];
  b.suns.assign(v.begin() + 2, v.end());
  b.sun_illuminance = sun_lx;
  if (!(sun_lx > 0)) throw SolutionError(path + ": a sky basis's suns of " + std::to_string(sun_lx) + " lx");
  if (count != b.size() * s.tallies.incoming.size() || count * kTallyBytes != r.left())
    throw SolutionError(path + ": inconsistent sizes in the solution file (its sky basis)");
  s.tallies.basis.resize(count);
  for (auto& t : s.tallies.basis) t = get_tally(r);
  s.basis = std::move(b);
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
  if (flags & ~std::uint32_t{0xFF03})
    throw SolutionError(path + ": unknown flags " + std::to_string(flags) +
                        " (this build knows bit 0, the element layout, bit 1, a sky basis, and bits 8-15, the clusters)");
  Solution s;
  s.settings.layout = flags & 1 ? Layout::Element : Layout::Path;
  s.settings.cluster_hits = static_cast<std::uint8_t>(flags >> 8);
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
    if (values > r.left() / (kElementBytes + kValueBytes))
      throw SolutionError(path + ": inconsistent sizes in the solution file");
    s.elements.emplace(values);
    for (Element& e : *s.elements) {
      e.triangle = r.get<std::uint32_t>();
      e.level = r.get<std::uint8_t>();
      e.path = r.get<std::uint64_t>();
    }
    check_elements(*s.elements, triangles, path);
  }
  // Sizes are checked against what is left before anything is allocated (a basis's
  // trailer: its MF, frame and count, then its tallies).
  constexpr std::uint64_t kBasisHead = 4 + 8 + 8 + 6 * 8 + 8;  // (and 24 bytes a sun)
  const std::uint64_t trailer = flags & 2 ? kBasisHead : 0;
  const std::uint64_t value_bytes = kValueBytes + (s.settings.cluster_hits ? 4 : 0);  // with a piece's cluster
  if (surfaces > r.left() / kTallyBytes || values > r.left() / value_bytes ||
      surfaces * kTallyBytes + values * value_bytes + trailer > r.left() ||
      (!(flags & 2) && surfaces * kTallyBytes + values * value_bytes != r.left()))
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
  if (s.settings.cluster_hits) {
    s.cluster.resize(values);
    for (std::uint32_t& c : s.cluster) c = r.get<std::uint32_t>();
    // A cluster is named by its first piece, which is its own.
    for (std::size_t t = 0; t < values; ++t)
      if (s.cluster[t] > t || s.cluster[s.cluster[t]] != s.cluster[t])
        throw SolutionError(path + ": piece " + std::to_string(t) + "'s cluster " + std::to_string(s.cluster[t]) +
                            " is not a cluster's first piece");
  }
  if (flags & 2) read_basis(r, s, path);
  return s;
}

}  // namespace qmcrad::solver
