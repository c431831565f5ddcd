#pragma once
// qmcrad-render --weather: a year of daylight at a scene's grids or points from a
// daylight-coefficient solution (solver/annual.hpp; docs/DAYLIGHT.md, "A year").

#include <optional>
#include <string>

#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/annual.hpp"
#include "qmcrad/solver/render.hpp"
#include "qmcrad/solver/solution.hpp"

namespace qmcrad::apps {

struct AnnualRequest {
  std::string weather;                        ///< the .epw or .wea file
  solver::Schedule schedule;                  ///< the occupied hours
  solver::AnnualThresholds thresholds;        ///< the metrics' levels (LM-83's by default)
  std::optional<unsigned> hour;               ///< 1 to 8760: that hour's illuminance alone
  std::string grids, points, output;          ///< --grids DIR, or --points IN.csv with -o OUT.csv
  double ground_reflectance = 0.2;            ///< the ground's, lit by each hour's sky and sun
  std::string blinds_scene, blinds_solution;  ///< LM-83's blinds: the scene with them closed and its solution
  solver::BlindsRule blinds_rule;
  bool json = false;
};

/// "FROM-TO" in hours (e.g. "8-18"); throws BadCommandLine naming the text.
solver::Schedule parse_schedule(const std::string& text);
/// --da LX[,SHARE%], --ase LX,HOURS, --udi LOW,HIGH into thresholds (empty: kept); throws
/// BadCommandLine naming the option and its text.
/// --blinds-rule LX,PERCENT into rule; throws BadCommandLine naming its text.
void parse_blinds_rule(const std::string& text, solver::BlindsRule& rule);
void parse_thresholds(const std::string& da, const std::string& ase, const std::string& udi, solver::AnnualThresholds& t);

/// The year (or the hour) at the scene's grids (NAME-hourly.csv, NAME-annual.csv, the DA
/// and ASE plans, grids.md) or at the points; prints the summary (or JSON).
int run_annual(const AnnualRequest& request, const scene::Scene& scene, const solver::Solution& solution,
               const solver::RenderOptions& options);

}  // namespace qmcrad::apps
