// Wavefront MTL (internal; mtl.hpp), read by hand: OpenMesh drops Ke and illum, and a
// reader of our own can name the file and line of every problem. A material statement
// the radiosity setting comes to use (a glazing's Tf and Ni, say) lands here.

#include "mtl.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "qmcrad/scene/surface.hpp"

#include "../text.hpp"

namespace qmcrad::scene::detail {

namespace {

Color parse_color(const std::vector<std::string_view>& tok, const Location& where) {
  if (tok.size() < 2) throw invalid(where, std::string(tok[0]) + " needs 1 or 3 values");
  if (tok[1] == "spectral" || tok[1] == "xyz")
    throw invalid(where, std::string(tok[0]) + " " + std::string(tok[1]) + " colours are not supported (use r g b)");
  const double r = detail::parse_double(tok[1], where, tok[0]);
  if (tok.size() < 4) return {r, r, r};
  return {r, detail::parse_double(tok[2], where, tok[0]), detail::parse_double(tok[3], where, tok[0])};
}

bool is_number(std::string_view t) {
  double v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  return ec == std::errc{} && end == t.data() + t.size();
}

// "map_Kd [-option values...] file": the options' value counts (MTL spec, "Texture map
// statements"); the file is the rest of the line (names may hold spaces).
MtlMap parse_map(std::string_view line, const std::vector<std::string_view>& tok, const std::string& dir, const Location& where) {
  MtlMap m;
  m.where = where;
  std::size_t k = 1;
  auto numbers = [&](std::array<double, 3>& out, const std::string& option) {
    std::size_t n = 0;
    while (k < tok.size() && n < 3 && is_number(tok[k])) out[n++] = detail::parse_double(tok[k++], where, option);
    if (n == 0) throw invalid(where, std::string(tok[0]) + ": " + option + " needs a value");
  };
  while (k < tok.size() && tok[k].size() > 1 && tok[k][0] == '-') {
    const std::string option = detail::lower(tok[k++]);
    std::array<double, 3> ignored{};
    if (option == "-o") {
      numbers(m.offset, option);
    } else if (option == "-s") {
      numbers(m.scale, option);
    } else if (option == "-t") {
      numbers(ignored, option);
    } else if (option == "-clamp") {
      if (k < tok.size()) m.clamp = detail::lower(tok[k++]) == "on";
    } else if (option == "-mm") {
      k += 2;
    } else if (option == "-blendu" || option == "-blendv" || option == "-bm" || option == "-boost" || option == "-cc" ||
               option == "-texres" || option == "-imfchan") {
      ++k;
    } else {
      throw invalid(where, std::string(tok[0]) + ": unknown option '" + option + "'");
    }
  }
  if (k >= tok.size()) throw invalid(where, std::string(tok[0]) + " needs an image file");
  std::string file = material_name(line, tok[k]);
  std::replace(file.begin(), file.end(), '\\', '/');  // written on Windows
  m.file = detail::join_path(dir, file);
  return m;
}

}  // namespace

// The material name of a newmtl/usemtl line: the rest of the line from the name's first
// token (names may hold spaces), up to a '#' comment, without trailing blanks. The token
// is a view into the line, so its offset is exact (a search for its text would find it
// inside the keyword: "newmtl mtl").
std::string material_name(std::string_view line, std::string_view first_token) {
  std::string_view name = line.substr(static_cast<std::size_t>(first_token.data() - line.data()));
  name = name.substr(0, name.find('#'));
  while (!name.empty() && (name.back() == ' ' || name.back() == '\t' || name.back() == '\r')) name.remove_suffix(1);
  return std::string(name);
}

// Reads the materials of an MTL file into entries (by name).
void read_mtl(const std::string& path, std::map<std::string, MtlEntry>& entries, Diagnostics& warnings) {
  const std::string content = detail::read_file(path);
  const std::string_view text = detail::require_text(content, path, "MTL");
  MtlEntry* current = nullptr;
  MtlEntry unnamed;  // the properties of a newmtl without a name go here, unused
  for (const auto& line : detail::split_lines(text)) {
    const auto tok = detail::tokens(line.text);
    if (tok.empty()) continue;
    const Location where{path, line.number};
    const std::string key = detail::lower(tok[0]);
    if (key == "newmtl") {
      if (tok.size() < 2) {
        // Blender writes an unnamed material this way; no usemtl can name it.
        warnings.push_back({where, "newmtl without a name: its properties are ignored"});
        unnamed = MtlEntry{};
        current = &unnamed;
        continue;
      }
      const std::string name = material_name(line.text, tok[1]);
      if (entries.count(name))
        warnings.push_back({where, "material '" + name + "' is defined again; the last definition is used"});
      current = &entries[name];
      *current = MtlEntry{};
      current->where = where;
      continue;
    }
    if (!current) {
      if (key == "kd" || key == "ke" || key == "ks" || key == "ns" || key == "illum")
        throw invalid(where, std::string(tok[0]) + " before any newmtl");
      continue;
    }
    if (key == "kd")
      current->kd = parse_color(tok, where);
    else if (key == "ke")
      current->ke = parse_color(tok, where);
    else if (key == "ks")
      current->ks = parse_color(tok, where);
    else if (key == "ns") {
      if (tok.size() < 2) throw invalid(where, "Ns needs a value");
      current->ns = detail::parse_double(tok[1], where, "Ns");
    } else if (key == "illum") {
      if (tok.size() < 2) throw invalid(where, "illum needs a value");
      current->illum = static_cast<int>(detail::parse_integer(tok[1], where, "illum"));
    } else if (key == "tf") {
      current->tf = parse_color(tok, where);
    } else if (key == "d" || key == "tr") {
      if (tok.size() < 2) throw invalid(where, std::string(tok[0]) + " needs a value");
      double v = detail::parse_double(tok[1], where, std::string(tok[0]));
      if (!(v >= 0 && v <= 1)) throw invalid(where, std::string(tok[0]) + " " + std::string(tok[1]) + " is not in [0, 1]");
      current->d = key == "d" ? v : 1 - v;
    } else if (key == "ni") {
      if (tok.size() < 2) throw invalid(where, "Ni needs a value");
      current->ni = detail::parse_double(tok[1], where, "Ni");
    } else if (key == "map_kd") {
      current->map_kd = parse_map(line.text, tok, detail::directory_of(path), where);
    } else if (key == "map_ke") {
      current->map_ke = parse_map(line.text, tok, detail::directory_of(path), where);
    } else if (key == "map_d") {
      current->map_d = parse_map(line.text, tok, detail::directory_of(path), where);
    }
    // Ka, other maps, bump, refl...: nothing the radiosity setting uses.
  }
}

// The MTL glass rule (import.hpp): illum 4, 6, 7 or 9 (the models MTL gives for
// transparent surfaces) with a transmission, Tf's colour or else 1 - d, read as a tint of a
// lossless pane of index Ni (1.52 where Ni is absent or 1, the value exporters write for
// every material): its normal transmittance is the tint times pane_limit(n). False (with a
// warning when illum said glass) for a material that transmits nothing.
bool read_glass(const std::string& name, const MtlEntry& e, Diagnostics& warnings, Material& m) {
  if (e.illum != 4 && e.illum != 6 && e.illum != 7 && e.illum != 9) return false;
  Color tint{};
  if (e.tf)
    tint = *e.tf;
  else if (e.d && *e.d < 1)
    tint = {1 - *e.d, 1 - *e.d, 1 - *e.d};
  if (std::min({tint.r, tint.g, tint.b}) < 0) throw invalid(e.where, "material '" + name + "': Tf is negative");
  if (!(tint.max() > 0)) {
    warnings.push_back({e.where, "material '" + name + "': illum " + std::to_string(e.illum) +
                                     " is a transparent model, but neither Tf nor d < 1 says what it transmits; read as opaque"});
    return false;
  }
  if (e.ke.max() > 0) {
    warnings.push_back({e.where, "material '" + name + "' is both glass (illum " + std::to_string(e.illum) +
                                     ") and an emitter; it is taken as a diffuse emitter"});
    return false;
  }
  m.kind = MaterialKind::Glass;
  m.ior = e.ni && *e.ni > 1 ? *e.ni : 1.52;
  if (!(m.ior <= 4)) throw invalid(e.where, "material '" + name + "': Ni " + std::to_string(m.ior) + " is not in [1, 4]");
  if (tint.max() > 1) {
    warnings.push_back({e.where, "material '" + name + "': a transmission above 1 is clamped to 1"});
    tint = {std::min(tint.r, 1.0), std::min(tint.g, 1.0), std::min(tint.b, 1.0)};
  }
  m.transmittance = pane_limit(m.ior) * tint;
  m.reflectance = {};
  return true;
}

// The MTL mirror and glass rules and the clamps, documented in import.hpp.
Material to_material(const std::string& name, const MtlEntry& e, Diagnostics& warnings) {
  Material m;
  m.name = name;
  m.emission = e.ke;
  if (std::min({e.kd.r, e.kd.g, e.kd.b}) < 0) throw invalid(e.where, "material '" + name + "': Kd is negative");
  if (std::min({e.ke.r, e.ke.g, e.ke.b}) < 0) throw invalid(e.where, "material '" + name + "': Ke is negative");
  if (read_glass(name, e, warnings, m)) {
    if (e.map_kd) warnings.push_back({e.map_kd->where, "material '" + name + "': glass's map_Kd is not modelled; ignored"});
    return m;
  }
  const bool mirror = e.illum == 3 || e.illum == 5 || (e.ns >= 1000 && e.ks.max() > 0);
  if (mirror && m.emits()) {
    warnings.push_back({e.where, "material '" + name + "' is both a mirror and an emitter; it is taken as a diffuse emitter"});
  } else if (mirror) {
    m.kind = MaterialKind::Mirror;
    if (e.map_kd) warnings.push_back({e.map_kd->where, "material '" + name + "': a mirror's map_Kd is not modelled; ignored"});
    m.reflectance = e.ks.max() > 0 ? e.ks : Color{1, 1, 1};
    if (m.reflectance.max() > 1) {
      warnings.push_back({e.where, "material '" + name + "': mirror reflectance above 1 is clamped to 1"});
      m.reflectance = {std::min(m.reflectance.r, 1.0), std::min(m.reflectance.g, 1.0), std::min(m.reflectance.b, 1.0)};
    }
    return m;
  }
  m.reflectance = e.kd;
  if (e.map_kd) {
    // Kd multiplies map_Kd (MTL spec); the product is held below 1 where it is looked up
    // (Scene::reflectance_at), so Kd 1 with a texture is the texture itself.
    m.reflectance = {std::min(e.kd.r, 1.0), std::min(e.kd.g, 1.0), std::min(e.kd.b, 1.0)};
  } else if (m.reflectance.max() >= 1) {
    // Kd 1 1 1 is common in files; the radiance series needs rho < 1 (a clamp with a
    // warning, never a silent change: docs/ALGORITHM.md, where qmcrad departs).
    constexpr double kMax = 0.999;
    warnings.push_back({e.where, "material '" + name + "': Kd " + std::to_string(m.reflectance.max()) +
                                     " >= 1 is clamped to 0.999; " + detail::kWhiteHint + ", e.g. Kd 0.8"});
    m.reflectance = {std::min(m.reflectance.r, kMax), std::min(m.reflectance.g, kMax), std::min(m.reflectance.b, kMax)};
  }
  return m;
}

}  // namespace qmcrad::scene::detail
