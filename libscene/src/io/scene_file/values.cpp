// A scene file's TOML values (internal; values.hpp).

#include "values.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "qmcrad/scene/photometry.hpp"

namespace qmcrad::scene::detail {

Location at(const std::string& path, const toml::node& node) {
  return {path, static_cast<std::size_t>(node.source().begin.line)};
}

void warn_unknown(const toml::table& t, std::initializer_list<std::string_view> known, const std::string& path,
                  const std::string& context, Diagnostics& warnings) {
  for (auto&& [key, value] : t) {
    if (std::find(known.begin(), known.end(), key.str()) == known.end())
      warnings.push_back({at(path, value), "unknown key '" + std::string(key.str()) + "' in " + context + " (ignored)"});
  }
}

double number(const toml::node& n, const std::string& path, const std::string& what) {
  if (auto v = n.value<double>(); v && n.is_number()) {
    if (!std::isfinite(*v)) throw invalid(at(path, n), what + " is not finite");
    return *v;
  }
  throw invalid(at(path, n), what + " must be a number");
}

Vec3 vec3(const toml::node& n, const std::string& path, const std::string& what) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 3) throw invalid(at(path, n), what + " must be an array of 3 numbers");
  return {number(*a->get(0), path, what), number(*a->get(1), path, what), number(*a->get(2), path, what)};
}

Color color(const toml::node& n, const std::string& path, const std::string& what) {
  if (n.is_number()) {
    const double v = number(n, path, what);
    return {v, v, v};
  }
  const Vec3 v = vec3(n, path, what);
  return {v.x, v.y, v.z};
}

std::string text(const toml::node& n, const std::string& path, const std::string& what) {
  if (auto v = n.value<std::string>(); v && n.is_string()) return *v;
  throw invalid(at(path, n), what + " must be a string");
}

bool boolean(const toml::node& n, const std::string& path, const std::string& what) {
  if (auto v = n.value<bool>(); v && n.is_boolean()) return *v;
  throw invalid(at(path, n), what + " must be true or false");
}

std::uint32_t pixels(const toml::node& n, const std::string& path, const std::string& what) {
  const auto v = n.value<std::int64_t>();
  if (!n.is_integer() || !v || *v < 1 || *v > 65536) throw invalid(at(path, n), what + " must be an integer in 1..65536");
  return static_cast<std::uint32_t>(*v);
}

const toml::table& table(const toml::node& n, const std::string& path, const std::string& what) {
  if (const toml::table* t = n.as_table()) return *t;
  throw invalid(at(path, n), what + " must be a table");
}

std::map<std::string, std::string> raw_table(const toml::node& n, const std::string& path, const std::string& what) {
  std::map<std::string, std::string> out;
  for (auto&& [key, value] : table(n, path, what)) {
    if (auto s = value.value<std::string>(); s && value.is_string()) {
      out[std::string(key.str())] = *s;
    } else {
      std::ostringstream os;
      value.visit([&os](auto&& v) { os << v; });
      out[std::string(key.str())] = os.str();
    }
  }
  return out;
}

// The hue of a light's colour (Y = 1), for photometric strengths; white without one.
Color light_hue(const toml::table& t, const std::string& path, const std::string& who) {
  if (const toml::node* n = t.get("color")) {
    const Color c = color(*n, path, "color");
    if (!(c.r >= 0 && c.g >= 0 && c.b >= 0) || !(luma(c) > 0))
      throw invalid(at(path, *n), who + ": its color must be >= 0 in every channel with a luminance (Y) above 0");
    return (1 / luma(c)) * c;
  }
  return {1, 1, 1};
}

// A light's strength key: present, a number, positive (zero: a light that gives nothing).
std::optional<double> strength(const toml::table& t, const char* key, const std::string& path, const std::string& who) {
  const toml::node* n = t.get(key);
  if (!n) return std::nullopt;
  const double v = number(*n, path, key);
  if (!(v >= 0)) throw invalid(at(path, *n), who + ": " + key + " " + std::to_string(v) + " must be >= 0");
  return v;
}

}  // namespace qmcrad::scene::detail
