// Wavefront OBJ and MTL, read by hand: OpenMesh drops Ke and illum, and a reader of our own
// can name the file and line of every problem.

#include <algorithm>
#include <map>
#include <set>

#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/triangulate.hpp"
#include "text.hpp"

namespace qmcrad::scene {

using detail::invalid;

namespace {

// At most this many distinct unknown keywords are listed; the rest are counted.
constexpr std::size_t kListedUnknown = 5;

Color parse_color(const std::vector<std::string_view>& tok, const Location& where) {
  if (tok.size() < 2) throw invalid(where, std::string(tok[0]) + " needs 1 or 3 values");
  if (tok[1] == "spectral" || tok[1] == "xyz")
    throw invalid(where, std::string(tok[0]) + " " + std::string(tok[1]) + " colours are not supported (use r g b)");
  const double r = detail::parse_double(tok[1], where, tok[0]);
  if (tok.size() < 4) return {r, r, r};
  return {r, detail::parse_double(tok[2], where, tok[0]), detail::parse_double(tok[3], where, tok[0])};
}

struct MtlEntry {
  Location where;
  Color kd{0.5, 0.5, 0.5}, ke{}, ks{};
  double ns = 0;
  int illum = -1;
};

// The material name of a newmtl/usemtl line: the rest of the line from the name's first
// token (names may hold spaces), up to a '#' comment, without trailing blanks. The token
// is a view into the line, so its offset is exact (a search for its text would find it
// inside the keyword: "newmtl mtl").
std::string material_name(std::string_view line, std::string_view first_token) {
  std::string_view name = line.substr(static_cast<std::size_t>(first_token.data() - line.data()));
  name = name.substr(0, name.find('#'));
  while (!name.empty() && (name.back() == ' ' || name.back() == '\t' || name.back() == '\r')) name.remove_suffix(1);
  return std::string(name);
}

// Reads the materials of an MTL file into entries (by name).
void read_mtl(const std::string& path, std::map<std::string, MtlEntry>& entries, Diagnostics& warnings) {
  const std::string content = detail::read_file(path);
  const std::string_view text = detail::require_text(content, path, "MTL");
  MtlEntry* current = nullptr;
  MtlEntry unnamed;  // the properties of a newmtl without a name go here, unused
  for (const auto& line : detail::split_lines(text)) {
    const auto tok = detail::tokens(line.text);
    if (tok.empty()) continue;
    const Location where{path, line.number};
    const std::string key = detail::lower(tok[0]);
    if (key == "newmtl") {
      if (tok.size() < 2) {
        // Blender writes an unnamed material this way; no usemtl can name it.
        warnings.push_back({where, "newmtl without a name: its properties are ignored"});
        unnamed = MtlEntry{};
        current = &unnamed;
        continue;
      }
      const std::string name = material_name(line.text, tok[1]);
      if (entries.count(name)) warnings.push_back({where, "material '" + name + "' is defined again; the last definition is used"});
      current = &entries[name];
      *current = MtlEntry{};
      current->where = where;
      continue;
    }
    if (!current) {
      if (key == "kd" || key == "ke" || key == "ks" || key == "ns" || key == "illum")
        throw invalid(where, std::string(tok[0]) + " before any newmtl");
      continue;
    }
    if (key == "kd") current->kd = parse_color(tok, where);
    else if (key == "ke") current->ke = parse_color(tok, where);
    else if (key == "ks") current->ks = parse_color(tok, where);
    else if (key == "ns") {
      if (tok.size() < 2) throw invalid(where, "Ns needs a value");
      current->ns = detail::parse_double(tok[1], where, "Ns");
    } else if (key == "illum") {
      if (tok.size() < 2) throw invalid(where, "illum needs a value");
      current->illum = static_cast<int>(detail::parse_integer(tok[1], where, "illum"));
    }
    // Ka, d, Tr, Ni, Tf, map_*, bump, refl...: nothing the radiosity setting uses.
  }
}

// The MTL mirror rule and the clamps, documented in import.hpp.
Material to_material(const std::string& name, const MtlEntry& e, Diagnostics& warnings) {
  Material m;
  m.name = name;
  m.emission = e.ke;
  if (std::min({e.kd.r, e.kd.g, e.kd.b}) < 0) throw invalid(e.where, "material '" + name + "': Kd is negative");
  if (std::min({e.ke.r, e.ke.g, e.ke.b}) < 0) throw invalid(e.where, "material '" + name + "': Ke is negative");
  const bool mirror = e.illum == 3 || e.illum == 5 || (e.ns >= 1000 && e.ks.max() > 0);
  if (mirror && m.emits()) {
    warnings.push_back({e.where, "material '" + name + "' is both a mirror and an emitter; it is taken as a diffuse emitter"});
  } else if (mirror) {
    m.mirror = true;
    m.reflectance = e.ks.max() > 0 ? e.ks : Color{1, 1, 1};
    if (m.reflectance.max() > 1) {
      warnings.push_back({e.where, "material '" + name + "': mirror reflectance above 1 is clamped to 1"});
      m.reflectance = {std::min(m.reflectance.r, 1.0), std::min(m.reflectance.g, 1.0), std::min(m.reflectance.b, 1.0)};
    }
    return m;
  }
  m.reflectance = e.kd;
  if (m.reflectance.max() >= 1) {
    // Kd 1 1 1 is common in files; the radiance series needs rho < 1 (a clamp with a
    // warning, never a silent change: docs/ALGORITHM.md, where qmcrad departs).
    constexpr double kMax = 0.999;
    warnings.push_back({e.where, "material '" + name + "': Kd " + std::to_string(m.reflectance.max()) +
                                     " >= 1 is clamped to " + std::to_string(kMax)});
    m.reflectance = {std::min(m.reflectance.r, kMax), std::min(m.reflectance.g, kMax), std::min(m.reflectance.b, kMax)};
  }
  return m;
}

struct RawFace {
  std::size_t line;
  std::vector<long long> index;  // 1-based, already made absolute
  std::uint32_t material;
};

}  // namespace

Material default_material() {
  Material m;
  m.name = "default";
  return m;
}

MeshData read_obj(const std::string& path) {
  const std::string content = detail::read_file(path);
  const std::string_view text = detail::require_text(content, path, "OBJ");
  MeshData mesh;
  std::map<std::string, MtlEntry> mtl;
  std::map<std::string, std::uint32_t> material_index;  // name -> index into mesh.materials
  std::vector<std::pair<std::string, Location>> used;   // usemtl names in order, for resolution
  std::vector<RawFace> faces;
  std::map<std::string, std::size_t> unknown;
  std::size_t skipped_elements = 0, short_faces = 0;
  Location first_short;

  // Material slot 0 is "none named".
  mesh.materials.push_back(Material{});
  mesh.materials[0].name.clear();
  std::uint32_t current = 0;
  auto slot = [&](const std::string& name, const Location& where) {
    auto it = material_index.find(name);
    if (it != material_index.end()) return it->second;
    const auto k = static_cast<std::uint32_t>(mesh.materials.size());
    material_index[name] = k;
    Material m;
    m.name = name;
    mesh.materials.push_back(m);
    used.push_back({name, where});
    return k;
  };

  std::vector<std::string_view> tok;
  detail::for_each_line(text, [&](std::size_t line_number, std::string_view line_text) {
    detail::tokens(line_text, tok);
    if (tok.empty()) return;
    const Location where{path, line_number};
    const std::string_view key = tok[0];
    if (key == "v") {
      if (tok.size() < 4) throw invalid(where, "vertex needs 3 coordinates, got " + std::to_string(tok.size() - 1));
      mesh.vertices.push_back({detail::parse_double(tok[1], where, "coordinate"),
                               detail::parse_double(tok[2], where, "coordinate"),
                               detail::parse_double(tok[3], where, "coordinate")});
    } else if (key == "f" || key == "fo") {
      RawFace face{line_number, {}, current};
      for (std::size_t k = 1; k < tok.size(); ++k) {
        const std::string_view ref = tok[k].substr(0, tok[k].find('/'));
        long long idx = detail::parse_integer(ref, where, "vertex index");
        if (idx == 0) throw invalid(where, "vertex index 0 (OBJ indices start at 1)");
        if (idx < 0) {
          // Relative to the vertices read so far: -1 is the last one.
          const long long absolute = static_cast<long long>(mesh.vertices.size()) + idx + 1;
          if (absolute < 1)
            throw invalid(where, "vertex index " + std::to_string(idx) + " points before the first vertex (" +
                                     std::to_string(mesh.vertices.size()) + " read so far)");
          idx = absolute;
        }
        face.index.push_back(idx);
      }
      ++mesh.polygons;
      if (face.index.size() < 3) {
        if (short_faces++ == 0) first_short = where;
        return;
      }
      faces.push_back(std::move(face));
    } else if (key == "usemtl") {
      if (tok.size() < 2) {
        current = 0;
        return;
      }
      current = slot(material_name(line_text, tok[1]), where);
    } else if (key == "mtllib") {
      const std::string dir = detail::directory_of(path);
      for (std::size_t k = 1; k < tok.size(); ++k) {
        const std::string file = detail::join_path(dir, std::string(tok[k]));
        try {
          read_mtl(file, mtl, mesh.warnings);
        } catch (const SceneError& e) {
          if (e.kind() == SceneError::Kind::Invalid) throw;
          mesh.warnings.push_back({where, "material library '" + std::string(tok[k]) + "' cannot be read (" + e.what() +
                                              "); its materials get the default"});
        }
      }
    } else if (key == "vt" || key == "vn" || key == "vp" || key == "g" || key == "o" || key == "s" ||
               key == "mg" || key == "cstype" || key == "deg" || key == "curv" || key == "surf" || key == "parm" ||
               key == "end" || key == "usemap" || key == "maplib") {
      // Texture coordinates, normals, groups and smoothing: nothing the radiosity setting uses.
    } else if (key == "l" || key == "p") {
      ++skipped_elements;
    } else {
      ++unknown[std::string(key)];
    }
  });

  if (short_faces)
    mesh.warnings.push_back({first_short, std::to_string(short_faces) +
                                              " face(s) with fewer than 3 vertices skipped (first here)"});
  if (skipped_elements)
    mesh.warnings.push_back({{path, 0}, std::to_string(skipped_elements) + " line/point element(s) ignored: not surfaces"});
  if (!unknown.empty()) {
    std::string list;
    std::size_t listed = 0, total = 0;
    for (const auto& [k, n] : unknown) {
      total += n;
      if (listed++ < kListedUnknown) list += (list.empty() ? "'" : ", '") + k + "'";
    }
    mesh.warnings.push_back({{path, 0}, std::to_string(total) + " line(s) with unknown keywords ignored: " + list +
                                            (unknown.size() > kListedUnknown ? ", ..." : "")});
  }
  if (faces.empty())
    throw invalid({path, 0}, mesh.vertices.empty() ? "no vertices and no faces: empty or not an OBJ file"
                                                   : "no faces (" + std::to_string(mesh.vertices.size()) + " vertices)");

  // Materials named by usemtl: from the MTL, or left undefined (material_defined 0) for
  // the scene to resolve: a scene-file definition, else the default with a warning.
  mesh.material_defined.assign(mesh.materials.size(), 0);
  mesh.material_used_at.assign(mesh.materials.size(), Location{path, 0});
  for (const auto& [name, where] : used) {
    const std::uint32_t k = material_index[name];
    mesh.material_used_at[k] = where;
    auto it = mtl.find(name);
    if (it == mtl.end()) continue;
    mesh.materials[k] = to_material(name, it->second, mesh.warnings);
    mesh.material_defined[k] = 1;
  }

  // Indices in range (forward references allowed), then triangulation.
  const auto nv = static_cast<long long>(mesh.vertices.size());
  std::size_t fell_back = 0;
  Location first_fallback;
  std::vector<std::uint32_t> polygon;
  for (const RawFace& f : faces) {
    polygon.clear();
    for (long long idx : f.index) {
      if (idx > nv)
        throw invalid({path, f.line}, "vertex index " + std::to_string(idx) + " out of range (" + std::to_string(nv) +
                                          " vertices)");
      polygon.push_back(static_cast<std::uint32_t>(idx - 1));
    }
    if (polygon.size() > 3) ++mesh.polygons_triangulated;
    bool fallback = false;
    for (const auto& t : triangulate_polygon(mesh.vertices, polygon, &fallback)) {
      mesh.triangles.push_back(t);
      mesh.triangle_material.push_back(f.material);
    }
    if (fallback && fell_back++ == 0) first_fallback = {path, f.line};
  }
  if (fell_back)
    mesh.warnings.push_back({first_fallback, std::to_string(fell_back) +
                                                 " polygon(s) are not simple (self-intersecting or degenerate); fanned "
                                                 "instead of ear-clipped (first here)"});
  return mesh;
}

}  // namespace qmcrad::scene
