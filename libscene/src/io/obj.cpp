// Wavefront OBJ, read by hand (its MTL libraries: mtl.cpp): OpenMesh drops Ke and illum,
// and a reader of our own can name the file and line of every problem.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/triangulate.hpp"

#include "../text.hpp"
#include "mesh_builder.hpp"
#include "mtl.hpp"
#include "texels.hpp"

namespace qmcrad::scene {

using detail::invalid;
using detail::material_name;
using detail::MtlEntry;
using detail::MtlMap;

namespace {

// At most this many distinct unknown keywords are listed; the rest are counted.
constexpr std::size_t kListedUnknown = 5;

struct RawFace {
  std::size_t line;
  std::vector<long long> index;   // 1-based, already made absolute
  std::vector<long long> normal;  // per corner, 1-based and absolute; 0: none
  std::vector<long long> uv;      // per corner, the same for vt
  std::uint32_t material;
  std::uint32_t group;  ///< index into MeshData::groups, or kNoGroup
};

constexpr std::uint32_t kNoGroup = 0xFFFFFFFFu;

// One OBJ file read line by line into faces and materials, then resolved: the materials
// named by usemtl from the MTL files, the faces' indices checked (forward references are
// allowed) and the polygons triangulated.
class ObjReader {
 public:
  explicit ObjReader(std::string path) : path_(std::move(path)) {
    // Material slot 0 is "none named".
    mesh_.materials.push_back(Material{});
    mesh_.materials[0].name.clear();
  }

  MeshData read() {
    const std::string content = detail::read_file(path_);
    const std::string_view text = detail::require_text(content, path_, "OBJ");
    detail::for_each_line(text, [&](std::size_t number, std::string_view line) { read_line(number, line); });
    warn_skipped();
    if (faces_.empty())
      throw invalid({path_, 0}, mesh_.vertices.empty() ? "no vertices and no faces: empty or not an OBJ file"
                                                       : "no faces (" + std::to_string(mesh_.vertices.size()) + " vertices)");
    resolve_materials();
    triangulate();
    return std::move(mesh_);
  }

 private:
  void read_line(std::size_t number, std::string_view line) {
    detail::tokens(line, tok_);
    if (tok_.empty()) return;
    const Location where{path_, number};
    const std::string_view key = tok_[0];
    if (key == "v") {
      vertex(where);
    } else if (key == "f" || key == "fo") {
      face(where);
    } else if (key == "usemtl") {
      current_ = tok_.size() < 2 ? 0 : slot(material_name(line, tok_[1]), where);
    } else if (key == "mtllib") {
      mtllib(where);
    } else if (key == "vn") {
      normal(where);
    } else if (key == "g" || key == "o") {
      // Named surfaces (photometry's per-surface tables): g names a group, o an object;
      // a g under an o names the surface, a new o starts afresh. Several names on a g line
      // are one name, as the line writes it.
      const std::string name = tok_.size() < 2 ? std::string() : material_name(line, tok_[1]);
      if (key == "o") object_ = name;
      group_ = name.empty() ? (key == "o" ? kNoGroup : group_of(object_)) : group_of(name);
    } else if (key == "vt") {
      texcoord(where);
    } else if (key == "vp" || key == "s" || key == "mg" || key == "cstype" || key == "deg" || key == "curv" || key == "surf" ||
               key == "parm" || key == "end" || key == "usemap" || key == "maplib") {
      // Free-form geometry, smoothing, texture libraries: nothing the radiosity setting uses.
    } else if (key == "l" || key == "p") {
      ++skipped_elements_;
    } else {
      ++unknown_[std::string(key)];
    }
  }

  void vertex(const Location& where) {
    if (tok_.size() < 4) throw invalid(where, "vertex needs 3 coordinates, got " + std::to_string(tok_.size() - 1));
    mesh_.vertices.push_back({detail::parse_double(tok_[1], where, "coordinate"),
                              detail::parse_double(tok_[2], where, "coordinate"),
                              detail::parse_double(tok_[3], where, "coordinate")});
  }

  void normal(const Location& where) {
    if (tok_.size() < 4) throw invalid(where, "normal needs 3 coordinates, got " + std::to_string(tok_.size() - 1));
    const Vec3 n{detail::parse_double(tok_[1], where, "normal coordinate"),
                 detail::parse_double(tok_[2], where, "normal coordinate"),
                 detail::parse_double(tok_[3], where, "normal coordinate")};
    if (!is_finite(n)) throw invalid(where, "normal with a non-finite coordinate");
    normals_.push_back(n);
  }

