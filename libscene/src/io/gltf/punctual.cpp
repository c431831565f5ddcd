// glTF cameras, KHR_lights_punctual and EXT_lights_ies lights (internal; punctual.hpp). A
// light extension the reader reads lands here.

#include "punctual.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>
#include <optional>

#include "qmcrad/scene/photometry.hpp"

#include "glb.hpp"

namespace qmcrad::scene::detail {

void add_camera(const GltfRead& r, int index, const Mat4& world, const std::string& node_where) {
  if (index >= static_cast<int>(r.model.cameras.size()))
    r.fail(node_where, "camera " + std::to_string(index) + " does not exist");
  const tinygltf::Camera& g = r.model.cameras[static_cast<std::size_t>(index)];
  const std::string where = pointer("cameras", index);
  if (g.type != "perspective") {
    r.warn(where + ": an " + g.type + " camera is not read (qmcrad's cameras are pinholes)");
    return;
  }
  Camera c;
  c.name = g.name.empty() ? "camera" + std::to_string(index) : g.name;
  // A camera looks down its node's -z with +y up (glTF 3.10.1).
  c.eye = transform_point(world, {0, 0, 0});
  const Vec3 forward = transform_direction(world, {0, 0, -1});
  c.up = transform_direction(world, {0, 1, 0});
  const double len = length(forward);
  if (!(len > 0)) r.fail(node_where, "camera '" + c.name + "' has a degenerate transform");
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
  for (const Camera& other : r.mesh.cameras)
    if (other.name == c.name) c.name += "-" + std::to_string(r.mesh.cameras.size());
  validate_camera(c, {r.path + " " + where, 0});
  r.mesh.cameras.push_back(c);
}

void add_light(const GltfRead& r, int index, const Mat4& world, const std::string& node_where) {
  if (index < 0 || index >= static_cast<int>(r.model.lights.size()))
    r.fail(node_where + "/extensions/KHR_lights_punctual", "light " + std::to_string(index) + " does not exist");
  const tinygltf::Light& g = r.model.lights[static_cast<std::size_t>(index)];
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
    r.fail(where + "/type", "unknown light type '" + g.type + "' (point, spot or directional)");
  Color colour{1, 1, 1};
  if (g.color.size() == 3) colour = {g.color[0], g.color[1], g.color[2]};
  if (!(colour.r >= 0 && colour.g >= 0 && colour.b >= 0) || !std::isfinite(colour.sum()))
    r.fail(where + "/color", "the colour must be finite and >= 0");
  if (!(g.intensity >= 0) || !std::isfinite(g.intensity)) r.fail(where + "/intensity", "the intensity must be finite and >= 0");
  if (!(luma(colour) > 0) || g.intensity == 0) {
    r.warn(where + ": light '" + l.name + "' gives no light (black or of intensity 0): skipped");
    return;
  }
  const Color hue = (1 / luma(colour)) * colour;
  if (g.range > 0) r.warn(where + ": light '" + l.name + "': range is ignored (light has no range: it falls off as 1/d^2)");
  l.position = transform_point(world, {0, 0, 0});
  l.direction = transform_direction(world, {0, 0, -1});
  if (!(length(l.direction) > 0)) r.fail(node_where, "light '" + l.name + "' has a degenerate transform");
  if (l.kind == Light::Kind::Directional) {
    l.irradiance = (g.intensity / kLuminousEfficacy) * hue;
  } else {
    l.intensity = (g.intensity / kLuminousEfficacy) * hue;
    if (l.kind == Light::Kind::Spot) {
      l.inner_cone = g.spot.innerConeAngle, l.outer_cone = g.spot.outerConeAngle;
      // The specification asks inner < outer <= pi / 2; a wider or hard-edged spot (qmcrad's
      // own export of a scene file's) is read as what it says.
      if (!(l.inner_cone >= 0 && l.inner_cone <= l.outer_cone && l.outer_cone > 0 && l.outer_cone <= std::numbers::pi))
        r.fail(where + "/spot", "its cone angles (inner " + std::to_string(l.inner_cone) + ", outer " +
                                    std::to_string(l.outer_cone) + " radians) need 0 <= inner <= outer <= pi, outer > 0");
    }
  }
  for (const Light& other : r.mesh.lights)
    if (other.name == l.name) l.name += "-" + std::to_string(r.mesh.lights.size());
  r.mesh.lights.push_back(l);
}

namespace {

// A number of a tinygltf value (int or real), or nothing when it is neither.
std::optional<double> number_of(const tinygltf::Value& v) {
  if (v.IsInt()) return v.Get<int>();
  if (v.IsNumber()) return v.Get<double>();
  return std::nullopt;
}

// A tinygltf value as a message shows it: a number, a quoted string, or its kind.
std::string value_text(const tinygltf::Value& v) {
  if (const std::optional<double> x = number_of(v)) {
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", *x);
    return text;
  }
  if (v.IsString()) return "'" + v.Get<std::string>() + "'";
  if (v.IsArray()) return "(an array)";
  if (v.IsObject()) return "(an object)";
  return "(" + std::string(v.IsBool() ? "a boolean" : "none") + ")";
}

// An index of a tinygltf value: a whole number of 0 to INT_MAX (compared as a double before
// any cast, so that 1e30 is refused rather than cast), or nothing.
std::optional<int> index_of(const tinygltf::Value& v) {
  const std::optional<double> x = number_of(v);
  if (!x || !(*x >= 0 && *x <= std::numeric_limits<int>::max()) || *x != std::floor(*x)) return std::nullopt;
  return static_cast<int>(*x);
}

// Light profile k of the file's EXT_lights_ies: its IES text from a file beside the glTF,
// a data URI or a buffer view.
std::shared_ptr<const PhotometricTable> ies_profile(const GltfRead& r, int k, const std::string& node_where) {
  const auto root = r.model.extensions.find("EXT_lights_ies");
  const tinygltf::Value* lights = root == r.model.extensions.end() ? nullptr : &root->second.Get("lights");
  if (!lights || !lights->IsArray() || k < 0 || k >= static_cast<int>(lights->ArrayLen()))
    r.fail(node_where + "/extensions/EXT_lights_ies", "light profile " + std::to_string(k) + " does not exist");
  const tinygltf::Value& p = lights->Get(k);
  const std::string where = "/extensions/EXT_lights_ies/lights/" + std::to_string(k);
  // Messages name the glTF and the profile; a tilt file lies beside the glTF.
  const std::string source = r.path + " (EXT_lights_ies profile " + std::to_string(k) + ")";
  if (p.Get("uri").IsString()) {
    const std::string uri = p.Get("uri").Get<std::string>();
    if (uri.compare(0, 5, "data:") == 0) {
      const auto bytes = data_uri_bytes(uri);
      if (!bytes) r.fail(where + "/uri", "its data URI is not base64");
      return std::make_shared<const PhotometricTable>(read_ies_text(*bytes, source));
    }
    const std::string file = join_path(directory_of(r.path), uri);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
      throw unreadable({r.path, 0}, where + "/uri: the IES file '" + uri + "' is not there (" + file + ")");
    return std::make_shared<const PhotometricTable>(read_ies(file));
  }
  if (!p.Has("bufferView")) r.fail(where, "a light profile needs a uri or a bufferView");
  const std::optional<int> view = index_of(p.Get("bufferView"));
  if (p.Get("mimeType").IsString() && p.Get("mimeType").Get<std::string>() != "application/x-ies-lm-63")
    r.fail(where + "/mimeType", "'" + p.Get("mimeType").Get<std::string>() + "' is not application/x-ies-lm-63");
  if (!view || *view >= static_cast<int>(r.model.bufferViews.size()))
    r.fail(where + "/bufferView", "buffer view " + value_text(p.Get("bufferView")) + " does not exist");
  const int v = *view;
  const tinygltf::BufferView& bv = r.model.bufferViews[static_cast<std::size_t>(v)];
  if (bv.buffer < 0 || bv.buffer >= static_cast<int>(r.model.buffers.size()))
    r.fail(pointer("bufferViews", v), "its buffer does not exist");
  const std::vector<unsigned char>& data = r.model.buffers[static_cast<std::size_t>(bv.buffer)].data;
  if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
    r.fail(pointer("bufferViews", v), "it lies outside its buffer");
  const std::string text(reinterpret_cast<const char*>(data.data()) + bv.byteOffset, bv.byteLength);
  return std::make_shared<const PhotometricTable>(read_ies_text(text, source));
}

}  // namespace

void add_ies_light(const GltfRead& r, const tinygltf::Value& ext, const Mat4& world, const std::string& node_where,
                   IesProfiles& profiles) {
  const std::string where = node_where + "/extensions/EXT_lights_ies";
  const std::optional<int> index = index_of(ext.Get("light"));
  if (!index) r.fail(where, "its light " + value_text(ext.Get("light")) + " is not an index");
  const int k = *index;
  auto [it, fresh] = profiles.try_emplace(k);
  if (fresh) it->second = ies_profile(r, k, node_where);
  Light l;
  l.kind = Light::Kind::Goniometric;
  l.table = it->second;
  const tinygltf::Value& profile = r.model.extensions.at("EXT_lights_ies").Get("lights").Get(k);
  l.name = profile.Get("name").IsString() ? profile.Get("name").Get<std::string>() : std::string{};
  if (l.name.empty()) l.name = "ies" + std::to_string(k);
  const double multiplier = number_of(ext.Get("multiplier")).value_or(1.0);
  if (!(multiplier >= 0) || !std::isfinite(multiplier)) r.fail(where + "/multiplier", "the multiplier must be finite and >= 0");
  Color colour{1, 1, 1};
  if (const tinygltf::Value& c = ext.Get("color"); c.IsArray()) {
    if (c.ArrayLen() != 3) r.fail(where + "/color", "the colour needs three values");
    double rgb[3];
    for (int i = 0; i < 3; ++i) {
      const std::optional<double> v = number_of(c.Get(i));
      if (!v || !std::isfinite(*v)) r.fail(where + "/color", "the colour must be three finite numbers");
      rgb[i] = std::clamp(*v, 0.0, 1.0);
    }
    colour = {rgb[0], rgb[1], rgb[2]};
  }
  if (!(l.table->flux > 0)) r.fail(where, "light '" + l.name + "': its profile '" + l.table->source + "' sends no light");
  if (multiplier == 0 || !(luma(colour) > 0)) {
    r.warn(where + ": light '" + l.name + "' gives no light (black or of multiplier 0): skipped");
    return;
  }
  l.position = transform_point(world, {0, 0, 0});
  l.direction = transform_direction(world, {0, 0, -1});
  l.c0 = transform_direction(world, {1, 0, 0});
  if (!(length(l.direction) > 0) || !(length(cross(l.direction, l.c0)) > 0))
    r.fail(node_where, "light '" + l.name + "' has a degenerate transform");
  l.direction = (1 / length(l.direction)) * l.direction;
  l.c0 = l.c0 - dot(l.c0, l.direction) * l.direction;
  l.c0 = (1 / length(l.c0)) * l.c0;
  // The candela are the file's, times the multiplier, per channel times the colour.
  l.intensity = (multiplier / kLuminousEfficacy) * colour;
  l.intensity = tilt_factor(l, {0, 1, 0}) * l.intensity;  // tilt data, by the tilt from glTF's up
  for (const Light& other : r.mesh.lights)
    if (other.name == l.name) l.name += "-" + std::to_string(r.mesh.lights.size());
  r.mesh.lights.push_back(l);
}

}  // namespace qmcrad::scene::detail
