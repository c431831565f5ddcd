// PLY, read by hand: ascii and binary (either byte order), any elements in any order (the
// vertices, faces or triangle strips are taken; the rest, and every property besides the
// coordinates, colours and vertex indices, is skipped as its type says), per-face lists
// besides the indices (texture coordinates), and a format line without its version. The
// header's counts are checked against the bytes that follow before anything is reserved.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "qmcrad/scene/import.hpp"

#include "../text.hpp"
#include "mesh_builder.hpp"

namespace qmcrad::scene {

using detail::invalid;
using detail::unreadable;

namespace {

constexpr std::uint64_t kMaxElements = std::uint64_t{1} << 31;
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Type> parse_type(std::string_view t) {
  if (t == "char" || t == "int8") return Type::Int8;
  if (t == "uchar" || t == "uint8") return Type::UInt8;
  if (t == "short" || t == "int16") return Type::Int16;
  if (t == "ushort" || t == "uint16") return Type::UInt16;
  if (t == "int" || t == "int32") return Type::Int32;
  if (t == "uint" || t == "uint32") return Type::UInt32;
  if (t == "float" || t == "float32") return Type::Float32;
  if (t == "double" || t == "float64") return Type::Float64;
  return std::nullopt;
}

std::size_t size_of(Type t) {
  switch (t) {
    case Type::Int8:
    case Type::UInt8: return 1;
    case Type::Int16:
    case Type::UInt16: return 2;
    case Type::Int32:
    case Type::UInt32:
    case Type::Float32: return 4;
    case Type::Float64: return 8;
  }
  return 0;
}

bool is_float(Type t) { return t == Type::Float32 || t == Type::Float64; }

// The values an integer type holds, for an ASCII body's tokens (a binary body cannot leave them).
std::pair<double, double> integer_range(Type t) {
  switch (t) {
    case Type::Int8: return {-128.0, 127.0};
    case Type::UInt8: return {0.0, 255.0};
    case Type::Int16: return {-32768.0, 32767.0};
    case Type::UInt16: return {0.0, 65535.0};
    case Type::Int32: return {-2147483648.0, 2147483647.0};
    case Type::UInt32: return {0.0, 4294967295.0};
    case Type::Float32:
    case Type::Float64: break;
  }
  return {-HUGE_VAL, HUGE_VAL};
}

struct Property {
  std::string name;
  Type type = Type::Float32;
  bool list = false;
  Type count_type = Type::UInt8;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::size_t line = 0;
  std::vector<Property> properties;
  /// The index of the first property with one of the names, or kNone.
  std::size_t find(std::initializer_list<std::string_view> names) const {
    for (std::size_t k = 0; k < properties.size(); ++k)
      for (const auto n : names)
        if (properties[k].name == n) return k;
    return kNone;
  }
};

enum class Format { Ascii, Little, Big };

struct Header {
  Format format = Format::Ascii;
  std::vector<Element> elements;
  std::size_t body = 0;       ///< offset of the first byte after end_header's line
  std::size_t body_line = 0;  ///< line number of the body's first line (ascii)
};

std::uint64_t parse_count(std::string_view token, const Location& where) {
  const long long v = detail::parse_integer(token, where, "element count");
  if (v < 0) throw invalid(where, "element count " + std::string(token) + " is negative");
  return static_cast<std::uint64_t>(v);
}

Header parse_header(const std::string& content, const std::string& path, detail::MeshBuilder& b) {
  if (content.compare(0, 3, "ply") != 0) throw unreadable({path, 1}, "not a PLY file (no 'ply' magic)");
  const std::size_t end = content.find("end_header");
  if (end == std::string::npos) throw unreadable({path, 0}, "no end_header: a truncated or damaged PLY header");
  Header h;
  std::size_t body = content.find('\n', end);
  h.body = body == std::string::npos ? content.size() : body + 1;
  const std::string_view text(content.data(), h.body);
  bool have_format = false;
  std::size_t stray = 0;
  std::pair<Location, std::string> first_stray;
  std::vector<std::string_view> tok;
  detail::for_each_line(text, [&](std::size_t number, std::string_view line) {
    detail::tokens(line, tok);
    if (tok.empty() || number == 1) return;
    const Location where{path, number};
    const std::string_view key = tok[0];
    if (key == "comment" || key == "obj_info" || key == "end_header") return;
    if (key == "format") {
      if (tok.size() < 2) throw unreadable(where, "format line without a format");
      if (tok[1] == "ascii")
        h.format = Format::Ascii;
      else if (tok[1] == "binary_little_endian")
        h.format = Format::Little;
      else if (tok[1] == "binary_big_endian")
        h.format = Format::Big;
      else
        throw unreadable(where, "unknown PLY format '" + std::string(tok[1]) + "'");
      if (tok.size() < 3)
        b.warn(where, "the format line has no version; read as PLY 1.0");
      else if (tok[2] != "1.0")
        b.warn(where, "PLY version " + std::string(tok[2]) + "; read as 1.0");
      have_format = true;
    } else if (key == "element") {
      if (tok.size() < 3) throw unreadable(where, "element line needs a name and a count");
      Element e;
      e.name = tok[1];
      e.count = parse_count(tok[2], where);
      e.line = number;
      if (e.count > kMaxElements)
        throw invalid(where, "the header promises " + std::string(tok[2]) + " " + e.name + " elements; at most 2^31 are read");
      h.elements.push_back(std::move(e));
    } else if (key == "property") {
      if (h.elements.empty()) throw unreadable(where, "property before any element");
      Property p;
      if (tok.size() >= 2 && tok[1] == "list") {
        if (tok.size() < 5) throw unreadable(where, "list property needs count type, item type and name");
        const auto ct = parse_type(tok[2]), it = parse_type(tok[3]);
        if (!ct || !it) throw unreadable(where, "unknown property type in '" + std::string(line) + "'");
        if (is_float(*ct)) throw unreadable(where, "a list's count type must be an integer type");
        p.list = true, p.count_type = *ct, p.type = *it, p.name = tok[4];
      } else {
        if (tok.size() < 3) throw unreadable(where, "property needs a type and a name");
        const auto t = parse_type(tok[1]);
        if (!t) throw unreadable(where, "unknown property type '" + std::string(tok[1]) + "'");
        p.type = *t, p.name = tok[2];
      }
      h.elements.back().properties.push_back(std::move(p));
    } else {
      // Some exporters write a bare line ("Created by Blender3D 247 ..."): not a keyword.
      if (stray++ == 0) first_stray = {where, std::string(key)};
    }
  });
  if (stray)
    b.warn(first_stray.first,
           std::to_string(stray) + " header line(s) without a PLY keyword ignored (first here: '" + first_stray.second + "')");
  if (!have_format) throw unreadable({path, 2}, "no format line in the PLY header");
  h.body_line =
      1 + static_cast<std::size_t>(std::count(content.begin(), content.begin() + static_cast<std::ptrdiff_t>(h.body), '\n'));
  return h;
}

// The smallest body the header allows: every scalar and list count present, lists empty.
std::uint64_t smallest_body(const Header& h) {
  std::uint64_t bytes = 0;
  for (const Element& e : h.elements) {
    std::uint64_t per = 0;
    for (const Property& p : e.properties)
      per += h.format == Format::Ascii ? 2 : size_of(p.list ? p.count_type : p.type);  // ascii: a digit and a blank
    bytes += e.count * per;
  }
  return bytes;
}

// Values of the body, one at a time, with where they are for messages.
class Body {
 public:
  Body(const std::string& content, const Header& h, const std::string& path)
      : data_(content.data() + h.body, content.size() - h.body), format_(h.format), line_(h.body_line), path_(path) {}

