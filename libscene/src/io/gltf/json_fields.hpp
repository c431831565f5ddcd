#pragma once
// Whole-number fields of the JSON the glTF pre-pass reads (rewrite.hpp), checked before
// nlohmann converts them: get<std::size_t>() of 4.4e34 is undefined behaviour, of "7" a
// type_error. A field of any other kind is a SceneError naming it.

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "../../text.hpp"

namespace qmcrad::scene::detail {

/// v as a whole number (a JSON integer of 0 or more), or the file's error naming where.
inline std::uint64_t whole_value(const nlohmann::json& v, const std::string& where, const std::string& path) {
  if (!v.is_number_unsigned()) throw invalid({path, 0}, where + ": '" + v.dump() + "' is not a whole number");
  return v.get<std::uint64_t>();
}

/// Field name of object o as a whole number; otherwise absent: fallback.
inline std::uint64_t whole_field(const nlohmann::json& o, const char* name, std::uint64_t fallback, const std::string& where,
                                 const std::string& path) {
  if (!o.is_object() || !o.contains(name)) return fallback;
  return whole_value(o[name], where + "/" + name, path);
}

}  // namespace qmcrad::scene::detail
