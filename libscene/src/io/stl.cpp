// STL, read by hand, ascii and binary. A binary file is one whose size is exactly
// 84 + 50 n for the n its header gives (some begin with "solid" too); anything else must
// be ascii text. An ascii STL carries no count: every facet is read, however many solids.
// STL has no shared vertices: equal coordinates are made one vertex, so that edges are
// shared as the file means them (nothing is dropped, non-manifold edges included; check
// and clean report and repair them).

#include <array>
#include <bit>
#include <cstring>
#include <unordered_map>
#include <vector>

#include "qmcrad/scene/import.hpp"

#include "../text.hpp"
#include "mesh_builder.hpp"

namespace qmcrad::scene {

using detail::invalid;
using detail::unreadable;

namespace {

struct KeyHash {
  std::size_t operator()(const std::array<double, 3>& k) const {
    std::size_t h = 0;
    for (double v : k) h = h * 1000003u ^ std::hash<double>{}(v);
    return h;
  }
};

// Vertices by exact coordinates.
class Welder {
 public:
  explicit Welder(detail::MeshBuilder& b) : b_(b) {}
  std::int64_t index(const Vec3& p, const Location& where) {
    const std::array<double, 3> key{p.x, p.y, p.z};
    auto [it, inserted] = map_.try_emplace(key, static_cast<std::int64_t>(b_.vertex_count()));
    if (inserted) b_.add_vertex(p, where);
    return it->second;
  }

 private:
  detail::MeshBuilder& b_;
  std::unordered_map<std::array<double, 3>, std::int64_t, KeyHash> map_;
};

MeshData read_binary(const std::string& path, const std::string& content, std::uint32_t n, bool colors) {
  detail::MeshBuilder b(path, false);
  if (colors) b.warn({path, 0}, "STL carries no colours; the default material is used");
  b.reserve_vertices(std::uint64_t{n} / 2 + 3);
  Welder welder(b);
  std::vector<std::int64_t> tri(3);
  for (std::uint32_t f = 0; f < n; ++f) {
    const char* rec = content.data() + 84 + std::size_t{f} * 50;
    const Location where{path, 0};
    for (std::size_t k = 0; k < 3; ++k) {
      std::array<float, 3> v{};
      std::memcpy(v.data(), rec + 12 + 12 * k, 12);  // little-endian by the format, as this machine
      const Vec3 p{static_cast<double>(v[0]), static_cast<double>(v[1]), static_cast<double>(v[2])};
      if (!is_finite(p)) throw invalid(where, "triangle " + std::to_string(f) + " has a non-finite coordinate");
      tri[k] = welder.index(p, where);
    }
    b.add_polygon(tri, where);
  }
  return b.finish();
}

MeshData read_ascii(const std::string& path, const std::string& content, bool colors) {
  const std::string_view text = detail::require_text(content, path, "ascii STL");
  detail::MeshBuilder b(path, false);
  if (colors) b.warn({path, 0}, "STL carries no colours; the default material is used");
  Welder welder(b);
  std::vector<std::int64_t> loop;
  std::size_t loop_line = 0;
  bool in_loop = false;
  std::vector<std::string_view> tok;
  detail::for_each_line(text, [&](std::size_t number, std::string_view line) {
    detail::tokens(line, tok);
    if (tok.empty()) return;
    const Location where{path, number};
    const std::string key = detail::lower(tok[0]);
    if (key == "solid" || key == "endsolid") {
      // Names only; a missing endsolid loses nothing.
    } else if (key == "facet" || key == "endfacet") {
      // The normal is recomputed from the vertices' winding, as every reader does.
    } else if (key == "outer") {
      if (in_loop) throw invalid(where, "'outer loop' inside another loop");
      in_loop = true;
      loop.clear();
      loop_line = number;
    } else if (key == "vertex") {
      if (!in_loop) throw invalid(where, "vertex outside an 'outer loop'");
      if (tok.size() < 4) throw invalid(where, "vertex needs 3 coordinates, got " + std::to_string(tok.size() - 1));
      const Vec3 p{detail::parse_double(tok[1], where, "coordinate"), detail::parse_double(tok[2], where, "coordinate"),
                   detail::parse_double(tok[3], where, "coordinate")};
      loop.push_back(welder.index(p, where));
    } else if (key == "endloop") {
      if (!in_loop) throw invalid(where, "endloop without 'outer loop'");
      in_loop = false;
      b.add_polygon(loop, {path, loop_line});
    } else {
      throw invalid(where, "unknown ascii STL keyword '" + std::string(tok[0]) + "'");
    }
  });
  if (in_loop) throw unreadable({path, loop_line}, "truncated: the loop begun here has no endloop");
  return b.finish();
}

}  // namespace

MeshData read_stl(const std::string& path, bool colors) {
  const std::string content = detail::read_file(path);
  if (content.empty()) throw invalid({path, 0}, "empty file: no vertices and no faces");
  // An ascii STL begins with "solid", perhaps after blanks or a UTF-8 byte-order mark.
  std::size_t first = content.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  first = content.find_first_not_of(" \t\r\n", first);
  const bool solid = first != std::string::npos && content.compare(first, 5, "solid") == 0;
  if (content.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, content.data() + 80, 4);
    if (84 + std::uint64_t{n} * 50 == content.size()) return read_binary(path, content, n, colors);
    if (!solid || content.find('\0') != std::string::npos)
      throw unreadable({path, 0}, "binary STL header promises " + std::to_string(n) + " triangles (" +
                                      std::to_string(84 + std::uint64_t{n} * 50) + " bytes) but the file has " +
                                      std::to_string(content.size()) + " bytes");
  } else if (!solid) {
    throw unreadable({path, 0}, "too short for a binary STL and not an ascii one (no 'solid')");
  }
  return read_ascii(path, content, colors);
}

}  // namespace qmcrad::scene
