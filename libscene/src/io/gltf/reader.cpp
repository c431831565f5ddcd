// glTF 2.0 (.gltf with external or embedded buffers, and .glb), through tinygltf: it parses
// the JSON, resolves buffers and decodes images; the geometry, the transforms and the
// materials' meaning are read here (gltf_read.hpp lists the parts), where every problem
// can be named by its JSON pointer. This file holds the scene graph: the scene's nodes and
// their transforms, meshes, primitives and their triangles.
//
// Why tinygltf and not assimp (docs/DEPENDENCIES.md): assimp converts glTF into its own
// scene model, which has no place for KHR_materials_emissive_strength's scale or for the
// spec's material defaults, so what a file means would reach us through a second
// interpretation; tinygltf hands over the document as written.

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>

#include "qmcrad/scene/import.hpp"

#include "../texels.hpp"
#include "accessors.hpp"
#include "document.hpp"
#include "gltf_read.hpp"
#include "materials.hpp"
#include "punctual.hpp"
#include "rewrite.hpp"
#include "transform.hpp"

namespace qmcrad::scene {

using detail::invalid;
using detail::unreadable;

namespace {

using detail::kIdentity;
using detail::Mat4;
using detail::pointer;
using detail::Role;
using namespace detail;  // the reader's parts (io/gltf/)

class Reader {
 public:
  Reader(const std::string& path, tinygltf::Model& model)
      : path_(path), model_(model), r_{path, model,
                                       std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(),
                                                 "KHR_mesh_quantization") != model.extensionsUsed.end(),
                                       mesh_} {}

  MeshData read() {
    detail::check_required_extensions(model_, path_);
    materials_ = detail::read_materials(r_);
    const std::vector<int> roots = scene_roots();
    std::vector<int> stack;  // the nodes on the way down: a node that is its own ancestor is an error
    for (int r : roots) visit(r, kIdentity, stack);
    report_skipped();
    return builder_finish();
  }

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& what) const { r_.fail(where, what); }
  void warn(const std::string& what) const { r_.warn(what); }

  std::vector<int> scene_roots() {
    if (!model_.scenes.empty()) {
      const int s = model_.defaultScene >= 0 ? model_.defaultScene : 0;
      if (s >= static_cast<int>(model_.scenes.size())) fail("/scene", "scene " + std::to_string(s) + " does not exist");
      if (model_.scenes.size() > 1)
        warn("the file has " + std::to_string(model_.scenes.size()) + " scenes; scene " + std::to_string(s) + " ('" +
             model_.scenes[static_cast<std::size_t>(s)].name + "') is read");
      return model_.scenes[static_cast<std::size_t>(s)].nodes;
    }
    // No scene: every node that is nobody's child (glTF 3.5.1 leaves this to the reader).
    std::vector<std::uint8_t> child(model_.nodes.size(), 0);
    for (const tinygltf::Node& n : model_.nodes)
      for (int c : n.children)
        if (c >= 0 && c < static_cast<int>(child.size())) child[static_cast<std::size_t>(c)] = 1;
    std::vector<int> roots;
    for (std::size_t k = 0; k < model_.nodes.size(); ++k)
      if (!child[k]) roots.push_back(static_cast<int>(k));
    return roots;
  }

