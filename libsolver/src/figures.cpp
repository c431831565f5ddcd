// A run's figures as JSON (solve.hpp, run_figures_json): the one place that says what
// qmcrad-preprocess --json and the Python module's Solution.figures report of a run.

#include <algorithm>
#include <string>

#include <nlohmann/json.hpp>

#include "qmcrad/scene/photometry.hpp"
#include "qmcrad/solver/cluster.hpp"
#include "qmcrad/solver/emitters.hpp"
#include "qmcrad/solver/photometry.hpp"
#include "qmcrad/solver/refine.hpp"
#include "qmcrad/solver/solve.hpp"

namespace qmcrad::solver {

namespace {

using json = nlohmann::json;

// The clusters (cluster.hpp): their min_hits (0: none), how many, and the pieces in them.
json cluster_figures(const Solution& solution, const scene::Scene& scene) {
  const ClusterCounts n = count_clusters(solution.clusters(scene));
  return {{"min_hits", solution.settings.cluster_hits}, {"clusters", n.clusters}, {"pieces", n.pieces}};
}

// The element mesh: how it was decided (the pilot's report), or that it was resumed.
json refine_figures(const Solver& solver, const scene::Scene& scene, bool resumed) {
  const RefineOptions& refine = solver.options().refine;
  json j = {{"mode", !resumed ? refine_name(refine) : (solver.mesh() ? "resumed elements" : "none")}};
  const auto& r = solver.report().refine;
  if (!r) return j;
  j["tolerance"] = refine.tolerance;
  j["max_level"] = refine.max_level;
  j["max_elements"] = refine.max_elements ? refine.max_elements : default_max_elements(scene.triangle_count());
  j["pilot_paths"] = r->pilot_paths;
  j["pilot_cells"] = r->cells;
  j["budget_price"] = r->lambda;
  // One step today: the mesh is decided once, after the pilot.
  j["history"] = json::array({{{"paths", r->pilot_paths},
                               {"elements_before", scene.triangle_count()},
                               {"elements", r->elements},
                               {"splits", r->splits},
                               {"per_level", r->per_level}}});
  return j;
}

json summary(const PhotometrySummary& x) {
  return json{{"name", x.name},
              {"elements", x.elements},
              {"area_m2", x.area},
              {"illuminance_min_lux", x.e_min},
              {"illuminance_mean_lux", x.e_mean},
              {"illuminance_max_lux", x.e_max},
              {"uniformity_u0", x.u0},
              {"luminance_mean_cd_m2", x.l_mean}};
}

// The emitters by kind (qmcrad-preprocess --json's "lights").
json lights(const scene::Scene& scene) {
  json out = json::array();
  for (const LightSummary& l : light_summary(scene)) {
    json entry = {{"kind", l.kind},
                  {"name", l.name},
                  {"count", l.count},
                  {"flux_w", {l.flux.r, l.flux.g, l.flux.b}},
                  {"lumens", scene::kLuminousEfficacy * scene::luma(l.flux)}};
    if (l.illuminance_lux > 0) entry["illuminance_lux"] = l.illuminance_lux;
    if (l.placed) {
      entry["altitude_deg"] = l.altitude_deg;
      entry["azimuth_deg"] = l.azimuth_deg;
    }
    out.push_back(entry);
  }
  return out;
}

// Illuminance (lx) and luminance (cd/m^2) over all elements, per material and per named
// surface (photometry.hpp gives the convention).
json photometry_figures(const Photometry& ph) {
  json by_material = json::array(), by_surface = json::array();
  for (const auto& x : ph.by_material) by_material.push_back(summary(x));
  for (const auto& x : ph.by_surface) by_surface.push_back(summary(x));
  return {{"convention", "Y = 0.2126 R + 0.7152 G + 0.0722 B (Rec.709 primaries, D65), 179 lm/W"},
          {"all", summary(ph.all)},
          {"by_material", by_material},
          {"by_surface", by_surface}};
}

}  // namespace

std::string run_figures_json(const Solver& solver, const Solution& solution, const scene::Scene& scene, bool resumed) {
  const auto& T = solution.tallies;
  const SolverSettings& settings = solution.settings;
  const SolveReport& sr = solver.report();
  json j;
  j["paths"] = T.paths;
  j["rays"] = T.rays;
  j["seconds"] = solution.seconds;
  j["rays_per_second"] = static_cast<double>(T.rays) / std::max(solution.seconds, 1e-12);
  j["paths_per_second"] = static_cast<double>(T.paths) / std::max(solution.seconds, 1e-12);
  j["bounces"] = settings.bounces;
  j["dimensions"] = sr.dimensions;
  j["native_dimensions"] = sr.native_dimensions;
  j["sequence"] = settings.sequence;
  j["seed"] = settings.seed;
  j["analytic"] = settings.analytic;
  j["termination"] = std::string(termination_name(settings.termination));
  j["layout"] = std::string(layout_name(settings.layout));
  j["threads"] = solver.options().threads;
  j["triangles"] = scene.triangle_count();
  j["elements"] = solver.mesh() ? solver.mesh()->size() : scene.triangle_count();
  j["refine"] = refine_figures(solver, scene, resumed);
  j["escaped_fraction"] = T.fraction_of_emitted(T.escaped);
  j["truncated_fraction"] = T.fraction_of_emitted(T.truncated);
  j["back_face_hits"] = T.back_face_hits;
  j["unhit_triangles"] = solution.unhit_triangles(scene);
  j["clusters"] = cluster_figures(solution, scene);
  j["delta_e"] = sr.delta_e;
  j["replicates"] = settings.replicates;
  j["error_estimate"] = sr.error_estimate;
  j["terminated_at"] = sr.stopped_at ? json(*sr.stopped_at) : json(nullptr);
  j["lights"] = lights(scene);
  j["photometry"] = photometry_figures(photometry(solution, scene));
  return j.dump();
}

std::string photometry_json(const Photometry& photometry) { return photometry_figures(photometry).dump(); }

std::string lights_json(const scene::Scene& scene) { return lights(scene).dump(); }

}  // namespace qmcrad::solver
