// qmcrad-mesh: what a scene's mesh contains, and its clean-up.
//
//   qmcrad-mesh check SCENE [--json] [--weld-tolerance T] [--no-self-intersections] [--verbose]
//   qmcrad-mesh clean IN -o OUT [--weld-tolerance T] [--split-crossings] [--json]   (or clean IN OUT)
//
// Exit codes: 0 clean, 1 warnings (no light among them), 2 unusable (invalid contents, or
// no face with an area),
// 3 bad command line, 4 unreadable (missing, not text, truncated).

#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "qmcrad/scene/export.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/scene/validate.hpp"

#include "common/cli.hpp"
#include "common/exit.hpp"
#include "common/ray_casting.hpp"
#include "common/timing.hpp"

namespace sc = qmcrad::scene;
using nlohmann::json;

namespace {

constexpr int kClean = 0, kWarnings = 1, kUnusable = 2, kBadCommandLine = 3, kUnreadable = 4;

json to_json(const sc::ValidationReport& r) {
  json j;
  j["vertices"] = r.vertices;
  j["triangles"] = r.triangles;
  j["materials"] = r.materials;
  j["lights"] = r.lights;
  j["light_sources"] = r.light_sources;
  j["total_area"] = r.total_area;
  j["weld_tolerance"] = r.weld_tolerance;
  j["degenerate_faces"] = r.degenerate_faces;
  j["duplicate_vertices"] = r.duplicate_vertices;
  j["duplicate_faces"] = r.duplicate_faces;
  j["coincident_faces"] = r.coincident_faces;
  j["back_to_back_faces"] = r.back_to_back_faces;
  j["non_manifold_edges"] = r.non_manifold_edges;
  j["boundary_edges"] = r.boundary_edges;
  j["inconsistent_edges"] = r.inconsistent_edges;
  j["self_intersections"] =
      r.self_intersections_checked ? json{{"crossing", r.self_crossings}, {"touching", r.self_touchings}} : json(nullptr);
  j["tiny_triangles"] = r.tiny_triangles;
  j["closed"] = r.closed;
  j["unusable"] = r.unusable;
  if (r.unusable) j["unusable_reason"] = r.unusable_reason;
  return j;
}

void print_report(const sc::ValidationReport& r, const std::string& title) {
  std::printf("%s\n", title.c_str());
  auto row = [](const char* name, std::size_t v, const char* meaning) {
    std::printf("  %-20s %10zu  %s\n", name, v, v ? meaning : "");
  };
  std::printf("  %-20s %10zu\n  %-20s %10zu\n  %-20s %10zu\n", "vertices", r.vertices, "triangles", r.triangles, "materials",
              r.materials);
  std::printf("  %-20s %10zu  %s\n", "lights", r.lights, r.lights + r.light_sources ? "" : sc::kNoLightHint);
  if (r.light_sources) std::printf("  %-20s %10zu\n", "light sources", r.light_sources);
  std::printf("  %-20s %10.4g m^2\n  %-20s %10.3g m\n", "total area", r.total_area, "weld tolerance", r.weld_tolerance);
  row("degenerate faces", r.degenerate_faces, "zero area or needles: run clean");
  row("duplicate vertices", r.duplicate_vertices, "within the weld tolerance: run clean");
  row("duplicate faces", r.duplicate_faces, "copies: run clean");
  row("coincident faces", r.coincident_faces, "overlap in one plane: light flickers between them");
  row("back-to-back faces", r.back_to_back_faces,
      "one-sided, a sheet's two sides: each seen from its side (renderers drawing both sides of a face flicker)");
  row("non-manifold edges", r.non_manifold_edges, "shared by 3+ faces");
  row("boundary edges", r.boundary_edges, "the scene is open: light leaks");
  row("inconsistent edges", r.inconsistent_edges, "mixed orientation: run clean");
  if (r.self_intersections_checked) {
    row("crossing faces", r.self_crossings, "face pairs passing through each other");
    row("touching faces", r.self_touchings, "face pairs in contact only (a column on a floor): harmless");
  } else {
    std::printf("  %-20s %10s\n", "self-intersections", "unchecked");
  }
  row("tiny triangles", r.tiny_triangles, "area < 1e-9 of the total: few paths hit them");
  std::printf("  %-20s %10s\n", "closed", r.closed ? "yes" : "no");
}

int exit_for(const sc::SceneError& e) { return e.kind() == sc::SceneError::Kind::Unreadable ? kUnreadable : kUnusable; }

int verdict(const sc::ValidationReport& r, bool import_warnings) {
  if (r.unusable) return kUnusable;
  return r.has_warnings() || import_warnings ? kWarnings : kClean;
}

// Long steps announce themselves on stderr when it is a terminal (never in pipes or logs).
void progress(const char* what, const std::string& path) {
  static const bool tty = isatty(STDERR_FILENO) != 0;
  if (tty) std::fprintf(stderr, "qmcrad-mesh: %s %s ...\n", what, path.c_str());
}

using qmcrad::apps::seconds_since;

// The import's warnings, then the report's own that are not counts (no light).
std::vector<std::string> warnings_of(const sc::Diagnostics& w, const sc::ValidationReport& r) {
  std::vector<std::string> all;
  for (const auto& d : w) all.push_back(d.str());
  if (r.lights + r.light_sources == 0 && !r.unusable) all.emplace_back(sc::kNoLightHint);
  return all;
}

void print_warnings(const std::vector<std::string>& w) {
  for (const auto& d : w) std::fprintf(stderr, "qmcrad-mesh: warning: %s\n", d.c_str());
}

int check(const std::string& path, const sc::ValidationOptions& options, bool as_json, bool verbose) {
  const auto t0 = std::chrono::steady_clock::now();
  progress("reading", path);
  const sc::LoadedScene loaded = sc::load_scene(path);
  const double import_s = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  progress("validating", path);
  const sc::ValidationReport r = sc::validate(loaded.scene, options);
  const double validate_s = seconds_since(t1);
  double bvh_s = -1;
  if (verbose) {
    progress("building the BVH of", path);
    bvh_s = sc::RayCaster(loaded.scene, qmcrad::apps::ray_caster_options()).build_seconds();
  }
  const int code = verdict(r, !loaded.warnings.empty());
  if (as_json) {
    json j = to_json(r);
    j["scene"] = path;
    char hex[20];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(loaded.scene.fingerprint()));
    j["fingerprint"] = hex;  // a string: JSON numbers lose 64-bit integers
    j["warnings"] = warnings_of(loaded.warnings, r);
    j["verdict"] = code == kClean ? "clean" : code == kWarnings ? "warnings" : "unusable";
    j["seconds"] = {{"import", import_s}, {"validate", validate_s}};
    if (verbose) j["seconds"]["bvh_build"] = bvh_s;
    std::printf("%s\n", j.dump(2).c_str());
    return code;
  }
  print_warnings(warnings_of(loaded.warnings, r));
  print_report(r, path);
  if (r.unusable)
    std::printf("unusable: %s\n", r.unusable_reason.c_str());
  else
    std::printf("%s\n", code == kClean ? "clean" : "usable, with warnings");
  if (verbose)
    std::fprintf(stderr, "qmcrad-mesh: import %.3f s, validation %.3f s, BVH build %.3f s\n", import_s, validate_s, bvh_s);
  return code;
}