  double value(Type t) {
    if (format_ == Format::Ascii) {
      const std::string_view tok = token();
      const double v = detail::parse_double(tok, where(), "PLY value (" + context_ + ")");
      if (!is_float(t) && v != std::floor(v))
        throw invalid(where(),
                      "PLY value (" + context_ + ") '" + std::string(tok) + "' is not an integer, as its property's type says");
      const auto [lo, hi] = integer_range(t);
      if (v < lo || v > hi)
        throw invalid(where(), "PLY value (" + context_ + ") '" + std::string(tok) + "' is out of its property's type's range [" +
                                   std::to_string(static_cast<long long>(lo)) + ", " +
                                   std::to_string(static_cast<long long>(hi)) + "]");
      return v;
    }
    const std::size_t n = size_of(t);
    if (at_ + n > data_.size()) throw unreadable({path_, 0}, "truncated: the body ends inside element " + context_);
    std::array<unsigned char, 8> raw{};
    std::memcpy(raw.data(), data_.data() + at_, n);
    at_ += n;
    if ((format_ == Format::Big) != (std::endian::native == std::endian::big))
      std::reverse(raw.begin(), raw.begin() + static_cast<std::ptrdiff_t>(n));
    switch (t) {
      case Type::Int8: return static_cast<double>(std::bit_cast<std::int8_t>(raw[0]));
      case Type::UInt8: return raw[0];
      case Type::Int16: return static_cast<double>(load<std::int16_t>(raw));
      case Type::UInt16: return static_cast<double>(load<std::uint16_t>(raw));
      case Type::Int32: return static_cast<double>(load<std::int32_t>(raw));
      case Type::UInt32: return static_cast<double>(load<std::uint32_t>(raw));
      case Type::Float32: {
        const double v = static_cast<double>(load<float>(raw));
        if (!std::isfinite(v)) throw invalid(where(), "a non-finite value in element " + context_);
        return v;
      }
      case Type::Float64: {
        const double v = load<double>(raw);
        if (!std::isfinite(v)) throw invalid(where(), "a non-finite value in element " + context_);
        return v;
      }
    }
    return 0;
  }
  /// The bytes left unread (binary) or whether tokens are left (ascii).
  bool rest_is_empty() {
    if (format_ != Format::Ascii) return at_ >= data_.size();
    skip_blanks();
    return at_ >= data_.size();
  }
  void set_context(std::string c) { context_ = std::move(c); }
  /// Where the next value is (ascii: its line, past the blanks before it).
  Location where_next() {
    if (format_ == Format::Ascii) skip_blanks();
    return where();
  }
  Location where() const { return {path_, format_ == Format::Ascii ? line_ : 0}; }