  void visit(int index, const Mat4& parent, std::vector<int>& stack) {
    const std::string where = pointer("nodes", index);
    if (index < 0 || index >= static_cast<int>(model_.nodes.size())) fail(where, "the node does not exist");
    if (std::find(stack.begin(), stack.end(), index) != stack.end()) fail(where, "the node is its own ancestor (a cycle)");
    const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(index)];
    const Mat4 world = multiply(parent, local_matrix(r_, node, where));
    for (double v : world)
      if (!std::isfinite(v)) fail(where, "its transform is not finite");
    if (node.mesh >= 0) {
      // The node's name names its triangles' surface (else its mesh's, else the node's index).
      std::string name = node.name;
      if (name.empty() && node.mesh < static_cast<int>(model_.meshes.size()))
        name = model_.meshes[static_cast<std::size_t>(node.mesh)].name;
      if (name.empty()) name = "node " + std::to_string(index);
      auto [it, fresh] = group_index_.emplace(name, static_cast<std::uint32_t>(mesh_.groups.size()));
      if (fresh) mesh_.groups.push_back(name);
      group_ = it->second;
      add_mesh(node.mesh, world, where);
    }
    if (node.camera >= 0) add_camera(r_, node.camera, world, where);
    if (auto e = node.extensions.find("KHR_lights_punctual"); e != node.extensions.end()) {
      const tinygltf::Value& light = e->second.Get("light");
      if (!light.IsInt() && !light.IsNumber()) fail(where + "/extensions/KHR_lights_punctual", "its light is not an index");
      add_light(r_, light.IsInt() ? light.Get<int>() : static_cast<int>(light.Get<double>()), world, where);
    }
    if (auto e = node.extensions.find("EXT_lights_ies"); e != node.extensions.end())
      add_ies_light(r_, e->second, world, where, ies_profiles_);
    stack.push_back(index);
    for (int c : node.children) visit(c, world, stack);
    stack.pop_back();
  }

  // A primitive's texture coordinates of every set a material reads (empty where it lacks
  // one: its corners get zero), count pairs each.
  std::vector<std::vector<double>> read_texcoords(const tinygltf::Primitive& prim, const std::string& where,
                                                  std::size_t count) const {
    std::vector<std::vector<double>> uv(materials_.texcoord_sets);
    for (std::uint32_t k = 0; k < materials_.texcoord_sets; ++k) {
      const std::string name = "TEXCOORD_" + std::to_string(k);
      if (const auto tc = prim.attributes.find(name); tc != prim.attributes.end()) {
        uv[k] = read_accessor(r_, tc->second, TINYGLTF_TYPE_VEC2, where + "/attributes/" + name, Role::TexCoord);
        if (uv[k].size() / 2 != count) fail(where + "/attributes/" + name, name + " and POSITION have different counts");
      }
    }
    return uv;
  }

  // A triangle's corners' texture coordinates (primitive vertices v) in every set.
  void add_texcoords(const std::vector<std::vector<double>>& uv, const std::array<std::uint32_t, 3>& v) {
    for (std::uint32_t k = 0; k < materials_.texcoord_sets; ++k) {
      std::array<TexCoord, 3> st{};
      if (!uv[k].empty())
        for (std::size_t j = 0; j < 3; ++j) st[j] = {uv[k][2 * v[j]], uv[k][2 * v[j] + 1]};
      texcoords_[k].push_back(st);
    }
  }

  // Mesh index of a node (world: its transform) appended, primitive by primitive:
  // triangles, triangle strips and fans; points and lines are skipped (counted).
  void add_mesh(int index, const Mat4& world, const std::string& node_where) {
    if (index >= static_cast<int>(model_.meshes.size())) fail(node_where, "mesh " + std::to_string(index) + " does not exist");
    const tinygltf::Mesh& mesh = model_.meshes[static_cast<std::size_t>(index)];
    const double det = determinant3(world);
    if (det == 0) {
      warn(node_where + ": its transform flattens mesh " + std::to_string(index) + " (scale 0); its triangles are skipped");
      return;
    }
    Placement place{world, normal_matrix(world), det < 0, {}};  // a mirroring transform turns the winding (glTF 3.7.4)
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = mesh.primitives[p];
      const std::string where = pointer("meshes", index) + "/primitives/" + std::to_string(p);
      const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
      if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        if (skipped_primitives_++ == 0) first_skipped_ = where;
        continue;
      }
      add_primitive(prim, mode, where, place);
    }
  }

  // How a mesh's primitives are placed: its node's transform, the normals' matrix, whether
  // the winding turns, and per POSITION accessor its first vertex (primitives of one mesh
  // that share one share their vertices).
  struct Placement {
    Mat4 world, normals;
    bool flip;
    std::map<int, std::uint32_t> first_vertex;
  };

  // A primitive's attributes and triangles (its vertex order by mode).
  void add_primitive(const tinygltf::Primitive& prim, int mode, const std::string& where, Placement& place) {
    const auto pos = prim.attributes.find("POSITION");
    if (pos == prim.attributes.end()) fail(where, "a primitive without POSITION");
    const std::vector<double> xyz =
        read_accessor(r_, pos->second, TINYGLTF_TYPE_VEC3, where + "/attributes/POSITION", Role::Position);
    Primitive p;
    p.count = xyz.size() / 3;
    if (const auto nrm = prim.attributes.find("NORMAL"); nrm != prim.attributes.end()) {
      p.normals = read_accessor(r_, nrm->second, TINYGLTF_TYPE_VEC3, where + "/attributes/NORMAL", Role::Normal);
      if (p.normals.size() != xyz.size()) fail(where + "/attributes/NORMAL", "NORMAL and POSITION have different counts");
    }
    p.uv = read_texcoords(prim, where, p.count);
    const std::vector<std::uint32_t> order = vertex_order(prim, where, p.count);
    if (prim.material >= 0) {
      if (prim.material >= static_cast<int>(model_.materials.size()))
        fail(where + "/material", "material " + std::to_string(prim.material) + " does not exist");
      p.material = static_cast<std::uint32_t>(prim.material) + 1;
      p.two_sided = materials_.double_sided[static_cast<std::size_t>(prim.material)] != 0;
    }
    const auto [at, fresh] = place.first_vertex.emplace(pos->second, static_cast<std::uint32_t>(mesh_.vertices.size()));
    p.base = at->second;
    if (fresh)
      for (std::size_t k = 0; k < p.count; ++k)
        mesh_.vertices.push_back(transform_point(place.world, {xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]}));
    const std::size_t n = order.size();
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      if (n % 3)
        warn(where + ": " + std::to_string(n) + " indices are not a multiple of 3; the last " + std::to_string(n % 3) +
             " are ignored");
      for (std::size_t k = 0; k + 2 < n; k += 3) add_triangle(p, place, order[k], order[k + 1], order[k + 2]);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (std::size_t k = 0; k + 2 < n; ++k)
        k % 2 ? add_triangle(p, place, order[k + 1], order[k], order[k + 2])
              : add_triangle(p, place, order[k], order[k + 1], order[k + 2]);
    } else {
      for (std::size_t k = 1; k + 1 < n; ++k) add_triangle(p, place, order[0], order[k], order[k + 1]);
    }
  }

  // What a primitive's triangles take from it.
  struct Primitive {
    std::size_t count = 0;  // vertices
    std::vector<double> normals;
    std::vector<std::vector<double>> uv;   // per texture coordinate set
    std::uint32_t material = 0, base = 0;  // base: its first vertex in the mesh
    bool two_sided = false;
  };

  // The primitive's vertices in the order of its indices (checked below its count), or in
  // their own order without indices.
  std::vector<std::uint32_t> vertex_order(const tinygltf::Primitive& prim, const std::string& where, std::size_t count) const {
    std::vector<std::uint32_t> order;
    if (prim.indices < 0) {
      order.resize(count);
      for (std::size_t k = 0; k < count; ++k) order[k] = static_cast<std::uint32_t>(k);
      return order;
    }
    const std::vector<double> idx = read_accessor(r_, prim.indices, TINYGLTF_TYPE_SCALAR, where + "/indices", Role::Indices);
    order.reserve(idx.size());
    for (std::size_t k = 0; k < idx.size(); ++k) {
      if (idx[k] >= static_cast<double>(count))
        fail(pointer("accessors", prim.indices), "index " + std::to_string(static_cast<std::uint64_t>(idx[k])) + " (element " +
                                                     std::to_string(k) + ") is out of range: the primitive has " +
                                                     std::to_string(count) + " vertices (" + where + ")");
      order.push_back(static_cast<std::uint32_t>(idx[k]));
    }
    return order;
  }

  // Triangle (a, b, c) of primitive p's vertices: its material, side, group, corner
  // normals and texture coordinates; one with a repeated vertex is dropped (counted).
  void add_triangle(const Primitive& p, const Placement& place, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (a == b || b == c || a == c) {
      ++repeated_;
      return;
    }
    if (place.flip) std::swap(b, c);
    mesh_.triangles.push_back({p.base + a, p.base + b, p.base + c});
    mesh_.triangle_material.push_back(p.material);
    mesh_.triangle_two_sided.push_back(p.two_sided ? 1 : 0);
    mesh_.triangle_group.push_back(group_);
    std::array<Vec3, 3> corner{};
    if (!p.normals.empty()) {
      const std::array<std::uint32_t, 3> v{a, b, c};
      for (std::size_t j = 0; j < 3; ++j) {
        const Vec3 n =
            transform_direction(place.normals, {p.normals[3 * v[j]], p.normals[3 * v[j] + 1], p.normals[3 * v[j] + 2]});
        const double len = length(n);
        corner[j] = len > 0 ? (1 / len) * n : Vec3{0, 0, 0};
      }
      any_normals_ = true;
    }
    corners_.push_back(corner);
    add_texcoords(p.uv, {a, b, c});
  }

  void report_skipped() {
    std::vector<std::uint8_t> used(mesh_.materials.size(), 0);
    for (std::uint32_t m : mesh_.triangle_material) used[m] = 1;
    for (std::size_t k = 0; k < materials_.warnings.size(); ++k)
      if (used[k + 1])
        for (const std::string& w : materials_.warnings[k]) warn(w);
    if (skipped_primitives_)
      warn(std::to_string(skipped_primitives_) + " primitive(s) of points or lines are skipped (first: " + first_skipped_ + ")");
    if (repeated_) warn(std::to_string(repeated_) + " triangle(s) with a repeated vertex index are dropped");
    // Blender writes no area lights (glTF has none): a room that had one loses it silently.
    bool emits = false;
    for (const Material& m : mesh_.materials) emits = emits || m.emits();
    if (model_.asset.generator.find("Blender") != std::string::npos && (!mesh_.lights.empty() || !emits))
      warn(
          "made by Blender, whose exporter drops area lights (glTF has none): if the .blend had one, model it as an "
          "emissive mesh or give it in a scene file's [[lights]]");
  }

  MeshData builder_finish() {
    if (mesh_.triangles.empty()) throw invalid({path_, 0}, "no triangles in the file's scene");
    if (any_normals_) mesh_.corner_normals = std::move(corners_);
    if (!mesh_.textures.empty()) {
      texcoords_.resize(materials_.texcoord_sets);
      mesh_.texcoords = std::move(texcoords_);
    }
    mesh_.polygons = mesh_.triangles.size();
    return std::move(mesh_);
  }

  std::string path_;
  const tinygltf::Model& model_;
  MeshData mesh_;
  detail::GltfRead r_;  // path_, model_ and mesh_ for the reader's parts
  detail::GltfMaterials materials_;
  std::map<std::string, std::uint32_t> group_index_;
  detail::IesProfiles ies_profiles_;
  std::uint32_t group_ = 0;
  std::vector<std::array<Vec3, 3>> corners_;
  bool any_normals_ = false;
  std::vector<std::vector<std::array<TexCoord, 3>>> texcoords_ = decltype(texcoords_)(8);  // per set (at most 8)
  std::size_t skipped_primitives_ = 0, repeated_ = 0;
  std::string first_skipped_;
};

}  // namespace

