// PLY, OFF and STL through OpenMesh. OpenMesh returns true with faces silently dropped for
// a truncated OFF, and would try to allocate whatever a header promises: so the header is
// checked against the file's size first, and the counts read against the header after.

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <algorithm>
#include <cstring>
#include <map>
#include <mutex>
#include <sstream>

#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/triangulate.hpp"
#include "text.hpp"

namespace qmcrad::scene {

using detail::invalid;
using detail::unreadable;

namespace {

struct Traits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;  // double: coordinates far from the origin keep their digits
};
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<Traits>;

constexpr std::uint64_t kMaxElements = std::uint64_t{1} << 31;

// OpenMesh reports on its omerr() stream, which goes to std::cerr; library code must not
// print. Its stream disconnect() leaks the target it erases, so the capture is connected
// once for the process, and reads share it under a mutex.
struct OpenMeshMessages {
  std::mutex mutex;
  std::ostringstream text;
  OpenMeshMessages() {
    omerr().disconnect(std::cerr);
    omerr().connect(text);
    omlog().disable();
    omout().disable();
  }
  static OpenMeshMessages& get() {
    static OpenMeshMessages instance;
    return instance;
  }
};

// What a header promises, for the check after reading.
struct Promise {
  std::uint64_t vertices = 0, faces = 0;
  bool known = false;
};

std::uint64_t parse_count(std::string_view token, const Location& where, std::string_view what) {
  const long long v = detail::parse_integer(token, where, what);
  if (v < 0) throw invalid(where, std::string(what) + " " + std::string(token) + " is negative");
  return static_cast<std::uint64_t>(v);
}

void check_size(std::uint64_t needed, std::uint64_t available, const Location& where, const std::string& what) {
  if (needed > available)
    throw unreadable(where, "the header promises " + what + ", which needs at least " + std::to_string(needed) +
                                " bytes, but only " + std::to_string(available) + " follow: truncated or a bad header");
}

// The body of an ascii PLY or OFF: every token a finite number. OpenMesh's ascii readers
// leave a stream in its failed state on "nan" or a stray word and go on with whatever
// count they then hold: nondeterministic garbage, once a 16 GB allocation. So such a body
// is refused here, naming the line and the token, before OpenMesh sees it.
void require_numbers(const std::string& content, std::size_t offset, std::size_t first_line, const std::string& path,
                     std::string_view format) {
  if (offset >= content.size()) return;
  for (const auto& line : detail::split_lines(std::string_view(content).substr(offset))) {
    const Location where{path, first_line + line.number - 1};
    for (const auto token : detail::tokens(line.text)) (void)detail::parse_double(token, where, std::string(format) + " value");
  }
}

Promise check_off(const std::string& content, const std::string& path) {
  // Header: [ST][C][N][4][n]OFF [BINARY], then "nv nf ne" (possibly on the same line).
  std::istringstream in(content);
  std::string line;
  std::vector<std::string> words;
  std::size_t number = 0;
  bool binary = false;
  std::uint64_t consumed = 0;
  while (words.size() < 4 && std::getline(in, line)) {
    ++number;
    consumed += line.size() + 1;
    for (auto t : detail::tokens(line)) words.emplace_back(t);
    if (words.size() == 1 && words[0].find("OFF") == std::string::npos) break;
    if (words.size() >= 2 && words[1] == "BINARY") {
      binary = true;
      words.erase(words.begin() + 1);
    }
  }
  if (words.empty() || words[0].size() < 3 || words[0].substr(words[0].size() - 3) != "OFF")
    throw unreadable({path, 1}, "not an OFF file (no OFF keyword)");
  if (words.size() < 3) throw unreadable({path, number}, "truncated OFF header: vertex and face counts missing");
  const Location where{path, number};
  Promise p{parse_count(words[1], where, "vertex count"), parse_count(words[2], where, "face count"), true};
  if (p.vertices > kMaxElements || p.faces > kMaxElements)
    throw invalid(where, "the header promises " + words[1] + " vertices and " + words[2] + " faces; at most 2^31 of each are read");
  if (!binary) detail::require_text(content, path, "OFF");
  if (!binary) require_numbers(content, consumed, number + 1, path, "OFF");
  const std::uint64_t left = content.size() > consumed ? content.size() - consumed : 0;
  // Smallest encodings: ascii "0 0 0\n" per vertex and "3 0 0 0\n" per face; binary 12
  // bytes per vertex and 16 per triangle.
  check_size(binary ? p.vertices * 12 + p.faces * 16 : p.vertices * 6 + p.faces * 8, left, where,
             std::to_string(p.vertices) + " vertices and " + std::to_string(p.faces) + " faces");
  return p;
}

Promise check_ply(const std::string& content, const std::string& path) {
  const std::size_t end = content.find("end_header");
  if (content.compare(0, 3, "ply") != 0) throw unreadable({path, 1}, "not a PLY file (no 'ply' magic)");
  if (end == std::string::npos) throw unreadable({path, 0}, "no end_header: a truncated or damaged PLY header");
  std::size_t header_end = content.find('\n', end);
  header_end = header_end == std::string::npos ? content.size() : header_end + 1;
  const std::uint64_t left = content.size() - header_end;
  const std::string header = content.substr(0, header_end);
  static const std::map<std::string, int> sizes{{"char", 1},   {"uchar", 1},   {"int8", 1},    {"uint8", 1},
                                                {"short", 2},  {"ushort", 2},  {"int16", 2},   {"uint16", 2},
                                                {"int", 4},    {"uint", 4},    {"int32", 4},   {"uint32", 4},
                                                {"float", 4},  {"float32", 4}, {"double", 8},  {"float64", 8}};
  bool ascii = true;
  Promise p;
  p.known = true;
  std::uint64_t needed = 0, count = 0;
  std::string element;
  std::size_t number = 0;
  auto close_element = [&](std::uint64_t per_item) { needed += count * per_item; };
  std::uint64_t per_item = 0;
  for (const auto& line : detail::split_lines(header)) {
    number = line.number;
    const auto tok = detail::tokens(line.text);
    if (tok.empty()) continue;
    const Location where{path, number};
    if (tok[0] == "format") {
      if (tok.size() < 2) throw unreadable(where, "format line without a format");
      ascii = tok[1] == "ascii";
      if (!ascii && tok[1] != "binary_little_endian" && tok[1] != "binary_big_endian")
        throw unreadable(where, "unknown PLY format '" + std::string(tok[1]) + "'");
    } else if (tok[0] == "element") {
      if (tok.size() < 3) throw unreadable(where, "element line needs a name and a count");
      close_element(per_item);
      element = tok[1];
      count = parse_count(tok[2], where, "element count");
      if (count > kMaxElements)
        throw invalid(where, "the header promises " + std::string(tok[2]) + " " + element + " elements; at most 2^31 are read");
      if (element == "vertex") p.vertices = count;
      if (element == "face") p.faces = count;
      per_item = 0;
    } else if (tok[0] == "property") {
      if (tok.size() >= 2 && tok[1] == "list") {
        if (tok.size() < 5) throw unreadable(where, "list property needs count type, item type and name");
        // At least the count and, for faces, three items.
        const auto ct = sizes.find(std::string(tok[2])), it = sizes.find(std::string(tok[3]));
        if (ct == sizes.end() || it == sizes.end()) throw unreadable(where, "unknown property type in '" + line.text + "'");
        per_item += ascii ? 2 : static_cast<std::uint64_t>(ct->second) + (element == "face" ? 3u * static_cast<std::uint64_t>(it->second) : 0u);
        if (ascii && element == "face") per_item += 6;
      } else {
        if (tok.size() < 3) throw unreadable(where, "property needs a type and a name");
        const auto t = sizes.find(std::string(tok[1]));
        if (t == sizes.end()) throw unreadable(where, "unknown property type '" + std::string(tok[1]) + "'");
        per_item += ascii ? 2 : static_cast<std::uint64_t>(t->second);
      }
    }
  }
  close_element(per_item);
  check_size(needed, left, {path, number},
             std::to_string(p.vertices) + " vertices and " + std::to_string(p.faces) + " faces");
  if (ascii)
    require_numbers(content, header_end,
                    static_cast<std::size_t>(std::count(content.begin(), content.begin() + static_cast<std::ptrdiff_t>(header_end), '\n')) + 1,
                    path, "PLY");
  return p;
}

Promise check_stl(const std::string& content, const std::string& path) {
  if (content.empty()) throw unreadable({path, 0}, "empty file");
  const bool solid = content.compare(0, 5, "solid") == 0;
  if (content.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, content.data() + 80, 4);
    const std::uint64_t binary_size = 84 + std::uint64_t{n} * 50;
    if (binary_size == content.size()) return {0, n, true};
    if (!solid || content.find('\0') != std::string::npos)
      throw unreadable({path, 0}, "binary STL header promises " + std::to_string(n) + " triangles (" +
                                      std::to_string(binary_size) + " bytes) but the file has " +
                                      std::to_string(content.size()) + " bytes");
  } else if (!solid) {
    throw unreadable({path, 0}, "too short for a binary STL and not an ascii one");
  }
  detail::require_text(content, path, "ascii STL");
  std::uint64_t facets = 0;
  for (std::size_t at = content.find("endfacet"); at != std::string::npos; at = content.find("endfacet", at + 8)) ++facets;
  return {0, facets, true};
}

}  // namespace

