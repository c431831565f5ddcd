// glTF cameras and KHR_lights_punctual lights (internal; punctual.hpp). A light
// extension the reader reads (an IES light, say) lands here.

#include "punctual.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "qmcrad/scene/photometry.hpp"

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

}  // namespace qmcrad::scene::detail