int clean(const std::string& in, const std::string& out, double tolerance, bool split, bool as_json) {
  progress("reading", in);
  const sc::LoadedScene loaded = sc::load_scene(in);
  progress("validating", in);
  const sc::ValidationReport before = sc::validate(loaded.scene, {tolerance, true});
  progress("cleaning", in);
  const sc::CleanResult c = sc::clean(loaded.scene, {tolerance, split});
  progress("validating the result of", in);
  const sc::ValidationReport after = sc::validate(c.scene, {tolerance, true});
  progress("writing", out);
  sc::write_mesh(c.scene, out);
  // Crossings asked to be split and left (CGAL failed on them) are a warning: exit 1 at least.
  const int code = split && c.counts.split_left ? std::max(verdict(after, false), 1) : verdict(after, false);
  if (as_json) {
    json j;
    j["input"] = in;
    j["output"] = out;
    j["before"] = to_json(before);
    j["after"] = to_json(after);
    j["welded_vertices"] = c.counts.welded_vertices;
    j["dropped_degenerate"] = c.counts.dropped_degenerate;
    j["dropped_duplicates"] = c.counts.dropped_duplicates;
    j["flipped_faces"] = c.counts.flipped_faces;
    j["dropped_coincident"] = c.counts.dropped_coincident;
    j["coincident_left"] = c.counts.coincident_left;
    if (split)
      j["split_crossings"] = {{"faces", c.counts.split_faces},
                              {"pieces", c.counts.split_pieces},
                              {"covered", c.counts.split_covered},
                              {"left", c.counts.split_left},
                              {"error", c.counts.split_error.empty() ? json(nullptr) : json(c.counts.split_error)}};
    j["warnings"] = warnings_of(loaded.warnings, after);
    std::printf("%s\n", j.dump(2).c_str());
    return code;
  }
  print_warnings(warnings_of(loaded.warnings, after));
  if (split && c.counts.split_left)
    std::fprintf(stderr, "qmcrad-mesh: warning: --split-crossings: %zu crossing faces are left as they are: %s\n",
                 c.counts.split_left, c.counts.split_error.c_str());
  print_report(before, "before: " + in);
  print_report(after, "after: " + out);
  std::printf("welded %zu vertices, dropped %zu degenerate and %zu duplicate faces, flipped %zu faces\n",
              c.counts.welded_vertices, c.counts.dropped_degenerate, c.counts.dropped_duplicates, c.counts.flipped_faces);
  if (split)
    std::printf(
        "split %zu crossing faces into %zu along the lines where they meet, dropping %zu pieces under a later face in "
        "their plane; left %zu\n",
        c.counts.split_faces, c.counts.split_pieces, c.counts.split_covered, c.counts.split_left);
  std::printf("dropped %zu coincident faces (each within another of its material); left %zu coincident pairs%s\nwrote %s\n",
              c.counts.dropped_coincident, c.counts.coincident_left,
              c.counts.coincident_left ? " (different materials or partial overlaps: --split-crossings cuts them)" : "",
              out.c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"qmcrad-mesh: check and clean the mesh of a scene (a scene file or a bare .obj/.ply/.off/.stl)"};
  app.require_subcommand(1);
  std::string scene, in, out;
  double tolerance = 0;
  bool as_json = false, no_self = false, verbose = false, split = false;
  CLI::App* check_cmd =
      app.add_subcommand("check", "Report what the mesh contains (exit 0 clean, 1 warnings, 2 unusable, 4 unreadable)");
  check_cmd->add_option("SCENE", scene, "Scene file or mesh file")->required();
  check_cmd->add_option("--weld-tolerance", tolerance, "Vertices closer than this are one (metres; default 1e-6 x diagonal)")
      ->check(CLI::NonNegativeNumber);
  check_cmd->add_flag("--json", as_json, "Print the report as one JSON object");
  check_cmd->add_flag("--no-self-intersections", no_self, "Skip the self-intersection test (the slowest)");
  check_cmd->add_flag("--verbose", verbose, "Also build the ray-casting BVH and print the times");
  CLI::App* clean_cmd =
      app.add_subcommand("clean", "Weld, drop degenerate and duplicate faces, orient; write .obj(+.mtl), .glb or .ply");
  std::string out_option;
  clean_cmd->add_option("IN", in, "Scene file or mesh file")->required();
  clean_cmd->add_option("OUT", out, "Output mesh (.obj, .glb or .ply); or give it as -o OUT");
  clean_cmd->add_option("-o,--output", out_option, "Output mesh (.obj, .glb or .ply), as every tool takes it");
  clean_cmd->add_option("--weld-tolerance", tolerance, "Vertices closer than this are one (metres; default 1e-6 x diagonal)")
      ->check(CLI::NonNegativeNumber);
  clean_cmd->add_flag("--json", as_json, "Print the before/after counts as one JSON object");
  clean_cmd->add_flag("--split-crossings", split,
                      "Cut faces that pass through each other along the lines where they meet, and faces "
                      "overlapping in one plane along each other's edges, keeping the later of the two there");
  if (const auto exit = qmcrad::apps::parse_command_line(app, argc, argv, "qmcrad-mesh")) return *exit;
  if (clean_cmd->parsed()) {
    if (out.empty() == out_option.empty()) {
      std::fprintf(stderr, "qmcrad-mesh: error: clean needs its output once: -o OUT (or OUT after IN)\n");
      return kBadCommandLine;
    }
    if (out.empty()) out = out_option;
  }
  // A scene error is unreadable (4) or invalid contents (2); any other failure is 2 too:
  // exit 1 means warnings here.
  const auto scene_error = [](const std::exception& e) -> std::optional<int> {
    if (const auto* se = dynamic_cast<const sc::SceneError*>(&e)) return exit_for(*se);
    return std::nullopt;
  };
  return qmcrad::apps::run_guarded(
      "qmcrad-mesh",
      [&] {
        return check_cmd->parsed() ? check(scene, {tolerance, !no_self}, as_json, verbose)
                                   : clean(in, out, tolerance, split, as_json);
      },
      kUnusable, scene_error);
}
