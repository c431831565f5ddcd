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

// The rows with illuminance_lux, direct_lux, indirect_lux (photopic, 179 lm/W) and
// irradiance_r, _g, _b (W/m^2) appended, and daylight_factor (%: 100 E / df_reference,
// scene::daylight_factor_reference) where there is a reference; written atomically.
void write_points(const std::string& path, const PointsFile& in, const std::vector<solver::PointIrradiance>& e,
                  std::optional<double> df_reference);

}  // namespace qmcrad::apps
