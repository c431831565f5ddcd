#pragma once
// Wavefront MTL (internal; mtl.cpp): the material libraries an OBJ file names.

#include <array>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/scene.hpp"

namespace qmcrad::scene::detail {

// A map_Kd or map_Ke statement: its image file (relative to the MTL's directory) and the
// options qmcrad models (-o, -s, -clamp).
struct MtlMap {
  Location where;
  std::string file;
  std::array<double, 3> offset{0, 0, 0}, scale{1, 1, 1};
  bool clamp = false;
};

struct MtlEntry {
  Location where;
  Color kd{0.5, 0.5, 0.5}, ke{}, ks{};
  double ns = 0;
  int illum = -1;
  std::optional<Color> tf;      // Tf: the transmission filter
  std::optional<double> d, ni;  // d: dissolve (1 - transparency, as is Tr's complement); Ni: the index
  std::optional<MtlMap> map_kd, map_ke, map_d;
};

// The material name of a newmtl/usemtl line: the rest of the line from the name's first
// token (names may hold spaces), up to a '#' comment, without trailing blanks. The token
// is a view into the line, so its offset is exact (a search for its text would find it
// inside the keyword: "newmtl mtl").
std::string material_name(std::string_view line, std::string_view first_token);

// Reads the materials of an MTL file into entries (by name); a name defined again is
// redefined, with a warning.
void read_mtl(const std::string& path, std::map<std::string, MtlEntry>& entries, Diagnostics& warnings);

// The material an MTL entry describes: the mirror rule and the clamps, documented in
// import.hpp (its maps are the OBJ reader's to resolve).
Material to_material(const std::string& name, const MtlEntry& e, Diagnostics& warnings);

}  // namespace qmcrad::scene::detail
