#include "points.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "qmcrad/scene/error.hpp"
#include "qmcrad/scene/files.hpp"
#include "qmcrad/scene/photometry.hpp"

namespace qmcrad::apps {

namespace {

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::string f;
  std::istringstream in(line);
  while (std::getline(in, f, ',')) {
    const auto a = f.find_first_not_of(" \t"), b = f.find_last_not_of(" \t\r");
    out.push_back(a == std::string::npos ? "" : f.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

scene::SceneError bad(const std::string& path, std::size_t line, const std::string& what) {
  return {scene::SceneError::Kind::Invalid, {path, line}, what};
}

}  // namespace

PointsFile read_points(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw scene::SceneError(scene::SceneError::Kind::Unreadable, {path, 0}, "cannot open the points file");
  PointsFile out;
  std::string line;
  std::size_t number = 0;
  std::array<std::size_t, 6> column{};
  const char* names[] = {"x", "y", "z", "nx", "ny", "nz"};
  std::size_t width = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find('"') != std::string::npos) throw bad(path, number, "a quoted field: the points file is plain CSV (no quotes)");
    if (number == 1) {
      const std::vector<std::string> head = fields(line);
      width = head.size();
      for (std::size_t k = 0; k < 6; ++k) {
        std::size_t found = head.size();
        for (std::size_t i = 0; i < head.size(); ++i)
          if (head[i] == names[k]) found = i;
        if (found == head.size())
          throw bad(path, 1, std::string("the header names no column '") + names[k] + "' (needs x,y,z,nx,ny,nz)");
        column[k] = found;
      }
      out.header = line;
      continue;
    }
    if (line.find_first_not_of(" \t") == std::string::npos) continue;  // blank lines
    const std::vector<std::string> f = fields(line);
    if (f.size() != width)
      throw bad(path, number, std::to_string(f.size()) + " fields where the header has " + std::to_string(width));
    double v[6];
    for (std::size_t k = 0; k < 6; ++k) {
      const std::string& text = f[column[k]];
      std::size_t used = 0;
      try {
        v[k] = std::stod(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != text.size() || !std::isfinite(v[k]))
        throw bad(path, number, std::string("column ") + names[k] + ": '" + text + "' is not a finite number");
    }
    if (!(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] > 0)) throw bad(path, number, "the normal (nx, ny, nz) is the zero vector");
    out.rows.push_back(line);
    out.points.push_back({{v[0], v[1], v[2]}, {v[3], v[4], v[5]}});
  }
  if (number == 0) throw bad(path, 0, "empty: a header line (x,y,z,nx,ny,nz) is needed");
  return out;
}

std::string daylight_factor_columns(const solver::PointIrradiance& e, double reference) {
  char buf[160];
  const double f = 100 / reference;
  std::snprintf(buf, sizeof buf, ",%.9g,%.9g,%.9g,%.9g", f * scene::illuminance_lux(e.sky), f * scene::illuminance_lux(e.ground),
                f * scene::illuminance_lux(e.indirect), f * scene::illuminance_lux(e.total()));
  return buf;
}

void write_points(const std::string& path, const PointsFile& in, const std::vector<solver::PointIrradiance>& e,
                  std::optional<double> df_reference) {
  std::string text = in.header + ",illuminance_lux,direct_lux,indirect_lux,irradiance_r,irradiance_g,irradiance_b" +
                     (df_reference ? ",df_sky,df_ground,df_reflected,daylight_factor\n" : "\n");
  char buf[256];
  for (std::size_t i = 0; i < in.rows.size(); ++i) {
    const scene::Color t = e[i].total();
    std::snprintf(buf, sizeof buf, ",%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", scene::illuminance_lux(t),
                  scene::illuminance_lux(e[i].direct), scene::illuminance_lux(e[i].indirect), t.r, t.g, t.b);
    text += in.rows[i];
    text += buf;
    if (df_reference) {
      text += daylight_factor_columns(e[i], *df_reference);
    }
    text += '\n';
  }
  scene::write_file_atomic(path, text);
}

}  // namespace qmcrad::apps
