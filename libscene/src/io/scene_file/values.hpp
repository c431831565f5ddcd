#pragma once
// A scene file's TOML values (internal): each read with the file and line of its key, so
// that a wrong type or value is an error naming them, and unknown keys are warnings (they
// catch typos).

#include <cstdint>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include <toml++/toml.h>

#include "qmcrad/scene/error.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/scene.hpp"

#include "../../text.hpp"

namespace qmcrad::scene::detail {

// Where a node is: the scene file and its line.
Location at(const std::string& path, const toml::node& node);
// A warning for each key of t not in known ("unknown key 'x' in <context> (ignored)").
void warn_unknown(const toml::table& t, std::initializer_list<std::string_view> known, const std::string& path,
                  const std::string& context, Diagnostics& warnings);
// The value of n as what it must be; throws SceneError (Invalid) naming what and the line otherwise.
double number(const toml::node& n, const std::string& path, const std::string& what);  // finite
Vec3 vec3(const toml::node& n, const std::string& path, const std::string& what);      // 3 numbers
Color color(const toml::node& n, const std::string& path, const std::string& what);    // 1 or 3 numbers
std::string text(const toml::node& n, const std::string& path, const std::string& what);
bool boolean(const toml::node& n, const std::string& path, const std::string& what);
std::uint32_t pixels(const toml::node& n, const std::string& path, const std::string& what);  // 1..65536
const toml::table& table(const toml::node& n, const std::string& path, const std::string& what);
// A table's values as text (a string as it is, another value as TOML writes it).
std::map<std::string, std::string> raw_table(const toml::node& n, const std::string& path, const std::string& what);

// The hue of a light's colour (Y = 1), for photometric strengths; white without one.
Color light_hue(const toml::table& t, const std::string& path, const std::string& who);
// A light's strength key: present, a number, >= 0 (who names the light in messages).
std::optional<double> strength(const toml::table& t, const char* key, const std::string& path, const std::string& who);

}  // namespace qmcrad::scene::detail