  // vt u [v [w]], kept as texture.hpp's (s, t) = (u, 1 - v): OBJ's v runs up the image.
  void texcoord(const Location& where) {
    if (tok_.size() < 2) throw invalid(where, "texture coordinate needs a value");
    const double u = detail::parse_double(tok_[1], where, "texture coordinate");
    const double v = tok_.size() > 2 ? detail::parse_double(tok_[2], where, "texture coordinate") : 0.0;
    if (!std::isfinite(u) || !std::isfinite(v)) throw invalid(where, "texture coordinate is not finite");
    texcoords_.push_back({u, 1 - v});
  }

  // The normal index of a face corner "v/vt/vn" or "v//vn" (0: none), made absolute.
  long long normal_index(std::string_view token, const Location& where) const {
    const std::size_t first = token.find('/');
    if (first == std::string_view::npos) return 0;
    const std::size_t second = token.find('/', first + 1);
    if (second == std::string_view::npos || second + 1 >= token.size()) return 0;
    return absolute_index(detail::parse_integer(token.substr(second + 1), where, "normal index"), normals_.size(), "normal",
                          where);
  }

  // The texture coordinate index of a face corner "v/vt" or "v/vt/vn" (0: none), made absolute.
  long long texcoord_index(std::string_view token, const Location& where) const {
    const std::size_t first = token.find('/');
    if (first == std::string_view::npos) return 0;
    const std::size_t second = std::min(token.find('/', first + 1), token.size());
    if (second == first + 1) return 0;
    return absolute_index(detail::parse_integer(token.substr(first + 1, second - first - 1), where, "texture coordinate index"),
                          texcoords_.size(), "texture coordinate", where);
  }

  // A 1-based OBJ index made absolute: negative ones count back from the count of that
  // kind read so far (-1 the last one); 0 and indices before the first are errors.
  static long long absolute_index(long long idx, std::size_t read, const std::string& kind, const Location& where) {
    if (idx == 0) throw invalid(where, kind + " index 0 (OBJ indices start at 1)");
    if (idx > 0) return idx;
    const long long absolute = static_cast<long long>(read) + idx + 1;
    if (absolute < 1)
      throw invalid(where, kind + " index " + std::to_string(idx) + " points before the first " + kind + " (" +
                               std::to_string(read) + " read so far)");
    return absolute;
  }

  void face(const Location& where) {
    RawFace face{where.line, {}, {}, {}, current_, group_};
    for (std::size_t k = 1; k < tok_.size(); ++k) {
      face.normal.push_back(normal_index(tok_[k], where));
      face.uv.push_back(texcoord_index(tok_[k], where));
      const std::string_view ref = tok_[k].substr(0, tok_[k].find('/'));
      face.index.push_back(
          absolute_index(detail::parse_integer(ref, where, "vertex index"), mesh_.vertices.size(), "vertex", where));
    }
    ++mesh_.polygons;
    if (face.index.size() < 3) {
      if (short_faces_++ == 0) first_short_ = where;
      return;
    }
    faces_.push_back(std::move(face));
  }

  void mtllib(const Location& where) {
    const std::string dir = detail::directory_of(path_);
    for (std::size_t k = 1; k < tok_.size(); ++k) {
      const std::string file = detail::join_path(dir, std::string(tok_[k]));
      try {
        detail::read_mtl(file, mtl_, mesh_.warnings);
      } catch (const SceneError& e) {
        if (e.kind() == SceneError::Kind::Invalid) throw;
        // A path the exporter wrote from elsewhere ("scenes/box.mtl" beside an OBJ that
        // has box.mtl next to it): the file's own name beside the OBJ, as viewers try.
        const std::string name = std::filesystem::path(std::string(tok_[k])).filename().string();
        const std::string beside = detail::join_path(dir, name);
        if (!name.empty() && beside != file && std::filesystem::is_regular_file(beside)) {
          detail::read_mtl(beside, mtl_, mesh_.warnings);
          mesh_.warnings.push_back({where, "material library '" + std::string(tok_[k]) + "' is not there; read '" + name +
                                               "' beside the OBJ instead"});
          continue;
        }
        mesh_.warnings.push_back({where, "material library '" + std::string(tok_[k]) + "' cannot be read (" + e.what() +
                                             "); its materials get the default"});
      }
    }
  }

  // The index of a surface name in MeshData::groups (kNoGroup for an empty one).
  std::uint32_t group_of(const std::string& name) {
    if (name.empty()) return kNoGroup;
    auto [it, fresh] = group_index_.emplace(name, static_cast<std::uint32_t>(mesh_.groups.size()));
    if (fresh) mesh_.groups.push_back(name);
    return it->second;
  }

