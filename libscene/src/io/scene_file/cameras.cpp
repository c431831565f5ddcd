// [[cameras]] of a scene file (internal; tables.hpp).

#include <set>

#include "tables.hpp"

namespace qmcrad::scene::detail {

// [[cameras]], each validated, names distinct.
void read_cameras(const toml::table& root, const std::string& path, Diagnostics& warnings, SceneDescription& scene) {
  if (const toml::node* cams = root.get("cameras")) {
    const toml::array* list = cams->as_array();
    if (!list) throw invalid(at(path, *cams), "cameras must be an array of tables ([[cameras]])");
    std::set<std::string> names;
    for (const toml::node& node : *list) {
      const toml::table& t = table(node, path, "[[cameras]]");
      warn_unknown(t, {"name", "eye", "look_at", "up", "fov_y", "width", "height"}, path, "[[cameras]]", warnings);
      Camera c;
      const Location where = at(path, node);
      c.name = "camera" + std::to_string(scene.cameras.size());
      if (const toml::node* n = t.get("name")) c.name = text(*n, path, "name");
      const toml::node* eye = t.get("eye");
      const toml::node* look = t.get("look_at");
      if (!eye || !look) throw invalid(where, "camera '" + c.name + "' needs eye and look_at");
      c.eye = vec3(*eye, path, "eye");
      c.look_at = vec3(*look, path, "look_at");
      if (const toml::node* n = t.get("up")) c.up = vec3(*n, path, "up");
      if (const toml::node* n = t.get("fov_y")) c.fov_y = number(*n, path, "fov_y");
      if (const toml::node* n = t.get("width")) c.width = pixels(*n, path, "width");
      if (const toml::node* n = t.get("height")) c.height = pixels(*n, path, "height");
      validate_camera(c, where);
      if (!names.insert(c.name).second) throw invalid(where, "a second camera named '" + c.name + "'");
      scene.cameras.push_back(c);
    }
  }
}

}  // namespace qmcrad::scene::detail
