// glTF 2.0 (.gltf with external or embedded buffers, and .glb), through tinygltf: it parses
// the JSON, resolves buffers and decodes images; the geometry, the transforms and the
// materials' meaning are read here, where every problem can be named by its JSON pointer
// (/meshes/2/primitives/0/indices), the way the Khronos validator names them. glTF has no
// lines worth naming: a .glb is binary, and exporters write a .gltf's JSON on one line.
//
// Why tinygltf and not assimp (docs/DEPENDENCIES.md): assimp converts glTF into its own
// scene model, which has no place for KHR_materials_emissive_strength's scale or for the
// spec's material defaults, so what a file means would reach us through a second
// interpretation; tinygltf hands over the document as written.

#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <numbers>
#include <cstdio>
#include <optional>
#include <set>

#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/photometry.hpp"
#include "../text.hpp"
#include "glb.hpp"
#include "gltf_draco.hpp"
#include "texels.hpp"

namespace qmcrad::scene {

using detail::invalid;
using detail::unreadable;

namespace {

// A column-major 4 x 4 matrix, as glTF writes them.
using Mat4 = std::array<double, 16>;

constexpr Mat4 kIdentity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 c{};
  for (std::size_t col = 0; col < 4; ++col)
    for (std::size_t row = 0; row < 4; ++row) {
      double s = 0;
      for (std::size_t k = 0; k < 4; ++k) s += a[k * 4 + row] * b[col * 4 + k];
      c[col * 4 + row] = s;
    }
  return c;
}

Vec3 transform_point(const Mat4& m, const Vec3& p) {
  return {m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12], m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
          m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14]};
}

Vec3 transform_direction(const Mat4& m, const Vec3& d) {
  return {m[0] * d.x + m[4] * d.y + m[8] * d.z, m[1] * d.x + m[5] * d.y + m[9] * d.z, m[2] * d.x + m[6] * d.y + m[10] * d.z};
}

double determinant3(const Mat4& m) {
  return m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) + m[8] * (m[1] * m[6] - m[5] * m[2]);
}

// The inverse transpose of the upper 3 x 3 (normals), as a Mat4 without translation; the
// scale does not matter, normals are normalised after.
Mat4 normal_matrix(const Mat4& m) {
  // Cofactors: the inverse transpose up to the determinant's factor.
  Mat4 n = kIdentity;
  n[0] = m[5] * m[10] - m[6] * m[9];
  n[1] = m[6] * m[8] - m[4] * m[10];
  n[2] = m[4] * m[9] - m[5] * m[8];
  n[4] = m[2] * m[9] - m[1] * m[10];
  n[5] = m[0] * m[10] - m[2] * m[8];
  n[6] = m[1] * m[8] - m[0] * m[9];
  n[8] = m[1] * m[6] - m[2] * m[5];
  n[9] = m[2] * m[4] - m[0] * m[6];
  n[10] = m[0] * m[5] - m[1] * m[4];
  if (determinant3(m) < 0)
    for (double& v : n) v = -v;
  return n;
}

std::string pointer(const std::string& array, int index) { return "/" + array + "/" + std::to_string(index); }

// The geometry compression qmcrad does not decode (Draco it does: gltf_draco.cpp), whose
// accessors mean nothing without its decoder.
bool is_compression(const std::string& e) { return e == "EXT_meshopt_compression"; }

// The refusal of a required extension that qmcrad does not read, with a hint true of it.
std::string required_extension_error(const std::string& e) {
  std::string hint = "remove the requirement, or what the extension adds, with a glTF editor";
  if (is_compression(e)) hint = "its meshes are compressed: write it uncompressed with a tool that decodes " + e + " first";
  return "/extensionsRequired: the file requires " + e + ", which qmcrad does not read (" + hint + ")";
}

// The JSON of a .gltf, or of a .glb's first chunk (null when it is not JSON).
nlohmann::json document(const std::string& content, bool binary) {
  std::string_view text = content;
  if (binary) {
    const auto chunks = detail::glb_chunks(content);
    if (!chunks) return nullptr;
    text = chunks->json;
  }
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  return doc.is_object() ? doc : nlohmann::json(nullptr);
}

// When tinygltf refuses a file, the reason a user can act on, named by its JSON pointer:
// a required compression (meshopt's accessors have no buffer view, which tinygltf 2.7
// calls "invalid bufferView"), or a buffer whose file is not there (tinygltf's "File not
// found" names the file, not which buffer wants it).
// The refusal: invalid (a file's own fault) or unreadable (a file it names is missing).
std::optional<SceneError> refusal_reason(const std::string& content, bool binary, const std::string& dir,
                                         const std::string& path) {
  const nlohmann::json doc = document(content, binary);
  if (!doc.is_object()) return std::nullopt;
  if (doc.contains("extensionsRequired") && doc["extensionsRequired"].is_array())
    for (const auto& e : doc["extensionsRequired"])
      if (e.is_string() && is_compression(e.get<std::string>()))
        return invalid({path, 0}, required_extension_error(e.get<std::string>()));
  if (doc.contains("buffers") && doc["buffers"].is_array())
    for (std::size_t k = 0; k < doc["buffers"].size(); ++k) {
      const nlohmann::json& b = doc["buffers"][k];
      if (!b.is_object() || !b.contains("uri") || !b["uri"].is_string()) continue;
      const std::string uri = b["uri"].get<std::string>();
      if (uri.compare(0, 5, "data:") == 0) continue;
      const std::string file = detail::join_path(dir, uri);
      std::error_code ec;
      if (!std::filesystem::exists(file, ec))
        return unreadable({path, 0}, "/buffers/" + std::to_string(k) + ": its file '" + uri + "' is not there (" + file + ")");
    }
  return std::nullopt;
}