  // The material slot of a name, made at its first usemtl.
  std::uint32_t slot(const std::string& name, const Location& where) {
    auto it = material_index_.find(name);
    if (it != material_index_.end()) return it->second;
    const auto k = static_cast<std::uint32_t>(mesh_.materials.size());
    material_index_[name] = k;
    Material m;
    m.name = name;
    mesh_.materials.push_back(m);
    used_.push_back({name, where});
    return k;
  }

  void warn_skipped() {
    if (short_faces_) mesh_.warnings.push_back(detail::short_faces_warning(short_faces_, first_short_));
    if (skipped_elements_)
      mesh_.warnings.push_back({{path_, 0}, std::to_string(skipped_elements_) + " line/point element(s) ignored: not surfaces"});
    if (!unknown_.empty()) {
      std::string list;
      std::size_t listed = 0, total = 0;
      for (const auto& [k, n] : unknown_) {
        total += n;
        if (listed++ < kListedUnknown) list += (list.empty() ? "'" : ", '") + k + "'";
      }
      mesh_.warnings.push_back({{path_, 0},
                                std::to_string(total) + " line(s) with unknown keywords ignored: " + list +
                                    (unknown_.size() > kListedUnknown ? ", ..." : "")});
    }
  }

  // Materials named by usemtl: from the MTL, or left undefined (material_defined 0) for
  // the scene to resolve: a scene-file definition, else the default with a warning.
  void resolve_materials() {
    mesh_.material_defined.assign(mesh_.materials.size(), 0);
    mesh_.material_used_at.assign(mesh_.materials.size(), Location{path_, 0});
    for (const auto& [name, where] : used_) {
      const std::uint32_t k = material_index_[name];
      mesh_.material_used_at[k] = where;
      auto it = mtl_.find(name);
      if (it == mtl_.end()) continue;
      mesh_.materials[k] = detail::to_material(name, it->second, mesh_.warnings);
      mesh_.material_defined[k] = 1;
      if (mesh_.materials[k].diffuse()) mesh_.materials[k].reflectance_map = texture_map(it->second.map_kd, true);
      if (mesh_.materials[k].emits()) mesh_.materials[k].emission_map = texture_map(it->second.map_ke, true);
      if (!mesh_.materials[k].is_glass()) cut_out(mesh_.materials[k], it->second.map_d);
    }
  }

  // map_d: a cut-out where the map is below one half (MTL has no cutoff; glTF's default),
  // its alpha channel when the image has one that varies, else its grey (red) channel.
  void cut_out(Material& m, const std::optional<MtlMap>& map_d) {
    m.opacity_map = texture_map(map_d, false);
    if (!m.opacity_map) return;
    m.mask = true;
    const TexelImage& img = *mesh_.textures[m.opacity_map->texture].image;
    bool alpha = false;
    for (std::size_t k = 3; k < img.rgba.size() && !alpha; k += 4)
      alpha = img.rgba16.empty() ? img.rgba[k] != 255 : img.rgba16[k] != 65535;
    m.opacity_channel = alpha ? 3 : 0;
  }

  // A map statement's texture (its image read once per file and encoding); nothing, with a
  // warning, when the image cannot be read, as a missing MTL file is.
  std::optional<TextureMap> texture_map(const std::optional<MtlMap>& m, bool srgb) {
    if (!m) return std::nullopt;
    const auto [at, fresh] = textures_.try_emplace({m->file, srgb, m->clamp}, static_cast<std::uint32_t>(mesh_.textures.size()));
    if (fresh) {
      Texture t;
      t.name = m->file;
      t.srgb = srgb;
      t.wrap_s = t.wrap_t = m->clamp ? Texture::Wrap::ClampToEdge : Texture::Wrap::Repeat;
      try {
        t.image = detail::read_texel_image(m->file, m->where);
      } catch (const SceneError& e) {
        mesh_.warnings.push_back({m->where, std::string(e.what()) + "; the colour alone is used"});
      }
      mesh_.textures.push_back(std::move(t));
    }
    if (!mesh_.textures[at->second].image) return std::nullopt;
    TextureMap map;
    map.texture = at->second;
    // -s and -o act on (u, v) with v up; in (s, t) = (u, 1 - v): s' = su s + ou,
    // t' = 1 - (sv (1 - t) + ov) = sv t + (1 - sv - ov).
    map.transform = {m->scale[0], 0, m->offset[0], 0, m->scale[1], 1 - m->scale[1] - m->offset[1]};
    return map;
  }