MeshData read_gltf(const std::string& path) {
  const std::string content = detail::read_file(path);
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(detail::load_image_data, nullptr);  // WebP too (EXT_texture_webp)
  tinygltf::Model model;
  std::string err, warn;
  const std::string dir = detail::directory_of(path);
  if (content.size() > 0xffffffffu) throw invalid({path, 0}, "the file is over 4 GiB, more than glTF's 32-bit sizes address");
  if (detail::is_lfs_pointer(content))
    throw unreadable({path, 0}, "the file is a Git LFS pointer, not the glTF (run git lfs pull where it came from)");
  const bool binary = content.size() >= 4 && content.compare(0, 4, "glTF") == 0;
  bool ok = false;
  // What tinygltf 2.7 cannot read as written is rewritten first (rewrite.hpp): the same
  // document as a GLB whose buffer holds the decoded geometry, each buffer at its length.
  const std::optional<detail::Rewritten> rewritten = detail::rewrite_document(content, binary, dir, path);
  if (rewritten) {
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn, rewritten->glb.data(), static_cast<unsigned int>(rewritten->glb.size()),
                                     dir.empty() ? "." : dir);
  } else if (binary) {
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(content.data()),
                                     static_cast<unsigned int>(content.size()), dir.empty() ? "." : dir);
  } else {
    const std::string_view text = detail::require_text(content, path, "glTF");
    ok = loader.LoadASCIIFromString(&model, &err, &warn, text.data(), static_cast<unsigned int>(text.size()),
                                    dir.empty() ? "." : dir);
  }
  if (!ok) {
    if (auto reason = detail::refusal_reason(content, binary, dir, path)) throw *reason;
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    throw unreadable({path, 0}, "not a readable glTF 2.0 file: " + (err.empty() ? std::string("tinygltf gave no reason") : err));
  }
  MeshData out = Reader(path, model).read();
  if (rewritten)
    for (const std::string& w : rewritten->warnings) out.warnings.push_back({{path, 0}, w});
  // tinygltf's own warnings (a missing image, say), one line each.
  for (std::size_t at = 0; at < warn.size();) {
    std::size_t end = warn.find('\n', at);
    if (end == std::string::npos) end = warn.size();
    if (end > at) out.warnings.push_back({{path, 0}, warn.substr(at, end - at)});
    at = end + 1;
  }
  return out;
}

}  // namespace qmcrad::scene
