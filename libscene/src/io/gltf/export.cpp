// glTF 2.0 binary (.glb) output, written with nlohmann-json: the JSON chunk and one BIN
// chunk (glTF 4.4), positions as floats with their bounds (the validator requires them),
// indices as unsigned ints, COLOR_0 as float RGB, cameras as nodes.

#include "qmcrad/scene/export.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "qmcrad/scene/files.hpp"
#include "qmcrad/scene/photometry.hpp"
#include "qmcrad/scene/surface.hpp"

#include "../../text.hpp"
#include "../png_writer.hpp"
#include "glb.hpp"

namespace qmcrad::scene {

namespace {

using json = nlohmann::json;

Vec3 unit(const Vec3& v) { return (1 / length(v)) * v; }

class Bin {
 public:
  // Appends bytes as a buffer view, 4-byte aligned (every component here is 4 bytes).
  std::size_t view(json& doc, const void* data, std::size_t bytes, int target) {
    while (bin_.size() % 4) bin_.push_back(0);
    json v = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes}};
    if (target) v["target"] = target;
    doc["bufferViews"].push_back(v);
    const auto* p = static_cast<const unsigned char*>(data);
    bin_.insert(bin_.end(), p, p + bytes);
    return doc["bufferViews"].size() - 1;
  }
  std::vector<unsigned char>& bytes() { return bin_; }
  const std::vector<unsigned char>& bytes() const { return bin_; }

 private:
  std::vector<unsigned char> bin_;
};

// The rotation (x, y, z, w) that turns a camera's -z to the view direction and +y to up.
std::array<double, 4> look_rotation(const Camera& c) {
  const Vec3 f = unit(c.look_at - c.eye);
  const Vec3 r = unit(cross(f, c.up));
  const Vec3 u = cross(r, f);
  const Vec3 b = -1.0 * f;  // the camera's +z
  // Columns r, u, b.
  const double m00 = r.x, m01 = u.x, m02 = b.x, m10 = r.y, m11 = u.y, m12 = b.y, m20 = r.z, m21 = u.z, m22 = b.z;
  const double t = m00 + m11 + m22;
  std::array<double, 4> q{};
  if (t > 0) {
    const double s = std::sqrt(t + 1) * 2;
    q = {(m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s, s / 4};
  } else if (m00 > m11 && m00 > m22) {
    const double s = std::sqrt(1 + m00 - m11 - m22) * 2;
    q = {s / 4, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s};
  } else if (m11 > m22) {
    const double s = std::sqrt(1 + m11 - m00 - m22) * 2;
    q = {(m01 + m10) / s, s / 4, (m12 + m21) / s, (m02 - m20) / s};
  } else {
    const double s = std::sqrt(1 + m22 - m00 - m11) * 2;
    q = {(m02 + m20) / s, (m12 + m21) / s, s / 4, (m10 - m01) / s};
  }
  const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& v : q) v /= len;
  return q;
}

