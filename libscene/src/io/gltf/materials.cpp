// glTF materials as radiosity materials (internal; materials.hpp; import.hpp says the
// rules): a base colour and its texture, an emission and its strength, a smooth metal as a
// mirror, an alpha mode as a cut-out. A material extension the reader reads lands here.

#include "materials.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>

#include "qmcrad/scene/surface.hpp"

#include "../texels.hpp"

namespace qmcrad::scene::detail {

namespace {

class MaterialReader {
 public:
  explicit MaterialReader(const GltfRead& r) : r_(r) {}

  GltfMaterials read() {
    r_.mesh.materials.push_back(default_material());
    r_.mesh.materials.back().name.clear();
    r_.mesh.material_defined.push_back(0);
    for (std::size_t k = 0; k < r_.model.materials.size(); ++k) {
      r_.mesh.materials.push_back(read_material(k));
      r_.mesh.material_defined.push_back(1);
    }
    out_.double_sided.resize(r_.model.materials.size());
    for (std::size_t k = 0; k < r_.model.materials.size(); ++k) out_.double_sided[k] = r_.model.materials[k].doubleSided ? 1 : 0;
    return std::move(out_);
  }

 private:
  // A material's warnings wait until some triangle uses it: files carry unused materials.
  void warn_material(const std::string& what) { out_.warnings.back().push_back(what); }

  // A material's texture (a textureInfo at where) as a map: its texture (one per glTF
  // texture and colour encoding), its image (decoded once), its sampler's wrap and filter,
  // its texCoord set and KHR_texture_transform. Nothing, with a warning, when its image was
  // not decoded (an image in a format tinygltf does not decode, a missing file).
  std::optional<TextureMap> texture_map(const tinygltf::TextureInfo& info, bool srgb, const std::string& where,
                                        const std::string& label) {
    if (info.index < 0) return std::nullopt;
    if (info.index >= static_cast<int>(r_.model.textures.size()))
      r_.fail(where + "/index", "texture " + std::to_string(info.index) + " does not exist");
    const tinygltf::Texture& g = r_.model.textures[static_cast<std::size_t>(info.index)];
    // EXT_texture_webp's image, which the author meant (source is then a fallback, or none).
    int source = g.source;
    if (const auto webp = g.extensions.find("EXT_texture_webp"); webp != g.extensions.end() && webp->second.Get("source").IsInt())
      source = webp->second.Get("source").Get<int>();
    std::shared_ptr<const TexelImage> img;
    if (source >= 0 && source < static_cast<int>(r_.model.images.size())) {
      auto [at, fresh] = images_.try_emplace(source);
      if (fresh) {
        const tinygltf::Image& i = r_.model.images[static_cast<std::size_t>(source)];
        at->second = detail::texel_image(i.width, i.height, i.component, i.bits, i.image.data(), i.image.size(), encoded(i));
      }
      img = at->second;
    }
    if (!img) {
      warn_material(label + ": " + where + " (texture " + std::to_string(info.index) +
                    ") has no image qmcrad could decode; the factor alone is used");
      return std::nullopt;
    }
    const auto [at, fresh] = textures_.try_emplace({info.index, srgb}, static_cast<std::uint32_t>(r_.mesh.textures.size()));
    if (fresh) {
      Texture t;
      t.name = pointer("textures", info.index);
      t.image = img;
      t.srgb = srgb;
      if (g.sampler >= 0 && g.sampler < static_cast<int>(r_.model.samplers.size())) {
        const tinygltf::Sampler& sm = r_.model.samplers[static_cast<std::size_t>(g.sampler)];
        auto wrap = [](int mode) {
          return mode == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE     ? Texture::Wrap::ClampToEdge
                 : mode == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT ? Texture::Wrap::MirroredRepeat
                                                                 : Texture::Wrap::Repeat;
        };
        t.wrap_s = wrap(sm.wrapS);
        t.wrap_t = wrap(sm.wrapT);
        if (sm.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST) t.filter = Texture::Filter::Nearest;
      }
      r_.mesh.textures.push_back(std::move(t));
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
          r_.fail(where + "/extensions/KHR_texture_transform/" + key, "needs two numbers");
        return TexCoord{a.Get(0).GetNumberAsDouble(), a.Get(1).GetNumberAsDouble()};
      };
      const TexCoord offset = pair("offset", {0, 0}), scale = pair("scale", {1, 1});
      const double rotation = v.Get("rotation").IsNumber() ? v.Get("rotation").GetNumberAsDouble() : 0.0;
      if (!std::isfinite(offset[0] + offset[1] + scale[0] + scale[1] + rotation))
        r_.fail(where + "/extensions/KHR_texture_transform", "a non-finite offset, rotation or scale");
      map.transform = texture_transform(offset, rotation, scale);
      if (v.Get("texCoord").IsInt()) map.texcoord = static_cast<std::uint32_t>(std::max(v.Get("texCoord").GetNumberAsInt(), 0));
    }
    // A set no primitive could have (glTF has TEXCOORD_n for small n) is the file's error.
    constexpr std::uint32_t kMaxSets = 8;
    if (map.texcoord >= kMaxSets)
      r_.fail(where + "/texCoord", "texture coordinate set " + std::to_string(map.texcoord) + " is out of range");
    out_.texcoord_sets = std::max(out_.texcoord_sets, map.texcoord + 1);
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
      r_.fail(where + "/alphaMode", "alphaMode '" + g.alphaMode + "' is none of OPAQUE, MASK, BLEND");
    m.mask = true;
    m.opacity = g.pbrMetallicRoughness.baseColorFactor.size() > 3 ? g.pbrMetallicRoughness.baseColorFactor[3] : 1.0;
    m.alpha_cutoff = g.alphaMode == "MASK" ? g.alphaCutoff : 0.5;
    if (!std::isfinite(m.alpha_cutoff) || m.alpha_cutoff < 0)
      r_.fail(where + "/alphaCutoff", "alphaCutoff " + std::to_string(m.alpha_cutoff) + " must be a number >= 0");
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
    if (i.bufferView >= 0 && i.bufferView < static_cast<int>(r_.model.bufferViews.size())) {
      const tinygltf::BufferView& v = r_.model.bufferViews[static_cast<std::size_t>(i.bufferView)];
      if (v.buffer < 0 || v.buffer >= static_cast<int>(r_.model.buffers.size())) return {};
      const std::vector<unsigned char>& b = r_.model.buffers[static_cast<std::size_t>(v.buffer)].data;
      if (v.byteOffset > b.size() || v.byteLength > b.size() - v.byteOffset) return {};
      return std::string(reinterpret_cast<const char*>(b.data() + v.byteOffset), v.byteLength);
    }
    if (i.uri.empty() || i.uri.compare(0, 5, "data:") == 0) return {};
    try {
      return detail::read_file(detail::join_path(detail::directory_of(r_.path), i.uri));
    } catch (const SceneError&) {
      return {};
    }
  }