 private:
  template <class T>
  static T load(const std::array<unsigned char, 8>& raw) {
    T v;
    std::memcpy(&v, raw.data(), sizeof v);
    return v;
  }
  void skip_blanks() {
    while (at_ < data_.size() && (data_[at_] == ' ' || data_[at_] == '\t' || data_[at_] == '\r' || data_[at_] == '\n')) {
      if (data_[at_] == '\n') ++line_;
      ++at_;
    }
  }
  std::string_view token() {
    skip_blanks();
    if (at_ >= data_.size()) throw unreadable(where(), "truncated: the body ends inside element " + context_);
    const std::size_t start = at_;
    while (at_ < data_.size() && data_[at_] != ' ' && data_[at_] != '\t' && data_[at_] != '\r' && data_[at_] != '\n') ++at_;
    return data_.substr(start, at_ - start);
  }

  std::string_view data_;
  Format format_;
  std::size_t line_, at_ = 0;
  const std::string& path_;
  std::string context_;
};

// A face or strip read before its vertices may be (elements come in any order).
struct Polygon {
  std::size_t begin, end;  // into the index pool
  Location where;
  std::optional<detail::Rgb8> color;
  bool strip;
};

// One element's items: vertices into the builder, faces and strips into the pool (their
// vertices may come later), everything else read past as its types say.
void read_element(const Element& e, Body& body, std::uint64_t left, const std::string& path, detail::MeshBuilder& b,
                  std::vector<std::int64_t>& pool, std::vector<Polygon>& polygons) {
  const bool is_vertex = e.name == "vertex", is_face = e.name == "face", is_strip = e.name == "tristrips";
  // Items of no properties take no bytes and say nothing: skipped, not counted through (a
  // header may promise 10^8 of them, found by fuzzing). Vertices and faces need theirs.
  if (e.properties.empty() && !is_vertex && !is_face && !is_strip) return;
  std::size_t x = kNone, y = kNone, z = kNone, r = kNone, g = kNone, bl = kNone, indices = kNone;
  std::size_t nx = kNone, ny = kNone, nz = kNone;
  if (is_vertex) {
    x = e.find({"x"}), y = e.find({"y"}), z = e.find({"z"});
    nx = e.find({"nx"}), ny = e.find({"ny"}), nz = e.find({"nz"});
    if (nx == kNone || ny == kNone || nz == kNone) nx = ny = nz = kNone;
    if (x == kNone || y == kNone || z == kNone) throw invalid({path, e.line}, "the vertex element needs x, y and z properties");
    b.reserve_vertices(std::min<std::uint64_t>(e.count, left / 3));
  }
  if (is_vertex || is_face) {
    r = e.find({"red", "diffuse_red", "r"}), g = e.find({"green", "diffuse_green", "g"}),
    bl = e.find({"blue", "diffuse_blue", "b"});
    if (r == kNone || g == kNone || bl == kNone) r = g = bl = kNone;
  }
  if (is_face || is_strip) {
    indices = e.find({"vertex_indices", "vertex_index"});
    if (indices == kNone || !e.properties[indices].list)
      throw invalid({path, e.line}, "the " + e.name + " element needs a vertex_indices list");
    if (is_float(e.properties[indices].type)) throw invalid({path, e.line}, "vertex indices of a float type");
  }
  std::array<double, 3> rgb{};
  for (std::uint64_t i = 0; i < e.count; ++i) {
    body.set_context(e.name + " " + std::to_string(i));
    const Location where = body.where_next();
    Vec3 p{}, normal{};
    const std::size_t first = pool.size();
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const Property& prop = e.properties[k];
      if (prop.list) {
        const double n = body.value(prop.count_type);
        if (n < 0)
          throw invalid(body.where(), "a list of " + std::to_string(static_cast<long long>(n)) + " items in " + e.name + " " +
                                          std::to_string(i));
        for (std::uint64_t j = 0; j < static_cast<std::uint64_t>(n); ++j) {
          const double v = body.value(prop.type);
          if (k == indices) pool.push_back(static_cast<std::int64_t>(v));
        }
        continue;
      }
      const double v = body.value(prop.type);
      if (k == x)
        p.x = v;
      else if (k == y)
        p.y = v;
      else if (k == z)
        p.z = v;
      else if (k == nx)
        normal.x = v;
      else if (k == ny)
        normal.y = v;
      else if (k == nz)
        normal.z = v;
      else if (k == r)
        rgb[0] = detail::color_channel(v, is_float(prop.type));
      else if (k == g)
        rgb[1] = detail::color_channel(v, is_float(prop.type));
      else if (k == bl)
        rgb[2] = detail::color_channel(v, is_float(prop.type));
    }
    std::optional<detail::Rgb8> color;
    if (r != kNone) color = detail::Rgb8{static_cast<int>(rgb[0]), static_cast<int>(rgb[1]), static_cast<int>(rgb[2])};
    if (is_vertex) {
      b.add_vertex(p, where);
      if (color) b.set_vertex_color(*color);
      if (nx != kNone) b.set_vertex_normal(normal, where);
    } else if (is_face || is_strip) {
      polygons.push_back({first, pool.size(), where, color, is_strip});
    }
  }
}

}  // namespace