json material_json(const Material& m, bool two_sided, bool unlit, bool& uses_strength) {
  json g;
  g["name"] = m.name.empty() ? "default" : m.name;
  if (unlit) {
    g["pbrMetallicRoughness"] = {{"baseColorFactor", {1.0, 1.0, 1.0, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 1.0}};
    if (m.reflectance_map) g["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", m.reflectance_map->texture}};
    g["extensions"]["KHR_materials_unlit"] = json::object();
  } else if (m.is_mirror()) {
    g["pbrMetallicRoughness"] = {{"baseColorFactor", {m.reflectance.r, m.reflectance.g, m.reflectance.b, 1.0}},
                                 {"metallicFactor", 1.0},
                                 {"roughnessFactor", 0.0}};
  } else if (m.is_glass()) {  // the reader's rule backwards: the base colour tints a lossless pane
    const Color tint = (1 / pane_limit(m.ior)) * m.transmittance;
    g["pbrMetallicRoughness"] = {
        {"baseColorFactor", {tint.r, tint.g, tint.b, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.0}};
    g["extensions"]["KHR_materials_transmission"] = {{"transmissionFactor", 1.0}};
    g["extensions"]["KHR_materials_ior"] = {{"ior", m.ior}};
  } else {
    g["pbrMetallicRoughness"] = {{"baseColorFactor", {m.reflectance.r, m.reflectance.g, m.reflectance.b, 1.0}},
                                 {"metallicFactor", 0.0},
                                 {"roughnessFactor", 1.0}};
    if (m.emits()) {
      // emissiveFactor is at most 1 (the schema): the rest is the strength, a power of
      // two, so that factor x strength gives the emission back bitwise.
      const double s = m.emission.max() > 1 ? std::exp2(std::ceil(std::log2(m.emission.max()))) : 1.0;
      g["emissiveFactor"] = {m.emission.r / s, m.emission.g / s, m.emission.b / s};
      if (s > 1) {
        g["extensions"]["KHR_materials_emissive_strength"] = {{"emissiveStrength", s}};
        uses_strength = true;
      }
    }
  }
  if (two_sided) g["doubleSided"] = true;
  return g;
}

// The .glb of an export, in named steps: the checks, the vertex attributes, one primitive
// per (material, sidedness), the per-triangle arrays, the cameras, the container.
class GlbBuilder {
 public:
  explicit GlbBuilder(const GltfExport& e) : e_(e), n_(e.triangles.size()) {}

  std::vector<unsigned char> build() {
    check();
    doc_["asset"] = {{"version", "2.0"}, {"generator", e_.generator.empty() ? "qmcrad" : e_.generator}};
    doc_["bufferViews"] = json::array();
    doc_["accessors"] = json::array();
    const json attributes = vertex_attributes();
    json mesh = {{"name", e_.name.empty() ? "mesh" : e_.name}, {"primitives", primitives(attributes)}};
    textures();
    const json extras = triangle_arrays();
    if (!extras.empty()) mesh["extras"] = extras;
    doc_["meshes"] = json::array({mesh});
    doc_["nodes"] = json::array({{{"name", e_.name.empty() ? "mesh" : e_.name}, {"mesh", 0}}});
    json roots = json::array({0});
    cameras(roots);
    lights(roots);
    doc_["scenes"] = json::array({{{"nodes", roots}}});
    doc_["scene"] = 0;
    std::vector<std::string> used;
    if (e_.unlit) used.emplace_back("KHR_materials_unlit");
    if (uses_strength_) used.emplace_back("KHR_materials_emissive_strength");
    const json& materials = doc_.contains("materials") ? doc_["materials"] : json::array();
    if (std::any_of(materials.begin(), materials.end(), [](const json& m) {
          return m.contains("extensions") && m["extensions"].contains("KHR_materials_transmission");
        })) {
      used.emplace_back("KHR_materials_transmission");
      used.emplace_back("KHR_materials_ior");
    }
    if (doc_.contains("extensions")) used.emplace_back("KHR_lights_punctual");
    if (!used.empty()) doc_["extensionsUsed"] = used;
    std::vector<unsigned char>& b = bin_.bytes();
    while (b.size() % 4) b.push_back(0);
    doc_["buffers"] = json::array({{{"byteLength", b.size()}}});
    return container();
  }

 private:
  void check() const {
    if (!e_.triangle_material.empty() && e_.triangle_material.size() != n_)
      throw std::invalid_argument("glb_bytes: triangle_material has " + std::to_string(e_.triangle_material.size()) +
                                  " entries for " + std::to_string(n_) + " triangles");
    if (!e_.triangle_two_sided.empty() && e_.triangle_two_sided.size() != n_)
      throw std::invalid_argument("glb_bytes: triangle_two_sided does not have one entry per triangle");
    if (n_ == 0 || e_.positions.empty()) throw std::invalid_argument("glb_bytes: no triangles");
    for (const auto& t : e_.triangles)
      for (std::uint32_t v : t)
        if (v >= e_.positions.size()) throw std::invalid_argument("glb_bytes: a vertex index out of range");
  }

  // Positions (float, as glTF requires) with their bounds, COLOR_0 and the application's
  // own attributes: the primitives' attributes.
  json vertex_attributes() {
    std::vector<float> xyz;
    xyz.reserve(3 * e_.positions.size());
    for (const Vec3& p : e_.positions) {
      const std::array<float, 3> f{static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
      for (std::size_t k = 0; k < 3; ++k) {
        xyz.push_back(f[k]);
        lo_[k] = std::min(lo_[k], static_cast<double>(f[k]));
        hi_[k] = std::max(hi_[k], static_cast<double>(f[k]));
      }
    }
    const std::size_t pv = bin_.view(doc_, xyz.data(), xyz.size() * sizeof(float), 34962);  // ARRAY_BUFFER
    doc_["accessors"].push_back({{"bufferView", pv},
                                 {"componentType", 5126},
                                 {"count", e_.positions.size()},
                                 {"type", "VEC3"},
                                 {"min", lo_},
                                 {"max", hi_}});
    const std::size_t position_accessor = 0;
    json attributes = {{"POSITION", position_accessor}};
    if (!e_.vertex_colors.empty()) attributes["COLOR_0"] = rgb_accessor(e_.vertex_colors, "COLOR_0", true);
    if (!e_.texcoords.empty()) attributes["TEXCOORD_0"] = texcoord_accessor();
    for (const auto& [name, values] : e_.vertex_attributes) {
      if (name.size() < 2 || name[0] != '_')
        throw std::invalid_argument("glb_bytes: attribute '" + name + "' must begin with '_'");
      attributes[name] = rgb_accessor(values, name, false);
    }
    return attributes;
  }

  std::size_t texcoord_accessor() {
    if (e_.texcoords.size() != e_.positions.size())
      throw std::invalid_argument("glb_bytes: texcoords does not have one entry per position");
    std::vector<float> st;
    st.reserve(2 * e_.texcoords.size());
    for (const TexCoord& c : e_.texcoords)
      for (double v : c) {
        if (!std::isfinite(v)) throw std::invalid_argument("glb_bytes: a texture coordinate is not finite");
        st.push_back(static_cast<float>(v));
      }
    const std::size_t view = bin_.view(doc_, st.data(), st.size() * sizeof(float), 34962);
    doc_["accessors"].push_back(
        {{"bufferView", view}, {"componentType", 5126}, {"count", e_.texcoords.size()}, {"type", "VEC2"}});
    return doc_["accessors"].size() - 1;
  }

  // The textures: each image in the binary buffer (its own PNG or JPEG bytes, else an
  // uncompressed PNG of its texels), a sampler of its wrap and filter.
  void textures() {
    if (e_.textures.empty()) return;
    doc_["images"] = doc_["samplers"] = doc_["textures"] = json::array();
    auto wrap = [](Texture::Wrap w) {
      return w == Texture::Wrap::ClampToEdge ? 33071 : w == Texture::Wrap::MirroredRepeat ? 33648 : 10497;
    };
    for (const Texture& t : e_.textures) {
      if (!t.image) throw std::invalid_argument("glb_bytes: a texture without an image");
      const bool own = !t.image->encoded.empty();
      const std::string png = own ? std::string() : detail::stored_png(*t.image);
      const std::string& bytes = own ? t.image->encoded : png;
      const std::size_t view = bin_.view(doc_, bytes.data(), bytes.size(), 0);
      doc_["images"].push_back({{"bufferView", view}, {"mimeType", own ? t.image->mime_type : "image/png"}});
      json sampler = {{"wrapS", wrap(t.wrap_s)}, {"wrapT", wrap(t.wrap_t)}};
      if (t.filter == Texture::Filter::Nearest) sampler["magFilter"] = 9728;
      doc_["samplers"].push_back(sampler);
      const std::size_t k = doc_["textures"].size();
      doc_["textures"].push_back({{"source", k}, {"sampler", k}});
    }
  }

  // A float RGB attribute (unit: each value in [0, 1], as COLOR_0's must be).
  std::size_t rgb_accessor(const std::vector<Color>& values, const std::string& what, bool unit) {
    if (values.size() != e_.positions.size())
      throw std::invalid_argument("glb_bytes: " + what + " does not have one entry per position");
    std::vector<float> rgb;
    rgb.reserve(3 * values.size());
    for (const Color& c : values)
      for (double v : {c.r, c.g, c.b}) {
        if (!std::isfinite(v) || (unit && !(v >= 0 && v <= 1)))
          throw std::invalid_argument("glb_bytes: a value of " + what + (unit ? " outside [0, 1]" : " is not finite"));
        rgb.push_back(static_cast<float>(v));
      }
    const std::size_t view = bin_.view(doc_, rgb.data(), rgb.size() * sizeof(float), 34962);
    doc_["accessors"].push_back({{"bufferView", view}, {"componentType", 5126}, {"count", values.size()}, {"type", "VEC3"}});
    return doc_["accessors"].size() - 1;
  }

  // One primitive per (material, sidedness), triangles in their order within each.
  json primitives(const json& attributes) {
    std::map<std::pair<std::uint32_t, bool>, std::vector<std::uint32_t>> groups;
    for (std::size_t t = 0; t < n_; ++t) {
      const std::uint32_t m = e_.triangle_material.empty() ? 0 : e_.triangle_material[t];
      const bool two = !e_.triangle_two_sided.empty() && e_.triangle_two_sided[t];
      auto& idx = groups[{m, two}];
      idx.insert(idx.end(), e_.triangles[t].begin(), e_.triangles[t].end());
    }
    json out = json::array();
    doc_["materials"] = json::array();
    for (const auto& [key, idx] : groups) {
      if (!e_.materials.empty() ? key.first >= e_.materials.size() : key.first > 0 && !e_.unlit)
        throw std::invalid_argument("glb_bytes: a material index out of range");
      const Material m = key.first < e_.materials.size() ? e_.materials[key.first] : Material{};
      if (m.reflectance_map && m.reflectance_map->texture >= e_.textures.size())
        throw std::invalid_argument("glb_bytes: a texture index out of range");
      doc_["materials"].push_back(material_json(m, key.second, e_.unlit, uses_strength_));
      if (e_.unlit)
        doc_["materials"].back()["name"] = std::string(key.second ? "radiance (two-sided)" : "radiance") +
                                           (m.reflectance_map ? " x " + (m.name.empty() ? "texture" : m.name) : "");
      const std::size_t iv = bin_.view(doc_, idx.data(), idx.size() * sizeof(std::uint32_t), 34963);  // ELEMENT_ARRAY_BUFFER
      doc_["accessors"].push_back({{"bufferView", iv}, {"componentType", 5125}, {"count", idx.size()}, {"type", "SCALAR"}});
      out.push_back({{"attributes", attributes},
                     {"indices", doc_["accessors"].size() - 1},
                     {"material", doc_["materials"].size() - 1},
                     {"mode", 4}});
    }
    return out;
  }

  // The mesh's extras: the export's own, and the per-triangle arrays as binary accessors (a
  // JSON array of 10^6 values costs 10 times the bytes and holds every value as a node in
  // memory), named in them.
  json triangle_arrays() {
    json extras = json::object();
    if (!e_.extras.empty()) {
      extras = json::parse(e_.extras, nullptr, false);
      if (extras.is_discarded() || !extras.is_object()) throw std::invalid_argument("glb_bytes: extras is not a JSON object");
    }
    for (const GltfExport::TriangleArray& a : e_.triangle_arrays) {
      if ((a.components != 1 && a.components != 3) || a.values.size() != n_ * a.components)
        throw std::invalid_argument("glb_bytes: triangle array '" + a.name + "' does not have " + std::to_string(a.components) +
                                    " values per triangle");
      const std::size_t view = a.integer ? integer_view(a) : float_view(a);
      doc_["accessors"].push_back({{"bufferView", view},
                                   {"componentType", a.integer ? 5125 : 5126},
                                   {"count", n_},
                                   {"type", a.components == 3 ? "VEC3" : "SCALAR"},
                                   {"name", a.name}});
      extras[e_.arrays_key]["arrays"][a.name] = doc_["accessors"].size() - 1;
    }
    return extras;
  }
  std::size_t integer_view(const GltfExport::TriangleArray& a) {
    std::vector<std::uint32_t> v;
    v.reserve(a.values.size());
    for (double x : a.values) {
      if (!(x >= 0 && x <= 4294967295.0) || x != std::floor(x))
        throw std::invalid_argument("glb_bytes: triangle array '" + a.name +
                                    "' holds a value that is no unsigned 32-bit integer");
      v.push_back(static_cast<std::uint32_t>(x));
    }
    return bin_.view(doc_, v.data(), v.size() * sizeof(std::uint32_t), 0);
  }
  std::size_t float_view(const GltfExport::TriangleArray& a) {
    std::vector<float> v;
    v.reserve(a.values.size());
    for (double x : a.values) {
      if (!std::isfinite(x))
        throw std::invalid_argument("glb_bytes: triangle array '" + a.name + "' holds a value that is not finite");
      v.push_back(static_cast<float>(x));
    }
    return bin_.view(doc_, v.data(), v.size() * sizeof(float), 0);
  }

  // The cameras as camera nodes, added to the scene's roots.
  void cameras(json& roots) {
    if (e_.cameras.empty()) return;
    doc_["cameras"] = json::array();
    // znear: glTF needs one > 0; a thousandth of the scene's size keeps the depth buffer
    // of a viewer fine without clipping what is near the eye.
    double size = 0;
    for (std::size_t k = 0; k < 3; ++k) size = std::max(size, hi_[k] - lo_[k]);
    const double znear = std::max(size, 1e-6) * 1e-3;
    for (const Camera& c : e_.cameras) {
      doc_["cameras"].push_back({{"name", c.name},
                                 {"type", "perspective"},
                                 {"perspective",
                                  {{"yfov", c.fov_y * std::numbers::pi / 180},
                                   {"aspectRatio", static_cast<double>(c.width) / static_cast<double>(c.height)},
                                   {"znear", znear}}},
                                 // glTF cameras have no image size: kept for qmcrad's reader.
                                 {"extras", {{"width", c.width}, {"height", c.height}}}});
      const auto q = look_rotation(c);
      doc_["nodes"].push_back({{"name", c.name},
                               {"camera", doc_["cameras"].size() - 1},
                               {"translation", {c.eye.x, c.eye.y, c.eye.z}},
                               {"rotation", {q[0], q[1], q[2], q[3]}}});
      roots.push_back(doc_["nodes"].size() - 1);
    }
  }

  // The light sources as KHR_lights_punctual lights on nodes that turn -z to their
  // direction, added to the scene's roots: candela (lux) of the colour's Y, the colour
  // scaled to a largest channel of 1 (glTF's range).
  void lights(json& roots) {
    json list = json::array();
    for (const Light& l : e_.lights) {
      if (l.kind == Light::Kind::Sky) continue;  // glTF has no sky: a viewer's environment is its own
      // A sun is glTF's directional light of its direct normal illuminance (the disc's size is lost).
      const bool directional = l.kind == Light::Kind::Directional || l.kind == Light::Kind::Sun;
      const Color& value = directional ? l.irradiance : l.intensity;
      const double most = value.max();
      const Color colour = most > 0 ? (1 / most) * value : Color{1, 1, 1};
      json g = {{"name", l.name},
                {"type", directional ? "directional" : light_kind_name(l.kind)},
                {"color", {colour.r, colour.g, colour.b}},
                {"intensity", kLuminousEfficacy * luma(value)}};
      if (l.kind == Light::Kind::Spot) g["spot"] = {{"innerConeAngle", l.inner_cone}, {"outerConeAngle", l.outer_cone}};
      list.push_back(g);
      Camera pose;  // the node's pose: -z along the direction, +y up unless parallel to it
      pose.eye = l.position;
      pose.look_at = l.position + l.direction;
      pose.up = std::abs(l.direction.y) > 0.99 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
      const auto q = look_rotation(pose);
      json node = {{"name", l.name},
                   {"rotation", {q[0], q[1], q[2], q[3]}},
                   {"extensions", {{"KHR_lights_punctual", {{"light", list.size() - 1}}}}}};
      if (!directional) node["translation"] = {l.position.x, l.position.y, l.position.z};
      doc_["nodes"].push_back(node);
      roots.push_back(doc_["nodes"].size() - 1);
    }
    if (!list.empty()) doc_["extensions"]["KHR_lights_punctual"]["lights"] = list;
  }

  // The container: header, JSON chunk (padded with spaces), BIN chunk (padded with zeros).
  std::vector<unsigned char> container() const {
    const std::vector<unsigned char>& b = bin_.bytes();
    return detail::glb_container(doc_.dump(), std::string_view(reinterpret_cast<const char*>(b.data()), b.size()));
  }

  const GltfExport& e_;
  const std::size_t n_;
  json doc_;
  Bin bin_;
  std::array<double, 3> lo_{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi_{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};  // the positions' bounds
  bool uses_strength_ = false;
};

}  // namespace

std::vector<unsigned char> glb_bytes(const GltfExport& e) { return GlbBuilder(e).build(); }

GltfExport gltf_of(const Scene& s) {
  GltfExport e;
  e.name = s.source().empty() ? "scene" : s.source().substr(s.source().find_last_of('/') + 1);
  e.positions = s.vertices();
  e.triangles = s.triangles();
  e.triangle_material = s.triangle_material();
  e.triangle_two_sided = s.two_sided();
  e.materials = s.materials();
  e.cameras = s.cameras();
  e.lights = s.light_sources();
  return e;
}

void write_glb(const GltfExport& e, const std::string& path) {
  const std::vector<unsigned char> bytes = glb_bytes(e);
  try {
    write_file_atomic(path, std::string(bytes.begin(), bytes.end()));
  } catch (const WriteError& err) {
    throw detail::unreadable({path, 0}, "cannot write the file (" + std::string(err.what()) + ")");
  }
}

}  // namespace qmcrad::scene
