// OFF (Geomview's Object File Format), read by hand: [ST][C][N][4][n]OFF [BINARY], the
// counts on the keyword's line or after it, '#' comments anywhere (before the keyword
// too), blank lines and leading whitespace, per-vertex normals, colours and texture
// coordinates, homogeneous coordinates (4OFF), and a face's colour after its indices.

#include <bit>
#include <cstring>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "qmcrad/scene/import.hpp"

#include "../text.hpp"
#include "mesh_builder.hpp"

namespace qmcrad::scene {

using detail::invalid;
using detail::unreadable;

namespace {

constexpr std::uint64_t kMaxElements = std::uint64_t{1} << 31;

// The prefixes of the keyword, in the order a vertex line carries what they announce.
struct Layout {
  bool texture = false, color = false, normal = false, homogeneous = false, dimension = false, binary = false;
  std::size_t coordinates = 3;
};

std::optional<Layout> parse_keyword(std::string_view word) {
  if (word.size() < 3 || word.substr(word.size() - 3) != "OFF") return std::nullopt;
  Layout l;
  std::string_view prefix = word.substr(0, word.size() - 3);
  if (prefix.substr(0, 2) == "ST") l.texture = true, prefix.remove_prefix(2);
  if (!prefix.empty() && prefix[0] == 'C') l.color = true, prefix.remove_prefix(1);
  if (!prefix.empty() && prefix[0] == 'N') l.normal = true, prefix.remove_prefix(1);
  if (!prefix.empty() && prefix[0] == '4') l.homogeneous = true, prefix.remove_prefix(1);
  if (!prefix.empty() && prefix[0] == 'n') l.dimension = true, prefix.remove_prefix(1);
  if (!prefix.empty()) return std::nullopt;
  return l;
}

std::uint64_t parse_count(std::string_view token, const Location& where, std::string_view what) {
  const long long v = detail::parse_integer(token, where, what);
  if (v < 0) throw invalid(where, std::string(what) + " " + std::string(token) + " is negative");
  return static_cast<std::uint64_t>(v);
}

// A colour of 3 or 4 values: integers 0..255, or floats in [0, 1] when any has a point or
// an exponent. One value is a colour-map index: no colour.
std::optional<detail::Rgb8> parse_color(std::span<const std::string_view> tok, const Location& where) {
  if (tok.size() < 3) return std::nullopt;
  bool is_float = false;
  for (std::size_t c = 0; c < 3; ++c) is_float = is_float || tok[c].find_first_of(".eE") != std::string_view::npos;
  detail::Rgb8 rgb{};
  for (std::size_t c = 0; c < 3; ++c) rgb[c] = detail::color_channel(detail::parse_double(tok[c], where, "colour"), is_float);
  return rgb;
}

// The logical lines of an ascii OFF: comments removed, blank lines skipped. Their tokens
// view the file's text, or for a line joined by a trailing backslash (which for_each_line
// hands over in a buffer of its own, valid during the call only) a copy kept in joined.
struct Lines {
  std::vector<std::pair<std::size_t, std::vector<std::string_view>>> items;
  std::deque<std::string> joined;
  std::size_t next = 0;
  bool done() const { return next >= items.size(); }
};

// Binary OFF: big-endian 32-bit integers and floats after the "OFF BINARY" line.
struct BinaryReader {
  std::string_view data;
  std::size_t at = 0;
  const std::string& path;
  std::uint32_t word(const char* what) {
    if (at + 4 > data.size()) throw unreadable({path, 0}, std::string("truncated binary OFF: no room for ") + what);
    std::uint32_t v = 0;
    std::memcpy(&v, data.data() + at, 4);
    at += 4;
    if constexpr (std::endian::native == std::endian::little) v = __builtin_bswap32(v);
    return v;
  }
  std::int32_t integer(const char* what) { return static_cast<std::int32_t>(word(what)); }
  double real(const char* what) { return static_cast<double>(std::bit_cast<float>(word(what))); }
};

void check_counts(std::uint64_t nv, std::uint64_t nf, const Location& where) {
  if (nv > kMaxElements || nf > kMaxElements)
    throw invalid(where, "the header promises " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                             " faces; at most 2^31 of each are read");
}

MeshData read_binary(const std::string& path, std::string_view data, const Layout& l, bool colors, std::size_t line) {
  if (l.texture || l.color || l.normal || l.homogeneous || l.dimension)
    throw unreadable({path, line}, "binary OFF is read without prefixes (plain 'OFF BINARY') only");
  BinaryReader in{data, 0, path};
  const std::uint64_t nv = static_cast<std::uint32_t>(in.integer("the vertex count"));
  const std::uint64_t nf = static_cast<std::uint32_t>(in.integer("the face count"));
  (void)in.integer("the edge count");
  check_counts(nv, nf, {path, line});
  // 12 bytes a vertex and at least 8 a face (its count and its colour count).
  if (nv * 12 + nf * 8 > data.size() - in.at)
    throw unreadable({path, line}, "the header promises " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                                       " faces, more than the file holds: truncated or a bad header");
  detail::MeshBuilder b(path, colors);
  b.reserve_vertices(nv);
  for (std::uint64_t k = 0; k < nv; ++k) {
    const double x = in.real("a vertex"), y = in.real("a vertex"), z = in.real("a vertex");
    b.add_vertex({x, y, z}, {path, 0});
  }
  std::vector<std::int64_t> polygon;
  for (std::uint64_t f = 0; f < nf; ++f) {
    const std::int32_t n = in.integer("a face");
    if (n < 0 || static_cast<std::uint64_t>(n) * 4 > data.size() - in.at)
      throw unreadable({path, 0}, "face " + std::to_string(f) + " has " + std::to_string(n) + " vertices: truncated or damaged");
    polygon.clear();
    for (std::int32_t k = 0; k < n; ++k) polygon.push_back(in.integer("a face index"));
    const std::int32_t nc = in.integer("a face's colour count");
    if (nc < 0 || nc > 4)
      throw unreadable({path, 0}, "face " + std::to_string(f) + " has " + std::to_string(nc) + " colour values");
    std::array<double, 4> c{};
    for (std::int32_t k = 0; k < nc; ++k) c[static_cast<std::size_t>(k)] = in.real("a face colour");
    std::optional<detail::Rgb8> color;
    if (nc >= 3)
      color =
          detail::Rgb8{detail::color_channel(c[0], true), detail::color_channel(c[1], true), detail::color_channel(c[2], true)};
    b.add_polygon(polygon, {path, 0}, color);
  }
  return b.finish();
}

// The keyword line (text even in a binary OFF): the first with a token.
struct Keyword {
  Layout layout;
  std::vector<std::string_view> rest;  // the tokens after the keyword on its line
  std::size_t end = 0, line = 1;       // the offset past its line, its number
};

Keyword find_keyword(const std::string& content, const std::string& path) {
  std::size_t start = 0, number = 1;
  while (start < content.size()) {
    std::size_t end = content.find('\n', start);
    if (end == std::string::npos) end = content.size();
    const auto tok = detail::tokens(std::string_view(content.data() + start, end - start));
    if (!tok.empty()) {
      const auto layout = parse_keyword(tok[0]);
      if (!layout) throw unreadable({path, number}, "not an OFF file (no OFF keyword: '" + std::string(tok[0]) + "')");
      return {*layout, {tok.begin() + 1, tok.end()}, end + 1, number};
    }
    start = end + 1;
    ++number;
  }
  throw invalid({path, 0}, "no OFF keyword: only comments and blank lines");
}

// The counts: on the keyword's line or the lines after it (after the dimension of nOFF).
struct Counts {
  std::uint64_t vertices = 0, faces = 0;
  Location where;
};

Counts read_counts(const Keyword& k, Lines& lines, const std::string& path) {
  const std::size_t needed = 2 + (k.layout.dimension ? 1u : 0u);
  std::vector<std::string_view> header = k.rest;
  std::size_t header_line = k.line;
  while (header.size() < needed && !lines.done()) {
    header_line = lines.items[lines.next].first;
    for (auto t : lines.items[lines.next++].second) header.push_back(t);
  }
  const Location where{path, header_line};
  if (header.size() < needed) throw unreadable(where, "truncated OFF header: vertex and face counts missing");
  std::size_t h = 0;
  if (k.layout.dimension) {
    const std::uint64_t dim = parse_count(header[h++], where, "dimension");
    if (dim != 3) throw invalid(where, "an OFF of dimension " + std::to_string(dim) + "; only 3-D meshes are read");
  }
  Counts c{parse_count(header[h], where, "vertex count"), parse_count(header[h + 1], where, "face count"), where};
  check_counts(c.vertices, c.faces, where);
  const std::uint64_t available = lines.items.size() - lines.next;
  if (c.vertices + c.faces > available)
    throw unreadable(where, "the header promises " + std::to_string(c.vertices) + " vertices and " + std::to_string(c.faces) +
                                " faces, but only " + std::to_string(available) + " lines follow: truncated or a bad header");
  return c;
}

// A vertex line: x y z [w] [normal] [colour] [texture coordinates], as the layout says.
void read_vertices(const Layout& layout, std::uint64_t count, Lines& lines, const std::string& path, detail::MeshBuilder& b) {
  const std::size_t coords = layout.homogeneous ? 4u : 3u;
  const std::size_t color_at = coords + (layout.normal ? 3u : 0u);
  std::vector<double> v;
  for (std::uint64_t k = 0; k < count; ++k) {
    const auto& [number, tok] = lines.items[lines.next++];
    const Location at{path, number};
    v.clear();
    for (const auto t : tok) v.push_back(detail::parse_double(t, at, "OFF value"));
    if (v.size() < coords)
      throw invalid(at, "vertex " + std::to_string(k) + " needs " + std::to_string(coords) + " coordinates, got " +
                            std::to_string(v.size()));
    Vec3 p{v[0], v[1], v[2]};
    if (layout.homogeneous) {
      if (v[3] == 0) throw invalid(at, "vertex " + std::to_string(k) + " has w = 0 (a point at infinity)");
      p = (1 / v[3]) * p;
    }
    b.add_vertex(p, at);
    if (layout.color && tok.size() >= color_at + 3)
      if (const auto c = parse_color(std::span(tok).subspan(color_at), at)) b.set_vertex_color(*c);
  }
}

// A face line: n, n indices, then nothing, a colour-map index, or an RGB(A) colour.
void read_faces(std::uint64_t count, Lines& lines, const std::string& path, detail::MeshBuilder& b) {
  std::vector<std::int64_t> polygon;
  for (std::uint64_t f = 0; f < count; ++f) {
    const auto& [number, tok] = lines.items[lines.next++];
    const Location at{path, number};
    const std::uint64_t n = parse_count(tok[0], at, "face vertex count");
    if (tok.size() < n + 1)
      throw invalid(at, "face " + std::to_string(f) + " promises " + std::to_string(n) + " vertices but lists " +
                            std::to_string(tok.size() - 1));
    polygon.clear();
    for (std::size_t k = 1; k <= n; ++k) polygon.push_back(detail::parse_integer(tok[k], at, "vertex index"));
    const auto rest = std::span(tok).subspan(n + 1);
    for (const auto t : rest) (void)detail::parse_double(t, at, "face colour");
    b.add_polygon(polygon, at, parse_color(rest, at));
  }
}

}  // namespace

MeshData read_off(const std::string& path, bool colors) {
  const std::string content = detail::read_file(path);
  if (content.empty()) throw invalid({path, 0}, "empty file: no vertices and no faces");
  Keyword k = find_keyword(content, path);
  if (!k.rest.empty() && k.rest[0] == "BINARY") {
    k.layout.binary = true;
    return read_binary(path, std::string_view(content).substr(std::min(k.end, content.size())), k.layout, colors, k.line);
  }
  const std::string_view text = detail::require_text(content, path, "OFF");
  Lines lines;  // the logical lines after the keyword's
  detail::for_each_line(text, [&](std::size_t number, std::string_view line) {
    if (number <= k.line) return;
    const std::less<const char*> before;
    if (before(line.data(), text.data()) || before(text.data() + text.size(), line.data() + line.size()))
      line = lines.joined.emplace_back(line);  // not a view of the text: a joined line
    auto tok = detail::tokens(line);
    if (!tok.empty()) lines.items.emplace_back(number, std::move(tok));
  });
  const Counts counts = read_counts(k, lines, path);
  detail::MeshBuilder b(path, colors);
  b.reserve_vertices(counts.vertices);
  read_vertices(k.layout, counts.vertices, lines, path, b);
  read_faces(counts.faces, lines, path, b);
  if (!lines.done())
    b.warn({path, lines.items[lines.next].first},
           std::to_string(lines.items.size() - lines.next) + " line(s) after the last face ignored");
  return b.finish();
}

}  // namespace qmcrad::scene