MeshData read_ply(const std::string& path, bool colors) {
  const std::string content = detail::read_file(path);
  if (content.empty()) throw invalid({path, 0}, "empty file: no vertices and no faces");
  detail::MeshBuilder b(path, colors);
  const Header h = parse_header(content, path, b);
  if (h.format == Format::Ascii) (void)detail::require_text(content, path, "PLY");
  std::uint64_t vertices = 0, faces = 0;
  for (const Element& e : h.elements) {
    if (e.name == "vertex") vertices += e.count;
    if (e.name == "face" || e.name == "tristrips") faces += e.count;
  }
  const std::uint64_t left = content.size() - h.body, needed = smallest_body(h);
  if (needed > left)
    throw unreadable({path, h.elements.empty() ? 0 : h.elements.back().line},
                     "the header promises " + std::to_string(vertices) + " vertices and " + std::to_string(faces) +
                         " faces, which needs at least " + std::to_string(needed) + " bytes, but only " + std::to_string(left) +
                         " follow: truncated or a bad header");
  Body body(content, h, path);
  std::vector<std::int64_t> pool;
  std::vector<Polygon> polygons;
  for (const Element& e : h.elements) read_element(e, body, left, path, b, pool, polygons);
  if (!body.rest_is_empty()) b.warn({path, 0}, "data after the last element ignored");
  for (const Polygon& f : polygons) {
    const std::span<const std::int64_t> idx(pool.data() + f.begin, f.end - f.begin);
    if (f.strip)
      b.add_strip(idx, f.where);
    else
      b.add_polygon(idx, f.where, f.color);
  }
  return b.finish();
}

}  // namespace qmcrad::scene
