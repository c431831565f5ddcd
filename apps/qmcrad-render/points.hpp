#pragma once
// Illuminance at points (qmcrad-render --points): a CSV of positions and normals in, the
// same rows out with the irradiance of the gather pass added.

#include <optional>
#include <string>
#include <vector>

#include "qmcrad/solver/render.hpp"

namespace qmcrad::apps {

// A points file: its header and rows as written, and per row the point.
struct PointsFile {
  std::string header;
  std::vector<std::string> rows;
  std::vector<solver::IrradiancePoint> points;
};

// Reads a CSV with a header naming x, y, z, nx, ny, nz (any order; other columns are kept).
// Throws scene::SceneError (Invalid) naming the file, line and column of a bad value.
PointsFile read_points(const std::string& path);

// The daylight factor's columns of point e for the reference E_h (lx): ",df_sky,df_ground,
// df_reflected,daylight_factor", each % of E_h: the sky seen directly (through panes: the
// sky component), the ground seen directly (its part of the externally reflected
// component), the light the scene's surfaces reflect (inside and outside: the internally
// reflected component and the rest of the external one), and their sum, 100 E / E_h.
std::string daylight_factor_columns(const solver::PointIrradiance& e, double reference);

// The rows with illuminance_lux, direct_lux, indirect_lux (photopic, 179 lm/W) and
// irradiance_r, _g, _b (W/m^2) appended, and the daylight factor's columns
// (daylight_factor_columns; scene::daylight_factor_reference) where there is a reference;
// written atomically.
void write_points(const std::string& path, const PointsFile& in, const std::vector<solver::PointIrradiance>& e,
                  std::optional<double> df_reference);

}  // namespace qmcrad::apps