  static std::string triple(const Color& c) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.3g, %.3g, %.3g)", c.r, c.g, c.b);
    return buf;
  }

  // Material k of the file as a radiosity material: its base colour and texture, its
  // emission, then its surface (a mirror, or diffuse with a cut-out).
  Material read_material(std::size_t k) {
    const tinygltf::Material& g = r_.model.materials[k];
    const std::string where = pointer("materials", static_cast<int>(k));
    Material m;
    m.name = g.name.empty() ? "material" + std::to_string(k) : g.name;
    const std::string label = "material '" + m.name + "' (" + where + ")";
    out_.warnings.emplace_back();
    const auto& base = g.pbrMetallicRoughness.baseColorFactor;
    if (base.size() < 3) r_.fail(where, "baseColorFactor needs 4 values");
    const Color colour{base[0], base[1], base[2]};
    if (std::min({colour.r, colour.g, colour.b}) < 0 || !std::isfinite(colour.sum()))
      r_.fail(where + "/pbrMetallicRoughness/baseColorFactor", "a negative or non-finite base colour " + triple(colour));
    // Texels are sRGB-encoded for base and emissive colours (glTF 3.9.2).
    const std::optional<TextureMap> base_map =
        texture_map(g.pbrMetallicRoughness.baseColorTexture, true, where + "/pbrMetallicRoughness/baseColorTexture", label);
    read_emission(g, where, label, m);
    warn_extensions(g, label);
    read_surface(g, colour, base_map, where, label, m);
    return m;
  }

  // The emissive factor times KHR_materials_emissive_strength, and its texture.
  void read_emission(const tinygltf::Material& g, const std::string& where, const std::string& label, Material& m) {
    Color emission{0, 0, 0};
    if (g.emissiveFactor.size() >= 3) emission = {g.emissiveFactor[0], g.emissiveFactor[1], g.emissiveFactor[2]};
    if (std::min({emission.r, emission.g, emission.b}) < 0 || !std::isfinite(emission.sum()))
      r_.fail(where + "/emissiveFactor", "a negative or non-finite emissive factor " + triple(emission));
    if (auto e = g.extensions.find("KHR_materials_emissive_strength"); e != g.extensions.end()) {
      const tinygltf::Value& v = e->second.Get("emissiveStrength");
      if (v.IsNumber()) {
        const double s = v.GetNumberAsDouble();
        if (!(s >= 0) || !std::isfinite(s))
          r_.fail(where + "/extensions/KHR_materials_emissive_strength",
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
  }

  // The material extensions not read, said once a triangle uses the material.
  void warn_extensions(const tinygltf::Material& g, const std::string& label) {
    for (const auto& [name, value] : g.extensions) {
      (void)value;
      // The specular lobe of a dielectric (its strength, colour, index): radiosity keeps
      // the diffuse part, as it does of every glTF material; Blender writes these always.
      if (name == "KHR_materials_emissive_strength" || name == "KHR_materials_ior" || name == "KHR_materials_specular" ||
          name == "KHR_materials_transmission" || name == "KHR_materials_volume")
        continue;  // (the last two: read_glass)
      warn_material(label + ": " + name + " is not modelled (radiosity has diffuse surfaces and perfect mirrors); ignored");
    }
  }

  // A smooth metal is a mirror of its base colour; anything else is diffuse of its base
  // colour (held below 1), cut out by its alpha mode.
  void read_surface(const tinygltf::Material& g, const Color& colour, const std::optional<TextureMap>& base_map,
                    const std::string& where, const std::string& label, Material& m) {
    if (read_glass(g, colour, base_map, where, label, m)) return;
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
      return;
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
  }

  // KHR_materials_transmission: a transmissionFactor above 0 makes glass, a thin pane (the
  // radiosity setting has no refracting volume: KHR_materials_volume's thickness is said
  // and not modelled) of index KHR_materials_ior's ior (glTF's default 1.5). Its light is
  // tinted by the base colour (glTF's transmission is), and it is a tint of a lossless
  // pane: the normal transmittance is transmissionFactor x base colour x pane_limit(n).
  bool read_glass(const tinygltf::Material& g, const Color& colour, const std::optional<TextureMap>& base_map,
                  const std::string& where, const std::string& label, Material& m) {
    auto tr = g.extensions.find("KHR_materials_transmission");
    if (tr == g.extensions.end()) return false;
    const std::string at = where + "/extensions/KHR_materials_transmission";
    const tinygltf::Value& f = tr->second.Get("transmissionFactor");
    const double factor = f.IsNumber() ? f.GetNumberAsDouble() : 0.0;  // glTF's default: 0
    if (!(factor >= 0 && factor <= 1)) r_.fail(at, "transmissionFactor " + std::to_string(factor) + " is not in [0, 1]");
    if (!(factor > 0)) return false;
    if (m.emits()) {
      warn_material(label + " is both glass (KHR_materials_transmission) and an emitter; it is taken as a diffuse emitter");
      return false;
    }
    double n = 1.5;
    if (auto i = g.extensions.find("KHR_materials_ior"); i != g.extensions.end() && i->second.Get("ior").IsNumber()) {
      n = i->second.Get("ior").GetNumberAsDouble();
      if (!(n >= 1 && n <= 4)) r_.fail(where + "/extensions/KHR_materials_ior", "ior " + std::to_string(n) + " is not in [1, 4]");
    }
    if (tr->second.Get("transmissionTexture").IsObject())
      warn_material(label + ": a transmissionTexture is not modelled; its transmissionFactor is used");
    if (base_map) warn_material(label + ": glass's baseColorTexture is not modelled; its baseColorFactor tints it");
    if (auto v = g.extensions.find("KHR_materials_volume"); v != g.extensions.end()) {
      const tinygltf::Value& th = v->second.Get("thicknessFactor");
      if (th.IsNumber() && th.GetNumberAsDouble() > 0)
        warn_material(label + ": KHR_materials_volume's thickness is not modelled; read as a thin pane (no refraction)");
    }
    m.kind = MaterialKind::Glass;
    m.ior = n;
    m.transmittance = (factor * pane_limit(n)) * Color{std::min(colour.r, 1.0), std::min(colour.g, 1.0), std::min(colour.b, 1.0)};
    m.reflectance = {};
    m.emission_map.reset();
    return true;
  }

  const GltfRead& r_;
  GltfMaterials out_;
  std::map<int, std::shared_ptr<const TexelImage>> images_;  // glTF image -> its texels
  std::map<std::pair<int, bool>, std::uint32_t> textures_;   // (glTF texture, sRGB) -> mesh.textures
};

}  // namespace

GltfMaterials read_materials(const GltfRead& r) { return MaterialReader(r).read(); }

}  // namespace qmcrad::scene::detail
