#include "annual.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "qmcrad/scene/files.hpp"
#include "qmcrad/scene/grids.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/scene/sky_patches.hpp"
#include "qmcrad/scene/weather.hpp"
#include "qmcrad/solver/solution_file.hpp"

#include "common/cli.hpp"
#include "common/ray_casting.hpp"
#include "common/timing.hpp"
#include "grids.hpp"
#include "points.hpp"

namespace qmcrad::apps {

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;

namespace {

constexpr std::size_t kHours = sc::kHoursPerYear;
constexpr int kOk = 0;

// The figures of a set of points (a grid's, or all of --points).
struct Set {
  std::string name;
  std::size_t first = 0, count = 0;  // its points in the year's
  sc::GridPoints gp;                 // a grid's (none for --points)
  PointsFile file;                   // --points': its header and rows
};

// The metrics' names from their thresholds: LM-83's by default (da_300, sda_300_50,
// ase_1000_250, udi's below_100, 100_3000, above_3000), the given values otherwise.
struct Names {
  std::string da, sda, ase, ase_hours, below, useful, above, sda_title, ase_title, below_title, useful_title, above_title;
};
Names names_of(const sv::AnnualThresholds& t) {
  auto f = [](const char* format, double a, double b = 0) {
    char buf[96];
    std::snprintf(buf, sizeof buf, format, a, b);
    return std::string(buf);
  };
  return {f("da_%g", t.da),
          f("sda_%g_%g", t.da, 100 * t.sda_share),
          f("ase_%g_%g", t.ase, t.ase_hours),
          f("ase_%g_hours", t.ase),
          f("below_%g", t.udi_low),
          f("%g_%g", t.udi_low, t.udi_high),
          f("above_%g", t.udi_high),
          f("sDA %g/%g%%", t.da, 100 * t.sda_share),
          f("ASE %g,%gh", t.ase, t.ase_hours),
          f("UDI < %g lx", t.udi_low),
          f("UDI %g-%g lx", t.udi_low, t.udi_high),
          f("UDI > %g lx", t.udi_high)};
}

// A's metrics over the points of one set.
sv::AnnualMetrics set_metrics(const sv::AnnualIlluminance& year, const Set& set, const sc::Weather& weather,
                              const sv::Schedule& schedule, const sv::AnnualThresholds& thresholds) {
  sv::AnnualIlluminance part;
  part.points = set.count;
  part.total.assign(year.total.begin() + static_cast<std::ptrdiff_t>(set.first * kHours),
                    year.total.begin() + static_cast<std::ptrdiff_t>((set.first + set.count) * kHours));
  part.direct_sun.assign(year.direct_sun.begin() + static_cast<std::ptrdiff_t>(set.first * kHours),
                         year.direct_sun.begin() + static_cast<std::ptrdiff_t>((set.first + set.count) * kHours));
  part.diffuse_horizontal = year.diffuse_horizontal;
  if (!year.closed.empty())
    part.closed.assign(year.closed.begin() + static_cast<std::ptrdiff_t>(set.first * kHours),
                       year.closed.begin() + static_cast<std::ptrdiff_t>((set.first + set.count) * kHours));
  return sv::annual_metrics(part, weather, schedule, thresholds);
}

std::string point_columns(const sc::Vec3& x) {
  char b[96];
  std::snprintf(b, sizeof b, "%.9g,%.9g,%.9g", x.x + 0.0, x.y + 0.0, x.z + 0.0);
  return b;
}

// NAME-hourly.csv: a row a point, x, y, z, then h0001 ... h8760 (lx).
std::string hourly_csv(const sv::AnnualIlluminance& year, const Set& set, const std::vector<sv::IrradiancePoint>& pts) {
  std::string out = "x,y,z";
  char b[32];
  for (std::size_t h = 1; h <= kHours; ++h) {
    std::snprintf(b, sizeof b, ",h%04zu", h);
    out += b;
  }
  out += '\n';
  for (std::size_t i = set.first; i < set.first + set.count; ++i) {
    out += point_columns(pts[i].x);
    for (std::size_t h = 0; h < kHours; ++h) {
      std::snprintf(b, sizeof b, ",%.5g", static_cast<double>(year.total[i * kHours + h]));
      out += b;
    }
    out += '\n';
  }
  return out;
}

// NAME-annual.csv: a row a point, its grid cell and position (or the points file's own
// columns), and its metrics.
std::string annual_csv(const sv::AnnualMetrics& m, const Names& n, const Set& set, const std::vector<sv::IrradiancePoint>& pts,
                       const PointsFile* file = nullptr) {
  const std::string metrics =
      n.da + "," + n.ase_hours + ",udi_" + n.below + ",udi_" + n.useful + ",udi_" + n.above + ",mean_lux\n";
  std::string out = (file ? file->header + "," : std::string("i,j,x,y,z,")) + metrics;
  char b[256];
  for (std::size_t k = 0; k < set.count; ++k) {
    const sv::PointMetrics& p = m.points[k];
    if (file) {
      out += file->rows[k] + ",";
    } else {
      std::snprintf(b, sizeof b, "%u,%u,", set.gp.points[k].i, set.gp.points[k].j);
      out += b + point_columns(pts[set.first + k].x) + ",";
    }
    std::snprintf(b, sizeof b, "%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", p.da, p.ase_hours, p.udi_below, p.udi_useful, p.udi_above,
                  p.mean);
    out += b;
  }
  return out;
}

constexpr const char* kEnLevels[4] = {"none", "minimum", "medium", "high"};

nlohmann::json metrics_json(const sv::AnnualMetrics& m, const Names& n) {
  const sv::En17037& en = m.en17037;
  nlohmann::json levels = nlohmann::json::array();
  for (std::size_t l = 0; l < 3; ++l)
    levels.push_back({{"level", kEnLevels[l + 1]},
                      {"target_lux", sv::En17037::kTarget[l]},
                      {"target_hours_share", en.target_share[l]},
                      {"minimum_lux", sv::En17037::kMinimum[l]},
                      {"minimum_hours_share", en.minimum_share[l]}});
  return {{n.sda, m.sda},
          {n.ase, m.ase},
          {"udi", {{n.below, m.udi_below}, {n.useful, m.udi_useful}, {n.above, m.udi_above}}},
          {"mean_lux", m.mean},
          {"en17037", {{"level", kEnLevels[en.level]}, {"daylight_hours", en.daylight_hours}, {"levels", levels}}}};
}

// The scene's grids, or the points file's points, in one list.
std::vector<Set> sets_of(const AnnualRequest& r, const sc::Scene& scene, std::vector<sv::IrradiancePoint>& pts) {
  std::vector<Set> sets;
  if (!r.points.empty()) {
    Set s{"points", 0, 0, {}, read_points(r.points)};
    pts = s.file.points;
    s.count = pts.size();
    sets.push_back(std::move(s));
    return sets;
  }
  if (scene.grids().empty()) throw BadCommandLine("--grids: the scene has no [[grids]]");
  for (const sc::Grid& g : scene.grids()) {
    Set s{g.name, pts.size(), 0, sc::grid_points(scene, g), {}};
    if (s.gp.points.empty())
      throw sc::SceneError(sc::SceneError::Kind::Invalid, {g.where, 0}, "grid '" + g.name + "' has no points");
    for (const sc::GridPoint& p : s.gp.points) pts.push_back({p.x, p.n});
    s.count = s.gp.points.size();
    sets.push_back(std::move(s));
  }
  return sets;
}

// --hour H: that hour's illuminance, per grid NAME-hHHHH.csv and its plan, or the points' CSV.
void write_hour(const AnnualRequest& r, const sv::AnnualIlluminance& year, const std::vector<Set>& sets,
                const std::vector<sv::IrradiancePoint>& pts, nlohmann::json& j) {
  const std::size_t h = *r.hour - 1;
  char tag[16];
  std::snprintf(tag, sizeof tag, "h%04zu", h + 1);
  for (const Set& s : sets) {
    std::string csv = "x,y,z,illuminance_lux,direct_sun_lux\n";
    std::vector<double> lux;
    for (std::size_t i = s.first; i < s.first + s.count; ++i) {
      char b[64];
      std::snprintf(b, sizeof b, ",%.6g,%.6g\n", static_cast<double>(year.total[i * kHours + h]),
                    static_cast<double>(year.direct_sun[i * kHours + h]));
      csv += point_columns(pts[i].x) + b;
      lux.push_back(static_cast<double>(year.total[i * kHours + h]));
    }
    double sum = 0;
    for (const double v : lux) sum += v;
    const std::string path = r.points.empty() ? r.grids + "/" + file_name(s.name) + "-" + tag + ".csv" : r.output;
    sc::write_file_atomic(path, csv);
    nlohmann::json g = {
        {"name", s.name}, {"points", s.count}, {"illuminance_mean_lux", sum / static_cast<double>(s.count)}, {"csv", path}};
    if (r.points.empty()) {
      const std::string plan = r.grids + "/" + file_name(s.name) + "-" + tag + ".png";
      write_plan(s.gp, lux, plan, s.name);
      g["plan"] = plan;
    }
    j["grids"].push_back(g);
  }
}

// The year: per grid its hourly and annual CSVs and its DA and ASE plans, and grids.md
// (or the points' annual CSV).
void write_year(const AnnualRequest& r, const sv::AnnualIlluminance& year, const std::vector<Set>& sets,
                const std::vector<sv::IrradiancePoint>& pts, const sc::Weather& weather, nlohmann::json& j) {
  char hours[64];
  std::snprintf(hours, sizeof hours, "%g to %g h", r.schedule.from, r.schedule.to);
  const Names n = names_of(r.thresholds);
  std::string notes;
  std::string md = "Annual daylight from " + r.weather + " (" + weather.place + "), occupied hours " + hours +
                   " local standard time\n\n| grid | points | " + n.sda_title + " | " + n.ase_title + " | " + n.below_title +
                   " | " + n.useful_title + " | " + n.above_title +
                   " | mean (lx) | EN 17037 |\n|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const Set& s : sets) {
    const sv::AnnualMetrics m = set_metrics(year, s, weather, r.schedule, r.thresholds);
    j["occupied_hours"] = m.occupied_hours;
    nlohmann::json g = metrics_json(m, n);
    g["name"] = s.name;
    g["points"] = s.count;
    if (!year.closed.empty()) g["blinds_closed_hours"] = m.closed_hours;
    if (!r.points.empty()) {
      sc::write_file_atomic(r.output, annual_csv(m, n, s, pts, &s.file));
      g["csv"] = r.output;
    } else {
      const std::string base = r.grids + "/" + file_name(s.name);
      sc::write_file_atomic(base + "-hourly.csv", hourly_csv(year, s, pts));
      sc::write_file_atomic(base + "-annual.csv", annual_csv(m, n, s, pts));
      std::vector<double> da, ase;
      for (const sv::PointMetrics& p : m.points) da.push_back(100 * p.da), ase.push_back(p.ase_hours);
      char what[96];
      std::snprintf(what, sizeof what, "daylight autonomy DA%g", r.thresholds.da);
      write_plan(s.gp, da, base + "-da.png", s.name, "%", what);
      std::snprintf(what, sizeof what, "occupied hours of direct sun above %g lx", r.thresholds.ase);
      write_plan(s.gp, ase, base + "-ase.png", s.name, "h", what);
      g["hourly_csv"] = base + "-hourly.csv";
      g["annual_csv"] = base + "-annual.csv";
      g["da_plan"] = base + "-da.png";
      g["ase_plan"] = base + "-ase.png";
    }
    char b[256];
    std::snprintf(b, sizeof b, "| %s | %zu | %.1f%% | %.1f%% | %.1f%% | %.1f%% | %.1f%% | %.4g | %s |\n", s.name.c_str(), s.count,
                  100 * m.sda, 100 * m.ase, 100 * m.udi_below, 100 * m.udi_useful, 100 * m.udi_above, m.mean,
                  kEnLevels[m.en17037.level]);
    md += b;
    if (!year.closed.empty()) {
      std::snprintf(b, sizeof b,
                    "\n'%s': blinds closed in %.0f of the %zu occupied hours (LM-83: more than %g%% of the "
                    "points in direct sun above %g lx); ASE without them.\n",
                    s.name.c_str(), m.closed_hours, m.occupied_hours, 100 * r.blinds_rule.share, r.blinds_rule.level);
      notes += b;
    }
    j["grids"].push_back(g);
  }
  md += notes;
  if (r.points.empty()) {
    sc::write_file_atomic(r.grids + "/grids.md", md);
    j["table"] = r.grids + "/grids.md";
  }
}

void print_summary(const AnnualRequest& r, const nlohmann::json& j) {
  std::printf("%s: %zu hours of daylight, %zu with the sun; %.2f s\n", r.weather.c_str(), j["lit_hours"].get<std::size_t>(),
              j["sun_hours"].get<std::size_t>(), j["seconds"].get<double>());
  for (const auto& g : j["grids"]) {
    if (r.hour) {
      std::printf("'%s' at hour %u: mean %.4g lx\nwrote %s\n", g["name"].get<std::string>().c_str(), *r.hour,
                  g["illuminance_mean_lux"].get<double>(), g["csv"].get<std::string>().c_str());
      continue;
    }
    const Names n = names_of(r.thresholds);
    std::printf("'%s': %s %.1f%%, %s %.1f%%, %s %.1f%% of the occupied hours, mean %.4g lx; EN 17037: %s\n",
                g["name"].get<std::string>().c_str(), n.sda_title.c_str(), 100 * g[n.sda].get<double>(), n.ase_title.c_str(),
                100 * g[n.ase].get<double>(), n.useful_title.c_str(), 100 * g["udi"][n.useful].get<double>(),
                g["mean_lux"].get<double>(), g["en17037"]["level"].get<std::string>().c_str());
    if (g.contains("blinds_closed_hours"))
      std::printf("'%s': blinds closed in %.0f occupied hours\n", g["name"].get<std::string>().c_str(),
                  g["blinds_closed_hours"].get<double>());
    for (const char* key : {"csv", "hourly_csv", "annual_csv", "da_plan", "ase_plan"})
      if (g.contains(key)) std::printf("wrote %s\n", g[key].get<std::string>().c_str());
  }
  if (j.contains("table")) std::printf("wrote %s\n", j["table"].get<std::string>().c_str());
}

}  // namespace