  // The texture coordinates of triangle t's corners, cut from face f (polygon: its vertices).
  std::array<TexCoord, 3> corner_texcoords(const RawFace& f, const std::vector<std::uint32_t>& polygon,
                                           const std::array<std::uint32_t, 3>& t) {
    std::array<TexCoord, 3> st{};
    for (std::size_t k = 0; k < 3; ++k)
      for (std::size_t c = 0; c < polygon.size(); ++c) {
        if (polygon[c] != t[k]) continue;
        const long long idx = f.uv[c];
        if (idx > static_cast<long long>(texcoords_.size()) && bad_texcoords_++ == 0)
          first_bad_texcoord_ = "texture coordinate index " + std::to_string(idx) + " out of range (" +
                                std::to_string(texcoords_.size()) + ") at line " + std::to_string(f.line);
        if (idx > 0 && idx <= static_cast<long long>(texcoords_.size())) st[k] = texcoords_[static_cast<std::size_t>(idx - 1)];
        break;
      }
    return st;
  }

  // Indices in range (forward references allowed), then triangulation; a triangle's corner
  // normals are those its face gave its vertices (none unless every corner has one).
  void triangulate() {
    const auto nv = static_cast<long long>(mesh_.vertices.size());
    const auto nn = static_cast<long long>(normals_.size());
    detail::PolygonCutter cutter;
    std::vector<std::uint32_t> polygon;
    for (const RawFace& f : faces_) {
      polygon.clear();
      for (long long idx : f.index) {
        if (idx > nv)
          throw invalid({path_, f.line},
                        "vertex index " + std::to_string(idx) + " out of range (" + std::to_string(nv) + " vertices)");
        polygon.push_back(static_cast<std::uint32_t>(idx - 1));
      }
      bool normals = !normals_.empty();
      for (long long idx : f.normal) {
        if (idx > nn && bad_normals_++ == 0)
          first_bad_normal_ = "normal index " + std::to_string(idx) + " out of range (" + std::to_string(nn) +
                              " normals) at line " + std::to_string(f.line);
        normals = normals && idx > 0 && idx <= nn;
      }
      for (const auto& t : cutter.cut(mesh_.vertices, polygon, {path_, f.line}, mesh_)) {
        mesh_.triangles.push_back(t);
        mesh_.triangle_material.push_back(f.material);
        if (!mesh_.groups.empty()) mesh_.triangle_group.push_back(f.group);
        if (!texcoords_.empty()) corner_texcoords_.push_back(corner_texcoords(f, polygon, t));
        if (normals_.empty()) continue;
        std::array<Vec3, 3> corner{};
        for (std::size_t k = 0; k < 3 && normals; ++k)
          for (std::size_t c = 0; c < polygon.size(); ++c)
            if (polygon[c] == t[k]) {
              corner[k] = normals_[static_cast<std::size_t>(f.normal[c] - 1)];
              break;
            }
        mesh_.corner_normals.push_back(corner);
      }
    }
    cutter.warn(mesh_);
    if (!texcoords_.empty()) mesh_.texcoords.push_back(std::move(corner_texcoords_));
    if (bad_texcoords_)
      mesh_.warnings.push_back({{path_, 0},
                                std::to_string(bad_texcoords_) +
                                    " face corner(s) name a texture coordinate the file does not have (first: " +
                                    first_bad_texcoord_ + "); they get (0, 0)"});
    if (bad_normals_)
      mesh_.warnings.push_back({{path_, 0},
                                std::to_string(bad_normals_) + " face corner(s) name a normal the file does not have (first: " +
                                    first_bad_normal_ + "); those faces get computed normals"});
  }

  std::string path_;
  MeshData mesh_;
  std::map<std::string, MtlEntry> mtl_;
  std::map<std::string, std::uint32_t> material_index_;  // name -> index into mesh_.materials
  std::vector<std::pair<std::string, Location>> used_;   // usemtl names in order, for resolution
  std::vector<RawFace> faces_;
  std::vector<Vec3> normals_;                              // vn, in file order
  std::vector<TexCoord> texcoords_;                        // vt as (s, t), in file order
  std::vector<std::array<TexCoord, 3>> corner_texcoords_;  // per triangle
  std::size_t bad_texcoords_ = 0;
  std::string first_bad_texcoord_;
  std::map<std::tuple<std::string, bool, bool>, std::uint32_t> textures_;  // (file, sRGB, clamp) -> mesh_.textures
  std::size_t bad_normals_ = 0;
  std::string first_bad_normal_;
  std::map<std::string, std::size_t> unknown_;
  std::size_t skipped_elements_ = 0, short_faces_ = 0;
  Location first_short_;
  std::uint32_t current_ = 0;
  std::uint32_t group_ = kNoGroup;
  std::string object_;
  std::map<std::string, std::uint32_t> group_index_;
  std::vector<std::string_view> tok_;
};

}  // namespace

MeshData read_obj(const std::string& path) { return ObjReader(path).read(); }

}  // namespace qmcrad::scene