MeshData read_openmesh(const std::string& path, bool colors) {
  const std::string ext = detail::extension(path);
  const std::string content = detail::read_file(path);
  if (content.empty()) throw unreadable({path, 0}, "empty file");
  Promise promise;
  if (ext == ".off") {
    promise = check_off(content, path);
  } else if (ext == ".ply") {
    promise = check_ply(content, path);
  } else if (ext == ".stl") {
    promise = check_stl(content, path);
  } else {
    throw unreadable({path, 0}, "not a PLY, OFF or STL file");
  }

  PolyMesh om;
  om.request_face_colors();
  om.request_vertex_colors();
  OpenMesh::IO::Options options;
  if (colors) {
    options += OpenMesh::IO::Options::FaceColor;
    options += OpenMesh::IO::Options::VertexColor;
  }
  OpenMeshMessages& messages = OpenMeshMessages::get();
  std::lock_guard lock(messages.mutex);
  messages.text.str("");
  bool ok = false;
  if (ext == ".off" && content.find('#') != std::string::npos && content.find('\0') == std::string::npos) {
    // OpenMesh's OFF reader takes '#' comments for data (it returns true with nothing
    // read): hand it the text with the comments removed.
    std::string stripped;
    for (const auto& line : detail::split_lines(content)) stripped += line.text.substr(0, line.text.find('#')) + "\n";
    std::istringstream in(stripped);
    ok = OpenMesh::IO::read_mesh(om, in, ".off", options);
  } else {
    ok = OpenMesh::IO::read_mesh(om, path, options);
  }
  omerr().flush();
  std::string said = messages.text.str();
  while (!said.empty() && (said.back() == '\n' || said.back() == ' ')) said.pop_back();
  for (char& c : said)
    if (c == '\n') c = ' ';
  if (!ok) throw unreadable({path, 0}, "OpenMesh could not read the file" + (said.empty() ? "" : ": " + said));

  MeshData mesh;
  if (!said.empty()) mesh.warnings.push_back({{path, 0}, "OpenMesh: " + said});
  if (promise.known && promise.faces != 0 && om.n_faces() < promise.faces)
    throw invalid({path, 0}, "the header promises " + std::to_string(promise.faces) + " faces but " +
                                 std::to_string(om.n_faces()) + " were read (dropped faces: bad indices, unparsable numbers or a truncated file)" +
                                 (said.empty() ? "" : "; OpenMesh: " + said));
  if (ext != ".stl" && promise.vertices != 0 && om.n_vertices() < promise.vertices)
    throw invalid({path, 0}, "the header promises " + std::to_string(promise.vertices) + " vertices but " +
                                 std::to_string(om.n_vertices()) + " were read");
  if (om.n_faces() == 0) throw invalid({path, 0}, "no faces");

  mesh.vertices.reserve(om.n_vertices());
  for (auto v : om.vertices()) {
    const auto& p = om.point(v);
    const Vec3 q{p[0], p[1], p[2]};
    if (!is_finite(q)) throw invalid({path, 0}, "vertex " + std::to_string(v.idx()) + " has a non-finite coordinate");
    mesh.vertices.push_back(q);
  }
  mesh.materials.push_back(Material{});
  mesh.materials[0].name.clear();
  mesh.material_defined.push_back(0);
  const bool face_colors = colors && options.face_has_color();
  const bool vertex_colors = colors && options.vertex_has_color();
  if (colors && !face_colors && !vertex_colors)
    mesh.warnings.push_back({{path, 0}, "colours were asked for but the file has none; the default material is used"});
  std::map<std::array<int, 3>, std::uint32_t> by_color;
  std::vector<std::uint32_t> polygon;
  for (auto f : om.faces()) {
    polygon.clear();
    std::array<double, 3> sum{0, 0, 0};
    for (auto v : om.fv_range(f)) {
      polygon.push_back(static_cast<std::uint32_t>(v.idx()));
      if (vertex_colors)
        for (std::size_t c = 0; c < 3; ++c) sum[c] += om.color(v)[c];
    }
    std::uint32_t material = 0;
    if (face_colors || vertex_colors) {
      std::array<int, 3> rgb{};
      for (std::size_t c = 0; c < 3; ++c)
        rgb[c] = face_colors ? om.color(f)[c] : static_cast<int>(sum[c] / static_cast<double>(polygon.size()) + 0.5);
      auto [it, inserted] = by_color.try_emplace(rgb, static_cast<std::uint32_t>(mesh.materials.size()));
      if (inserted) {
        // 0..255 -> [0, 1), 255 becoming 0.999 (the series needs rho < 1).
        Material m;
        char name[32];
        std::snprintf(name, sizeof name, "color-%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
        m.name = name;
        m.reflectance = {std::min(rgb[0] / 255.0, 0.999), std::min(rgb[1] / 255.0, 0.999), std::min(rgb[2] / 255.0, 0.999)};
        mesh.materials.push_back(m);
        mesh.material_defined.push_back(1);
      }
      material = it->second;
    }
    ++mesh.polygons;
    if (polygon.size() > 3) ++mesh.polygons_triangulated;
    for (const auto& t : triangulate_polygon(mesh.vertices, polygon)) {
      mesh.triangles.push_back(t);
      mesh.triangle_material.push_back(material);
    }
  }
  return mesh;
}

MeshData read_mesh(const std::string& path, bool colors) {
  const std::string ext = detail::extension(path);
  if (ext == ".obj") return read_obj(path);
  if (ext == ".ply" || ext == ".off" || ext == ".stl") return read_openmesh(path, colors);
  throw unreadable({path, 0}, "unknown mesh file type '" + ext + "' (known: .obj, .ply, .off, .stl)");
}

}  // namespace qmcrad::scene