sv::Schedule parse_schedule(const std::string& text) {
  const std::size_t dash = text.find('-');
  sv::Schedule s;
  try {
    if (dash == std::string::npos) throw std::invalid_argument("no dash");
    std::size_t used = 0;
    s.from = std::stod(text.substr(0, dash), &used);
    if (used != dash) throw std::invalid_argument("junk");
    const std::string to = text.substr(dash + 1);
    s.to = std::stod(to, &used);
    if (used != to.size()) throw std::invalid_argument("junk");
  } catch (const std::exception&) {
    throw BadCommandLine("--schedule '" + text + "': give FROM-TO in hours of local standard time, e.g. 8-18");
  }
  if (!(s.from >= 0 && s.from < s.to && s.to <= 24))
    throw BadCommandLine("--schedule '" + text + "': FROM must be before TO, both in 0 to 24 hours");
  return s;
}

namespace {

// "A" or "A,B" of positive numbers (b stays as it is when one is given).
void pair_of(const std::string& option, const std::string& text, double& a, double& b, bool two) {
  std::vector<double> v;
  std::size_t start = 0;
  try {
    for (;;) {
      const std::size_t comma = text.find(',', start);
      const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      std::size_t used = 0;
      v.push_back(std::stod(part, &used));
      if (used != part.size() || !(v.back() > 0) || !std::isfinite(v.back())) throw std::invalid_argument(part);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  } catch (const std::exception&) {
    v.clear();
  }
  if (v.empty() || v.size() > 2 || (two && v.size() != 2))
    throw BadCommandLine(option + " '" + text + "': " + (two ? "two positive numbers, A,B" : "a positive number, or two: A,B"));
  a = v[0];
  if (v.size() == 2) b = v[1];
}

}  // namespace

void parse_blinds_rule(const std::string& text, sv::BlindsRule& rule) {
  double percent = 100 * rule.share;
  pair_of("--blinds-rule", text, rule.level, percent, true);
  if (!(percent < 100)) throw BadCommandLine("--blinds-rule '" + text + "': the share of the points is a per cent, below 100");
  rule.share = percent / 100;
}

void parse_thresholds(const std::string& da, const std::string& ase, const std::string& udi, sv::AnnualThresholds& t) {
  if (!da.empty()) {
    double share = 100 * t.sda_share;
    pair_of("--da", da, t.da, share, false);
    if (!(share <= 100)) throw BadCommandLine("--da '" + da + "': the share of the occupied hours is a per cent, at most 100");
    t.sda_share = share / 100;
  }
  if (!ase.empty()) pair_of("--ase", ase, t.ase, t.ase_hours, true);
  if (!udi.empty()) {
    pair_of("--udi", udi, t.udi_low, t.udi_high, true);
    if (!(t.udi_low < t.udi_high)) throw BadCommandLine("--udi '" + udi + "': LOW must be below HIGH");
  }
}

int run_annual(const AnnualRequest& r, const sc::Scene& scene, const sv::Solution& solution, const sv::RenderOptions& options) {
  if (!solution.basis)
    throw BadCommandLine("--weather needs a daylight-coefficient solution (qmcrad-preprocess --daylight-coefficients)");
  const sc::Weather weather = sc::read_weather(r.weather);
  if (scene.site() && (std::abs(scene.site()->latitude - weather.site.latitude) > 1 ||
                       std::abs(scene.site()->longitude - weather.site.longitude) > 1))
    std::fprintf(stderr,
                 "qmcrad-render: note: %s is of latitude %.2f, longitude %.2f; the scene's [site] of %.2f, %.2f: the sun "
                 "follows the weather file's\n",
                 r.weather.c_str(), weather.site.latitude, weather.site.longitude, scene.site()->latitude,
                 scene.site()->longitude);
  const auto t0 = std::chrono::steady_clock::now();
  if (r.points.empty()) std::filesystem::create_directories(r.grids);
  std::vector<sv::IrradiancePoint> pts;
  const std::vector<Set> sets = sets_of(r, scene, pts);
  sv::AnnualOptions o;
  o.render = options;
  o.ground_reflectance = r.ground_reflectance;
  const auto year_of = [&](const sc::Scene& s, const sv::Solution& sol) {
    const sc::Scene unit = sc::unit_sky_scene(s);
    const sc::RayCaster caster(unit, ray_caster_options());
    // Each function's radiance (not in the file: from its tallies).
    sv::Solution dc = sol;
    if (dc.per_triangle())
      dc.compute_radiance(unit);
    else
      dc.compute_radiance(unit, sv::ElementMesh(*dc.elements, unit.triangle_count()));
    return sv::annual_illuminance(unit, caster, dc, pts, weather, o);
  };
  sv::AnnualIlluminance year = year_of(scene, solution);
  if (!r.blinds_scene.empty()) {
    // LM-83's blinds: the scene with them drawn, its own daylight-coefficient solution.
    const sc::Scene closed = sc::load_scene(r.blinds_scene).scene;
    const sv::Solution closed_dc = sv::read_solution(r.blinds_solution);
    if (!closed_dc.basis) throw BadCommandLine("--blinds: " + r.blinds_solution + " is not a daylight-coefficient solution");
    if (!closed.site()) throw BadCommandLine("--blinds: " + r.blinds_scene + " has no [site]");
    sv::check_matches(closed_dc, sc::unit_sky_scene(closed, nullptr, closed_dc.basis->suns, closed_dc.basis->sun_illuminance),
                      r.blinds_solution);
    std::vector<sv::PointRange> areas;
    for (const Set& set : sets) areas.push_back({set.first, set.count});
    year = sv::with_blinds(year, year_of(closed, closed_dc), areas, r.blinds_rule);
  }
  nlohmann::json j = {{"weather", r.weather},
                      {"place", weather.place},
                      {"lit_hours", year.lit_hours},
                      {"sun_hours", year.sun_hours},
                      {"sun_below_horizon_with_direct_light", year.sun_below},
                      {"grids", nlohmann::json::array()}};
  if (r.hour)
    write_hour(r, year, sets, pts, j);
  else
    write_year(r, year, sets, pts, weather, j);
  j["seconds"] = seconds_since(t0);
  if (r.json)
    std::printf("%s\n", j.dump(2).c_str());
  else
    print_summary(r, j);
  return kOk;
}

}  // namespace qmcrad::apps