class Reader {
 public:
  Reader(const std::string& path, tinygltf::Model& model)
      : path_(path), model_(model), quantized_(std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(),
                                                         "KHR_mesh_quantization") != model.extensionsUsed.end()) {}

  MeshData read() {
    check_required_extensions();
    read_materials();
    const std::vector<int> roots = scene_roots();
    std::vector<int> stack;  // the nodes on the way down: a node that is its own ancestor is an error
    for (int r : roots) visit(r, kIdentity, stack);
    report_skipped();
    return builder_finish();
  }

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw invalid({path_, 0}, where + ": " + what);
  }
  void warn(const std::string& what) { mesh_.warnings.push_back({{path_, 0}, what}); }
  // A material's warnings wait until some triangle uses it: files carry unused materials.
  void warn_material(const std::string& what) { material_warnings_.back().push_back(what); }

  void check_required_extensions() {
    // Geometry compression and quantisation change what the accessors hold; refuse them
    // by name rather than read numbers that mean something else.
    static const std::set<std::string> known{"KHR_materials_emissive_strength", "KHR_texture_transform", "KHR_materials_unlit",
                                             "KHR_lights_punctual", "KHR_mesh_quantization"};
    for (const std::string& e : model_.extensionsRequired) {
      if (known.count(e)) continue;
      throw invalid({path_, 0}, required_extension_error(e));
    }
  }

  // A material's texture (a textureInfo at where) as a map: its texture (one per glTF
  // texture and colour encoding), its image (decoded once), its sampler's wrap and filter,
  // its texCoord set and KHR_texture_transform. Nothing, with a warning, when its image was
  // not decoded (an image in a format tinygltf does not decode, a missing file).
  std::optional<TextureMap> texture_map(const tinygltf::TextureInfo& info, bool srgb, const std::string& where,
                                        const std::string& label) {
    if (info.index < 0) return std::nullopt;
    if (info.index >= static_cast<int>(model_.textures.size()))
      fail(where + "/index", "texture " + std::to_string(info.index) + " does not exist");
    const tinygltf::Texture& g = model_.textures[static_cast<std::size_t>(info.index)];
    std::shared_ptr<const TexelImage> img;
    if (g.source >= 0 && g.source < static_cast<int>(model_.images.size())) {
      auto [at, fresh] = images_.try_emplace(g.source);
      if (fresh) {
        const tinygltf::Image& i = model_.images[static_cast<std::size_t>(g.source)];
        at->second = detail::texel_image(i.width, i.height, i.component, i.bits, i.image.data(), i.image.size(), encoded(i));
      }
      img = at->second;
    }
    if (!img) {
      warn_material(label + ": " + where + " (texture " + std::to_string(info.index) +
                    ") has no image qmcrad could decode; the factor alone is used");
      return std::nullopt;
    }
    const auto [at, fresh] = textures_.try_emplace({info.index, srgb}, static_cast<std::uint32_t>(mesh_.textures.size()));
    if (fresh) {
      Texture t;
      t.name = pointer("textures", info.index);
      t.image = img;
      t.srgb = srgb;
      if (g.sampler >= 0 && g.sampler < static_cast<int>(model_.samplers.size())) {
        const tinygltf::Sampler& sm = model_.samplers[static_cast<std::size_t>(g.sampler)];
        auto wrap = [](int mode) {
          return mode == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE     ? Texture::Wrap::ClampToEdge
                 : mode == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT ? Texture::Wrap::MirroredRepeat
                                                                 : Texture::Wrap::Repeat;
        };
        t.wrap_s = wrap(sm.wrapS);
        t.wrap_t = wrap(sm.wrapT);
        if (sm.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST) t.filter = Texture::Filter::Nearest;
      }
      mesh_.textures.push_back(std::move(t));
    }
    TextureMap map;
    map.texture = at->second;
    map.texcoord = static_cast<std::uint32_t>(std::max(info.texCoord, 0));
    if (auto e = info.extensions.find("KHR_texture_transform"); e != info.extensions.end()) {
      const tinygltf::Value& v = e->second;
      auto pair = [&](const char* key, TexCoord fallback) {
        const tinygltf::Value& a = v.Get(key);
        if (!a.IsArray()) return fallback;
        if (a.ArrayLen() != 2 || !a.Get(0).IsNumber() || !a.Get(1).IsNumber())
          fail(where + "/extensions/KHR_texture_transform/" + key, "needs two numbers");
        return TexCoord{a.Get(0).GetNumberAsDouble(), a.Get(1).GetNumberAsDouble()};
      };
      const TexCoord offset = pair("offset", {0, 0}), scale = pair("scale", {1, 1});
      const double rotation = v.Get("rotation").IsNumber() ? v.Get("rotation").GetNumberAsDouble() : 0.0;
      if (!std::isfinite(offset[0] + offset[1] + scale[0] + scale[1] + rotation))
        fail(where + "/extensions/KHR_texture_transform", "a non-finite offset, rotation or scale");
      map.transform = texture_transform(offset, rotation, scale);
      if (v.Get("texCoord").IsInt()) map.texcoord = static_cast<std::uint32_t>(std::max(v.Get("texCoord").GetNumberAsInt(), 0));
    }
    // A set no primitive could have (glTF has TEXCOORD_n for small n) is the file's error.
    constexpr std::uint32_t kMaxSets = 8;
    if (map.texcoord >= kMaxSets)
      fail(where + "/texCoord", "texture coordinate set " + std::to_string(map.texcoord) + " is out of range");
    texcoord_sets_ = std::max(texcoord_sets_, map.texcoord + 1);
    return map;
  }

  // alphaMode (glTF 3.9.4): MASK cuts the surface out where the base colour's alpha
  // (baseColorFactor's times the texture's) is below alphaCutoff. BLEND is read as MASK at
  // 0.5, with a warning: radiosity's surfaces are there or not (coverage would need a
  // random choice per ray). OPAQUE ignores alpha.
  void read_alpha(const tinygltf::Material& g, const std::optional<TextureMap>& base_map, const std::string& where,
                  const std::string& label, Material& m) {
    if (g.alphaMode == "OPAQUE" || g.alphaMode.empty()) return;
    if (g.alphaMode != "MASK" && g.alphaMode != "BLEND")
      fail(where + "/alphaMode", "alphaMode '" + g.alphaMode + "' is none of OPAQUE, MASK, BLEND");
    m.mask = true;
    m.opacity = g.pbrMetallicRoughness.baseColorFactor.size() > 3 ? g.pbrMetallicRoughness.baseColorFactor[3] : 1.0;
    m.alpha_cutoff = g.alphaMode == "MASK" ? g.alphaCutoff : 0.5;
    if (!std::isfinite(m.alpha_cutoff) || m.alpha_cutoff < 0)
      fail(where + "/alphaCutoff", "alphaCutoff " + std::to_string(m.alpha_cutoff) + " must be a number >= 0");
    m.opacity_map = base_map;
    m.opacity_channel = 3;
    if (g.alphaMode == "BLEND")
      warn_material(label +
                    ": alphaMode BLEND is read as MASK with alphaCutoff 0.5 (a surface is there or not; "
                    "partial coverage is not modelled)");
  }

  // An image's own bytes, for writers that embed it again: its buffer view's, or its
  // file's (a data URI's are left to be encoded again).
  std::string encoded(const tinygltf::Image& i) const {
    if (i.bufferView >= 0 && i.bufferView < static_cast<int>(model_.bufferViews.size())) {
      const tinygltf::BufferView& v = model_.bufferViews[static_cast<std::size_t>(i.bufferView)];
      if (v.buffer < 0 || v.buffer >= static_cast<int>(model_.buffers.size())) return {};
      const std::vector<unsigned char>& b = model_.buffers[static_cast<std::size_t>(v.buffer)].data;
      if (v.byteOffset > b.size() || v.byteLength > b.size() - v.byteOffset) return {};
      return std::string(reinterpret_cast<const char*>(b.data() + v.byteOffset), v.byteLength);
    }
    if (i.uri.empty() || i.uri.compare(0, 5, "data:") == 0) return {};
    try {
      return detail::read_file(detail::join_path(detail::directory_of(path_), i.uri));
    } catch (const SceneError&) {
      return {};
    }
  }

  static std::string triple(const Color& c) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.3g, %.3g, %.3g)", c.r, c.g, c.b);
    return buf;
  }

  // glTF materials as radiosity materials (import.hpp says the rules).
  void read_materials() {
    mesh_.materials.push_back(default_material());
    mesh_.materials.back().name.clear();
    mesh_.material_defined.push_back(0);
    for (std::size_t k = 0; k < model_.materials.size(); ++k) {
      const tinygltf::Material& g = model_.materials[k];
      const std::string where = pointer("materials", static_cast<int>(k));
      Material m;
      m.name = g.name.empty() ? "material" + std::to_string(k) : g.name;
      const std::string label = "material '" + m.name + "' (" + where + ")";
      material_warnings_.emplace_back();
      const auto& base = g.pbrMetallicRoughness.baseColorFactor;
      if (base.size() < 3) fail(where, "baseColorFactor needs 4 values");
      Color colour{base[0], base[1], base[2]};
      if (std::min({colour.r, colour.g, colour.b}) < 0 || !std::isfinite(colour.sum()))
        fail(where + "/pbrMetallicRoughness/baseColorFactor", "a negative or non-finite base colour " + triple(colour));
      // Texels are sRGB-encoded for base and emissive colours (glTF 3.9.2).
      std::optional<TextureMap> base_map =
          texture_map(g.pbrMetallicRoughness.baseColorTexture, true, where + "/pbrMetallicRoughness/baseColorTexture", label);
      Color emission{0, 0, 0};
      if (g.emissiveFactor.size() >= 3) emission = {g.emissiveFactor[0], g.emissiveFactor[1], g.emissiveFactor[2]};
      if (std::min({emission.r, emission.g, emission.b}) < 0 || !std::isfinite(emission.sum()))
        fail(where + "/emissiveFactor", "a negative or non-finite emissive factor " + triple(emission));
      if (auto e = g.extensions.find("KHR_materials_emissive_strength"); e != g.extensions.end()) {
        const tinygltf::Value& v = e->second.Get("emissiveStrength");
        if (v.IsNumber()) {
          const double s = v.GetNumberAsDouble();
          if (!(s >= 0) || !std::isfinite(s))
            fail(where + "/extensions/KHR_materials_emissive_strength",
                 "emissiveStrength " + std::to_string(s) + " must be >= 0");
          emission = emission * s;
        }
      }
      if (emission.max() > 0) m.emission_map = texture_map(g.emissiveTexture, true, where + "/emissiveTexture", label);
      m.emission = emission;
      if (m.emits() && g.doubleSided)
        warn_material(label +
                      " emits and is doubleSided: it emits on both sides, as glTF viewers and Blender show it (a scene "
                      "file's two_sided = false makes the mesh one-sided; in Blender, Backface Culling)");
      for (const auto& [name, value] : g.extensions) {
        (void)value;
        // The specular lobe of a dielectric (its strength, colour, index): radiosity keeps
        // the diffuse part, as it does of every glTF material; Blender writes these always.
        if (name == "KHR_materials_emissive_strength" || name == "KHR_materials_ior" || name == "KHR_materials_specular")
          continue;
        warn_material(label + ": " + name + " is not modelled (radiosity has diffuse surfaces and perfect mirrors); ignored");
      }
      const double metal = g.pbrMetallicRoughness.metallicFactor, rough = g.pbrMetallicRoughness.roughnessFactor;
      // A mirror: a smooth metal (glTF's specular reflectance of a metal is its base colour).
      // Below these it is rough or a dielectric, whose diffuse part is what radiosity keeps.
      constexpr double kMirrorMetal = 0.99, kMirrorRough = 0.01;
      const bool mirror =
          metal >= kMirrorMetal && rough <= kMirrorRough && g.pbrMetallicRoughness.metallicRoughnessTexture.index < 0;
      if (mirror && m.emits()) {
        warn_material(label + " is both a mirror (metallic, roughness 0) and an emitter; it is taken as a diffuse emitter");
      } else if (mirror) {
        m.kind = MaterialKind::Mirror;
        m.emission_map.reset();
        if (base_map)
          warn_material(label + ": a mirror's baseColorTexture is not modelled; its baseColorFactor is its reflectance");
        m.reflectance = {std::min(colour.r, 1.0), std::min(colour.g, 1.0), std::min(colour.b, 1.0)};
        mesh_.materials.push_back(m);
        mesh_.material_defined.push_back(1);
        continue;
      } else if (metal > 0) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      ": metallic %.3g, roughness %.3g is not a mirror (metallic >= %.2f and roughness <= %.2f are); ", metal,
                      rough, kMirrorMetal, kMirrorRough);
        warn_material(label + buf + "taken as diffuse with its base colour" +
                      (g.pbrMetallicRoughness.metallicFactor == 1 && g.pbrMetallicRoughness.roughnessFactor == 1
                           ? " (glTF's defaults are metallic 1, roughness 1: the file gives neither)"
                           : ""));
      }
      read_alpha(g, base_map, where, label, m);
      m.reflectance = colour;
      m.reflectance_map = base_map;
      if (base_map) {
        // The product with the texture is held below 1 where it is looked up
        // (Scene::reflectance_at); the factor itself is at most 1 (glTF 5.19).
        m.reflectance = {std::min(colour.r, 1.0), std::min(colour.g, 1.0), std::min(colour.b, 1.0)};
      } else if (m.reflectance.max() >= 1) {
        constexpr double kMax = 0.999;  // as the MTL reader's Kd 1: the series needs rho < 1
        warn_material(label + ": base colour " + triple(colour) + " >= 1 is clamped to 0.999; " + detail::kWhiteHint +
                      ", e.g. baseColorFactor 0.8");
        m.reflectance = {std::min(colour.r, kMax), std::min(colour.g, kMax), std::min(colour.b, kMax)};
      }
      mesh_.materials.push_back(m);
      mesh_.material_defined.push_back(1);
    }
    double_sided_.resize(model_.materials.size());
    for (std::size_t k = 0; k < model_.materials.size(); ++k) double_sided_[k] = model_.materials[k].doubleSided ? 1 : 0;
  }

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

  Mat4 local_matrix(const tinygltf::Node& n, const std::string& where) const {
    if (n.matrix.size() == 16) {
      Mat4 m{};
      std::copy(n.matrix.begin(), n.matrix.end(), m.begin());
      return m;
    }
    if (!n.matrix.empty()) fail(where + "/matrix", "a matrix needs 16 values, not " + std::to_string(n.matrix.size()));
    Mat4 t = kIdentity;
    if (n.translation.size() == 3) t[12] = n.translation[0], t[13] = n.translation[1], t[14] = n.translation[2];
    Mat4 r = kIdentity;
    if (n.rotation.size() == 4) {
      double x = n.rotation[0], y = n.rotation[1], z = n.rotation[2], w = n.rotation[3];
      const double len = std::sqrt(x * x + y * y + z * z + w * w);
      if (!(len > 0) || !std::isfinite(len)) fail(where + "/rotation", "the rotation quaternion is zero or not finite");
      x /= len, y /= len, z /= len, w /= len;  // exporters write 7 digits: a unit quaternion to ~1e-7
      r[0] = 1 - 2 * (y * y + z * z), r[1] = 2 * (x * y + z * w), r[2] = 2 * (x * z - y * w);
      r[4] = 2 * (x * y - z * w), r[5] = 1 - 2 * (x * x + z * z), r[6] = 2 * (y * z + x * w);
      r[8] = 2 * (x * z + y * w), r[9] = 2 * (y * z - x * w), r[10] = 1 - 2 * (x * x + y * y);
    }
    Mat4 s = kIdentity;
    if (n.scale.size() == 3) s[0] = n.scale[0], s[5] = n.scale[1], s[10] = n.scale[2];
    return multiply(t, multiply(r, s));
  }

  void visit(int index, const Mat4& parent, std::vector<int>& stack) {
    const std::string where = pointer("nodes", index);
    if (index < 0 || index >= static_cast<int>(model_.nodes.size())) fail(where, "the node does not exist");
    if (std::find(stack.begin(), stack.end(), index) != stack.end()) fail(where, "the node is its own ancestor (a cycle)");
    const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(index)];
    const Mat4 world = multiply(parent, local_matrix(node, where));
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
    if (node.camera >= 0) add_camera(node.camera, world, where);
    if (auto e = node.extensions.find("KHR_lights_punctual"); e != node.extensions.end()) {
      const tinygltf::Value& light = e->second.Get("light");
      if (!light.IsInt() && !light.IsNumber()) fail(where + "/extensions/KHR_lights_punctual", "its light is not an index");
      add_light(light.IsInt() ? light.Get<int>() : static_cast<int>(light.Get<double>()), world, where);
    }
    stack.push_back(index);
    for (int c : node.children) visit(c, world, stack);
    stack.pop_back();
  }

  // An accessor's elements as doubles (components of each), checked against its buffer:
  // its buffer view's elements (zeros without one, glTF 3.6.2.3), then its sparse
  // substitutions (3.6.2.3). Integer components are read as they are or, for a normalized
  // accessor, mapped to [0, 1] or [-1, 1] (3.11); positions and normals other than floats
  // need KHR_mesh_quantization, whose node transforms then dequantise them.
  // What an accessor is read for: its component types differ (check_component_type).
  enum class Role { Indices, Position, Normal, TexCoord };

  std::vector<double> read_accessor(int index, int want_type, const std::string& where, Role role) const {
    if (index < 0 || index >= static_cast<int>(model_.accessors.size()))
      fail(where, "accessor " + std::to_string(index) + " does not exist");
    const std::string at = pointer("accessors", index);
    const tinygltf::Accessor& a = model_.accessors[static_cast<std::size_t>(index)];
    if (a.type != want_type)
      fail(at, std::string("type ") +
                   (a.type == TINYGLTF_TYPE_SCALAR ? "SCALAR"
                    : a.type == TINYGLTF_TYPE_VEC2 ? "VEC2"
                    : a.type == TINYGLTF_TYPE_VEC3 ? "VEC3"
                    : a.type == TINYGLTF_TYPE_VEC4 ? "VEC4"
                                                   : "other") +
                   " where " +
                   (want_type == TINYGLTF_TYPE_SCALAR ? "SCALAR"
                    : want_type == TINYGLTF_TYPE_VEC2 ? "VEC2"
                                                      : "VEC3") +
                   " is needed (" + where + ")");
    check_component_type(a, at, where, role);
    const auto comps = static_cast<std::size_t>(tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type)));
    std::vector<double> out(a.count * comps, 0.0);
    if (a.bufferView >= 0 && a.count > 0) {
      if (a.bufferView >= static_cast<int>(model_.bufferViews.size()))
        fail(at, "bufferView " + std::to_string(a.bufferView) + " does not exist");
      const int stride = a.ByteStride(model_.bufferViews[static_cast<std::size_t>(a.bufferView)]);
      if (stride <= 0) fail(at, "its byte stride is invalid");
      const Elements e{a.bufferView,    a.byteOffset, static_cast<std::size_t>(stride), a.count, comps,
                       a.componentType, a.normalized};
      read_elements(e, at, "elements", out.data());
    }
    if (a.sparse.isSparse) apply_sparse(a, at, comps, out);
    return out;
  }

  static const char* component_name(int type) {
    switch (type) {
      case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
      case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
      case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
      default: return "unknown";
    }
  }
  static bool unsigned_integer(int type) {
    return type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
           type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  }

  // Indices: unsigned integers. Positions and normals: floats, or with KHR_mesh_quantization
  // (declared in extensionsUsed) 8- or 16-bit integers, normals normalized signed ones.
  void check_component_type(const tinygltf::Accessor& a, const std::string& at, const std::string& where, Role role) const {
    const int t = a.componentType;
    const std::string named = std::to_string(t) + " (" + component_name(t) + ")";
    if (role == Role::Indices) {
      if (!unsigned_integer(t)) fail(at, "indices must be unsigned bytes, shorts or ints (componentType " + named + ")");
      return;
    }
    if (t == TINYGLTF_COMPONENT_TYPE_FLOAT) return;
    // Texture coordinates may also be normalized unsigned bytes or shorts (glTF 3.7.2.1).
    if (role == Role::TexCoord && a.normalized &&
        (t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT))
      return;
    const bool small = t == TINYGLTF_COMPONENT_TYPE_BYTE || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                       t == TINYGLTF_COMPONENT_TYPE_SHORT || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    if (!small) fail(at, "componentType " + named + " where FLOAT (5126) is needed (" + where + ")");
    if (!quantized_)
      fail(at, "componentType " + named + " where FLOAT (5126) is needed (" + where +
                   "): integer positions and normals need KHR_mesh_quantization, which the file does not declare in "
                   "extensionsUsed");
    if (role == Role::Normal && (!a.normalized || (t != TINYGLTF_COMPONENT_TYPE_BYTE && t != TINYGLTF_COMPONENT_TYPE_SHORT)))
      fail(at, "componentType " + named + (a.normalized ? "" : ", not normalized,") + " for " + where +
                   ": KHR_mesh_quantization allows normalized BYTE or SHORT normals");
  }

  // count elements of comps components each, element k at byte offset + k stride of
  // buffer view `view`: checked against the view and its buffer, floats checked finite.
  struct Elements {
    int view;
    std::size_t offset, stride, count, comps;
    int type;
    bool normalized;
  };
  void read_elements(const Elements& e, const std::string& at, const std::string& what, double* out) const {
    if (e.view < 0 || e.view >= static_cast<int>(model_.bufferViews.size()))
      fail(at, "bufferView " + std::to_string(e.view) + " does not exist");
    const tinygltf::BufferView& v = model_.bufferViews[static_cast<std::size_t>(e.view)];
    if (v.buffer < 0 || v.buffer >= static_cast<int>(model_.buffers.size()))
      fail(pointer("bufferViews", e.view), "buffer " + std::to_string(v.buffer) + " does not exist");
    const std::vector<unsigned char>& data = model_.buffers[static_cast<std::size_t>(v.buffer)].data;
    const auto size = static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(e.type)));
    // The last byte read, in the view and in the buffer (unsigned arithmetic: no overflow
    // for counts below 2^40 and strides below 256).
    const std::size_t last = e.offset + (e.count - 1) * e.stride + e.comps * size;
    if (last > v.byteLength)
      fail(at, "its " + std::to_string(e.count) + " " + what + " run past the end of bufferView " + std::to_string(e.view) +
                   " (" + std::to_string(last) + " > " + std::to_string(v.byteLength) + " bytes)");
    if (v.byteOffset + v.byteLength > data.size())
      fail(pointer("bufferViews", e.view), "it runs past the end of buffer " + std::to_string(v.buffer) + " (" +
                                               std::to_string(v.byteOffset + v.byteLength) + " > " + std::to_string(data.size()) +
                                               " bytes; a truncated or missing .bin?)");
    const unsigned char* base = data.data() + v.byteOffset + e.offset;
    for (std::size_t k = 0; k < e.count; ++k)
      for (std::size_t c = 0; c < e.comps; ++c) {
        const double value = component(base + k * e.stride + c * size, e.type, e.normalized);
        if (!std::isfinite(value)) fail(at, "element " + std::to_string(k) + " is not finite");
        out[k * e.comps + c] = value;
      }
  }

  // One component: an integer as it is or normalized (glTF 3.11: unsigned c / (2^n - 1),
  // signed max(c / (2^(n-1) - 1), -1)), or a float.
  static double component(const unsigned char* p, int type, bool normalized) {
    auto get = [p](auto v) {
      std::memcpy(&v, p, sizeof v);
      return v;
    };
    switch (type) {
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const double c = get(std::int8_t{});
        return normalized ? std::max(c / 127.0, -1.0) : c;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : p[0];
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        const double c = get(std::int16_t{});
        return normalized ? std::max(c / 32767.0, -1.0) : c;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        const double c = get(std::uint16_t{});
        return normalized ? c / 65535.0 : c;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return get(std::uint32_t{});
      default: return static_cast<double>(get(float{}));
    }
  }

  // The sparse substitutions: count strictly increasing indices below the accessor's count,
  // and as many tightly packed elements of the accessor's type.
  void apply_sparse(const tinygltf::Accessor& a, const std::string& at, std::size_t comps, std::vector<double>& out) const {
    const std::string sat = at + "/sparse";
    const auto& s = a.sparse;
    if (s.count < 1 || static_cast<std::size_t>(s.count) > a.count)
      fail(sat, "count " + std::to_string(s.count) + " is not between 1 and the accessor's count " + std::to_string(a.count));
    const auto n = static_cast<std::size_t>(s.count);
    const int it = s.indices.componentType;
    if (!unsigned_integer(it))
      fail(sat + "/indices", std::string("componentType ") + std::to_string(it) + " (" + component_name(it) +
                                 ") where UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT is needed");
    std::vector<double> idx(n);
    const auto isize = static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(it)));
    read_elements({s.indices.bufferView, static_cast<std::size_t>(s.indices.byteOffset), isize, n, 1, it, false},
                  sat + "/indices", "indices", idx.data());
    for (std::size_t k = 0; k < n; ++k) {
      if (idx[k] >= static_cast<double>(a.count))
        fail(sat + "/indices", "index " + std::to_string(static_cast<std::uint64_t>(idx[k])) + " (at " + std::to_string(k) +
                                   ") is not below the accessor's count " + std::to_string(a.count));
      if (k > 0 && idx[k] <= idx[k - 1])
        fail(sat + "/indices", "index " + std::to_string(static_cast<std::uint64_t>(idx[k])) + " (at " + std::to_string(k) +
                                   ") does not increase on the one before it");
    }
    std::vector<double> values(n * comps);
    const auto size = static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType)));
    read_elements({s.values.bufferView, static_cast<std::size_t>(s.values.byteOffset), comps * size, n, comps, a.componentType,
                   a.normalized},
                  sat + "/values", "values", values.data());
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t c = 0; c < comps; ++c) out[static_cast<std::size_t>(idx[k]) * comps + c] = values[k * comps + c];
  }

  // A primitive's texture coordinates of every set a material reads (empty where it lacks
  // one: its corners get zero), count pairs each.
  std::vector<std::vector<double>> read_texcoords(const tinygltf::Primitive& prim, const std::string& where,
                                                  std::size_t count) const {
    std::vector<std::vector<double>> uv(texcoord_sets_);
    for (std::uint32_t k = 0; k < texcoord_sets_; ++k) {
      const std::string name = "TEXCOORD_" + std::to_string(k);
      if (const auto tc = prim.attributes.find(name); tc != prim.attributes.end()) {
        uv[k] = read_accessor(tc->second, TINYGLTF_TYPE_VEC2, where + "/attributes/" + name, Role::TexCoord);
        if (uv[k].size() / 2 != count) fail(where + "/attributes/" + name, name + " and POSITION have different counts");
      }
    }
    return uv;
  }

  // A triangle's corners' texture coordinates (primitive vertices v) in every set.
  void add_texcoords(const std::vector<std::vector<double>>& uv, const std::array<std::uint32_t, 3>& v) {
    for (std::uint32_t k = 0; k < texcoord_sets_; ++k) {
      std::array<TexCoord, 3> st{};
      if (!uv[k].empty())
        for (std::size_t j = 0; j < 3; ++j) st[j] = {uv[k][2 * v[j]], uv[k][2 * v[j] + 1]};
      texcoords_[k].push_back(st);
    }
  }

  void add_mesh(int index, const Mat4& world, const std::string& node_where) {
    if (index >= static_cast<int>(model_.meshes.size())) fail(node_where, "mesh " + std::to_string(index) + " does not exist");
    const tinygltf::Mesh& mesh = model_.meshes[static_cast<std::size_t>(index)];
    const double det = determinant3(world);
    const bool flip = det < 0;  // a mirroring transform turns the winding (glTF 3.7.4)
    if (det == 0) {
      warn(node_where + ": its transform flattens mesh " + std::to_string(index) + " (scale 0); its triangles are skipped");
      return;
    }
    const Mat4 nm = normal_matrix(world);
    // Primitives of one mesh that share a POSITION accessor share their vertices.
    std::map<int, std::uint32_t> first_vertex;
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = mesh.primitives[p];
      const std::string where = pointer("meshes", index) + "/primitives/" + std::to_string(p);
      const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
      if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        if (skipped_primitives_++ == 0) first_skipped_ = where;
        continue;
      }
      const auto pos = prim.attributes.find("POSITION");
      if (pos == prim.attributes.end()) fail(where, "a primitive without POSITION");
      const std::vector<double> xyz =
          read_accessor(pos->second, TINYGLTF_TYPE_VEC3, where + "/attributes/POSITION", Role::Position);
      const std::size_t count = xyz.size() / 3;
      std::vector<double> normals;
      if (const auto nrm = prim.attributes.find("NORMAL"); nrm != prim.attributes.end()) {
        normals = read_accessor(nrm->second, TINYGLTF_TYPE_VEC3, where + "/attributes/NORMAL", Role::Normal);
        if (normals.size() != xyz.size()) fail(where + "/attributes/NORMAL", "NORMAL and POSITION have different counts");
      }
      const std::vector<std::vector<double>> uv = read_texcoords(prim, where, count);
      std::vector<std::uint32_t> order;
      if (prim.indices >= 0) {
        const std::vector<double> idx = read_accessor(prim.indices, TINYGLTF_TYPE_SCALAR, where + "/indices", Role::Indices);
        order.reserve(idx.size());
        for (std::size_t k = 0; k < idx.size(); ++k) {
          if (idx[k] >= static_cast<double>(count))
            fail(pointer("accessors", prim.indices),
                 "index " + std::to_string(static_cast<std::uint64_t>(idx[k])) + " (element " + std::to_string(k) +
                     ") is out of range: the primitive has " + std::to_string(count) + " vertices (" + where + ")");
          order.push_back(static_cast<std::uint32_t>(idx[k]));
        }
      } else {
        order.resize(count);
        for (std::size_t k = 0; k < count; ++k) order[k] = static_cast<std::uint32_t>(k);
      }
      std::uint32_t material = 0;
      bool two_sided = false;
      if (prim.material >= 0) {
        if (prim.material >= static_cast<int>(model_.materials.size()))
          fail(where + "/material", "material " + std::to_string(prim.material) + " does not exist");
        material = static_cast<std::uint32_t>(prim.material) + 1;
        two_sided = double_sided_[static_cast<std::size_t>(prim.material)] != 0;
      }
      const auto [at, fresh] = first_vertex.emplace(pos->second, static_cast<std::uint32_t>(mesh_.vertices.size()));
      const std::uint32_t base = at->second;
      if (fresh)
        for (std::size_t k = 0; k < count; ++k)
          mesh_.vertices.push_back(transform_point(world, {xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]}));
      auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        if (a == b || b == c || a == c) {
          ++repeated_;
          return;
        }
        if (flip) std::swap(b, c);
        mesh_.triangles.push_back({base + a, base + b, base + c});
        mesh_.triangle_material.push_back(material);
        mesh_.triangle_two_sided.push_back(two_sided ? 1 : 0);
        mesh_.triangle_group.push_back(group_);
        std::array<Vec3, 3> corner{};
        if (!normals.empty()) {
          const std::array<std::uint32_t, 3> v{a, b, c};
          for (std::size_t j = 0; j < 3; ++j) {
            const Vec3 n = transform_direction(nm, {normals[3 * v[j]], normals[3 * v[j] + 1], normals[3 * v[j] + 2]});
            const double len = length(n);
            corner[j] = len > 0 ? (1 / len) * n : Vec3{0, 0, 0};
          }
          any_normals_ = true;
        }
        corners_.push_back(corner);
        add_texcoords(uv, {a, b, c});
      };
      const std::size_t n = order.size();
      if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (n % 3)
          warn(where + ": " + std::to_string(n) + " indices are not a multiple of 3; the last " + std::to_string(n % 3) +
               " are ignored");
        for (std::size_t k = 0; k + 2 < n; k += 3) triangle(order[k], order[k + 1], order[k + 2]);
      } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (std::size_t k = 0; k + 2 < n; ++k)
          k % 2 ? triangle(order[k + 1], order[k], order[k + 2]) : triangle(order[k], order[k + 1], order[k + 2]);
      } else {
        for (std::size_t k = 1; k + 1 < n; ++k) triangle(order[0], order[k], order[k + 1]);
      }
    }
  }

  void add_camera(int index, const Mat4& world, const std::string& node_where) {
    if (index >= static_cast<int>(model_.cameras.size())) fail(node_where, "camera " + std::to_string(index) + " does not exist");
    const tinygltf::Camera& g = model_.cameras[static_cast<std::size_t>(index)];
    const std::string where = pointer("cameras", index);
    if (g.type != "perspective") {
      warn(where + ": an " + g.type + " camera is not read (qmcrad's cameras are pinholes)");
      return;
    }
    Camera c;
    c.name = g.name.empty() ? "camera" + std::to_string(index) : g.name;
    // A camera looks down its node's -z with +y up (glTF 3.10.1).
    c.eye = transform_point(world, {0, 0, 0});
    const Vec3 forward = transform_direction(world, {0, 0, -1});
    c.up = transform_direction(world, {0, 1, 0});
    const double len = length(forward);
    if (!(len > 0)) fail(node_where, "camera '" + c.name + "' has a degenerate transform");
    c.look_at = c.eye + (1 / len) * forward;
    c.fov_y = g.perspective.yfov * 180 / std::numbers::pi;
    // The image: 512 pixels on its longer side, in the camera's aspect ratio (square when
    // the file gives none).
    const double aspect = g.perspective.aspectRatio > 0 ? g.perspective.aspectRatio : 1.0;
    constexpr double kLonger = 512;
    c.width = static_cast<std::uint32_t>(std::lround(aspect >= 1 ? kLonger : kLonger * aspect));
    c.height = static_cast<std::uint32_t>(std::lround(aspect >= 1 ? kLonger / aspect : kLonger));
    c.width = std::max<std::uint32_t>(c.width, 1), c.height = std::max<std::uint32_t>(c.height, 1);
    // qmcrad's own export keeps the image size in the camera's extras.
    const tinygltf::Value &w = g.extras.Get("width"), &h = g.extras.Get("height");
    if (w.IsInt() && h.IsInt() && w.Get<int>() > 0 && h.Get<int>() > 0)
      c.width = static_cast<std::uint32_t>(w.Get<int>()), c.height = static_cast<std::uint32_t>(h.Get<int>());
    for (const Camera& other : mesh_.cameras)
      if (other.name == c.name) c.name += "-" + std::to_string(mesh_.cameras.size());
    validate_camera(c, {path_ + " " + where, 0});
    mesh_.cameras.push_back(c);
  }

  // A KHR_lights_punctual light of a node: point and spot in candela, directional in lux,
  // its colour (linear) the hue; it shines down the node's -z (from its origin).
  void add_light(int index, const Mat4& world, const std::string& node_where) {
    if (index < 0 || index >= static_cast<int>(model_.lights.size()))
      fail(node_where + "/extensions/KHR_lights_punctual", "light " + std::to_string(index) + " does not exist");
    const tinygltf::Light& g = model_.lights[static_cast<std::size_t>(index)];
    const std::string where = "/extensions/KHR_lights_punctual/lights/" + std::to_string(index);
    Light l;
    l.name = g.name.empty() ? "light" + std::to_string(index) : g.name;
    if (g.type == "point")
      l.kind = Light::Kind::Point;
    else if (g.type == "spot")
      l.kind = Light::Kind::Spot;
    else if (g.type == "directional")
      l.kind = Light::Kind::Directional;
    else
      fail(where + "/type", "unknown light type '" + g.type + "' (point, spot or directional)");
    Color colour{1, 1, 1};
    if (g.color.size() == 3) colour = {g.color[0], g.color[1], g.color[2]};
    if (!(colour.r >= 0 && colour.g >= 0 && colour.b >= 0) || !std::isfinite(colour.sum()))
      fail(where + "/color", "the colour must be finite and >= 0");
    if (!(g.intensity >= 0) || !std::isfinite(g.intensity)) fail(where + "/intensity", "the intensity must be finite and >= 0");
    if (!(luma(colour) > 0) || g.intensity == 0) {
      warn(where + ": light '" + l.name + "' gives no light (black or of intensity 0): skipped");
      return;
    }
    const Color hue = (1 / luma(colour)) * colour;
    if (g.range > 0) warn(where + ": light '" + l.name + "': range is ignored (light has no range: it falls off as 1/d^2)");
    l.position = transform_point(world, {0, 0, 0});
    l.direction = transform_direction(world, {0, 0, -1});
    if (!(length(l.direction) > 0)) fail(node_where, "light '" + l.name + "' has a degenerate transform");
    if (l.kind == Light::Kind::Directional) {
      l.irradiance = (g.intensity / kLuminousEfficacy) * hue;
    } else {
      l.intensity = (g.intensity / kLuminousEfficacy) * hue;
      if (l.kind == Light::Kind::Spot) {
        l.inner_cone = g.spot.innerConeAngle, l.outer_cone = g.spot.outerConeAngle;
        // The specification asks inner < outer <= pi / 2; a wider or hard-edged spot (qmcrad's
        // own export of a scene file's) is read as what it says.
        if (!(l.inner_cone >= 0 && l.inner_cone <= l.outer_cone && l.outer_cone > 0 && l.outer_cone <= std::numbers::pi))
          fail(where + "/spot", "its cone angles (inner " + std::to_string(l.inner_cone) + ", outer " +
                                    std::to_string(l.outer_cone) + " radians) need 0 <= inner <= outer <= pi, outer > 0");
      }
    }
    for (const Light& other : mesh_.lights)
      if (other.name == l.name) l.name += "-" + std::to_string(mesh_.lights.size());
    mesh_.lights.push_back(l);
  }

  void report_skipped() {
    std::vector<std::uint8_t> used(mesh_.materials.size(), 0);
    for (std::uint32_t m : mesh_.triangle_material) used[m] = 1;
    for (std::size_t k = 0; k < material_warnings_.size(); ++k)
      if (used[k + 1])
        for (const std::string& w : material_warnings_[k]) warn(w);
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
      texcoords_.resize(texcoord_sets_);
      mesh_.texcoords = std::move(texcoords_);
    }
    mesh_.polygons = mesh_.triangles.size();
    return std::move(mesh_);
  }

  std::string path_;
  tinygltf::Model& model_;
  bool quantized_;  // KHR_mesh_quantization in extensionsUsed: integer positions and normals
  MeshData mesh_;
  std::vector<std::uint8_t> double_sided_;
  std::vector<std::vector<std::string>> material_warnings_;
  std::map<std::string, std::uint32_t> group_index_;
  std::uint32_t group_ = 0;
  std::vector<std::array<Vec3, 3>> corners_;
  bool any_normals_ = false;
  std::map<int, std::shared_ptr<const TexelImage>> images_;  // glTF image -> its texels
  std::map<std::pair<int, bool>, std::uint32_t> textures_;   // (glTF texture, sRGB) -> mesh_.textures
  std::uint32_t texcoord_sets_ = 0;                          // 1 + the largest set a map reads
  std::vector<std::vector<std::array<TexCoord, 3>>> texcoords_ = decltype(texcoords_)(8);  // per set (kMaxSets)
  std::size_t skipped_primitives_ = 0, repeated_ = 0;
  std::string first_skipped_;
};

}  // namespace

MeshData read_gltf(const std::string& path) {
  const std::string content = detail::read_file(path);
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const std::string dir = detail::directory_of(path);
  if (content.size() > 0xffffffffu) throw invalid({path, 0}, "the file is over 4 GiB, more than glTF's 32-bit sizes address");
  const bool binary = content.size() >= 4 && content.compare(0, 4, "glTF") == 0;
  bool ok = false;
  // Draco-compressed primitives are decoded first (tinygltf 2.7 cannot): the same document
  // as a GLB whose accessors hold the decoded geometry.
  const std::optional<std::vector<unsigned char>> decoded = detail::decode_draco(content, binary, dir.empty() ? "." : dir, path);
  if (decoded) {
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn, decoded->data(), static_cast<unsigned int>(decoded->size()),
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
    if (auto reason = refusal_reason(content, binary, dir.empty() ? "." : dir, path)) throw *reason;
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    throw unreadable({path, 0}, "not a readable glTF 2.0 file: " + (err.empty() ? std::string("tinygltf gave no reason") : err));
  }
  MeshData out = Reader(path, model).read();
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
