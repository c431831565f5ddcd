#pragma once
// Mesh validation and clean-up: a report of what a scene's mesh contains (returned, never
// printed), and the clean-up that welds, drops, and orients while keeping every face's
// material. Topology (edges, closedness, orientation) is judged on vertices welded within
// the tolerance, as light sees them.

#include <cstdint>
#include <string>

#include "qmcrad/scene/scene.hpp"

namespace qmcrad::scene {

inline constexpr std::uint32_t kNoVertex = 0xFFFFFFFFu;

/// What a mesh without an emitting material or a light source lacks. Such a mesh is valid
/// (bare meshes are the input of scene files, which add the lights), so validation calls it
/// a warning; the particle pass refuses it with the same words.
inline constexpr const char* kNoLightHint =
    "no light: nothing to solve until a scene file gives a material emission ([materials.NAME] emission = ...) or a "
    "light ([[lights]])";

struct ValidationOptions {
  /// Vertices closer than this are one (metres); 0: the default, 1e-6 x the bounding-box
  /// diagonal.
  double weld_tolerance = 0;
  /// Look for intersecting face pairs (CGAL; O(n log n) but the slowest check).
  bool self_intersections = true;
};

struct ValidationReport {
  std::size_t vertices = 0, triangles = 0, materials = 0;
  std::size_t lights = 0;         ///< emitting triangles
  std::size_t light_sources = 0;  ///< lights that are not surfaces (Scene::light_sources)
  double total_area = 0;
  double weld_tolerance = 0;           ///< the tolerance used, metres
  std::size_t degenerate_faces = 0;    ///< zero area, needles and caps: area <= 1e-12 x longest edge^2
  std::size_t duplicate_vertices = 0;  ///< vertices that welding would merge into another
  std::size_t duplicate_faces = 0;     ///< a second face on the same three (welded) vertices, same winding
  /// Faces overlapping another in its plane (both of each pair), facing the same way or
  /// either of them two-sided: light flickers between them.
  std::size_t coincident_faces = 0;
  /// One-sided faces overlapping another in its plane facing the other way: a sheet's two
  /// sides (a wall's two finishes), each hit from its own side. Not a warning; renderers
  /// that draw both sides of every face show either there.
  std::size_t back_to_back_faces = 0;
  std::size_t non_manifold_edges = 0;  ///< edges shared by more than two faces
  std::size_t boundary_edges = 0;      ///< edges of one face: the scene is open, light leaks
  std::size_t inconsistent_edges = 0;  ///< edges whose two faces run the same way: mixed orientation
  /// Pairs of faces meeting other than at shared edges and vertices (not in one plane:
  /// those are coincident): self_crossings + self_touchings.
  std::size_t self_intersections = 0;
  /// Of those, pairs whose interiors pass through each other (each has corners beyond the
  /// weld tolerance on both sides of the other's plane): surfaces that interpenetrate.
  std::size_t self_crossings = 0;
  /// And pairs in contact only (one lies on one side of the other's plane, within the weld
  /// tolerance): a column standing on a floor, an edge resting on a face. Harmless for
  /// light: not a warning.
  std::size_t self_touchings = 0;
  std::size_t tiny_triangles = 0;  ///< area < 1e-9 of the total
  bool self_intersections_checked = false;
  /// No light leaks: the one-sided faces have no boundary and no non-manifold edge (two-
  /// sided sheets, which reflect on both sides, may have open edges inside such an
  /// enclosure); when every face is two-sided, they must enclose by themselves.
  bool closed = false;
  bool unusable = false;  ///< nothing to solve: no face with area (no light is a warning)
  std::string unusable_reason;

  /// Anything worth a warning (the exit code 1 of qmcrad-mesh check), no light included.
  bool has_warnings() const;
};

ValidationReport validate(const Scene& scene, const ValidationOptions& options = {});

struct CleanOptions {
  double weld_tolerance = 0;  ///< as in ValidationOptions
  /// Cut the faces that cross another along the lines where they meet, and faces that
  /// overlap in one plane along each other's edges, the earlier's part under the later
  /// dropped (an exact constrained triangulation of each face; README, qmcrad-mesh).
  bool split_crossings = false;
};

/// What a clean-up changed.
struct CleanCounts {
  std::size_t welded_vertices = 0, dropped_degenerate = 0, dropped_duplicates = 0, flipped_faces = 0;
  std::size_t unused_vertices_removed = 0;
  /// Coincident faces dropped (one within another of its material, facing the same way)
  /// and coincident pairs left (different materials, partial overlaps, back to back).
  std::size_t dropped_coincident = 0, coincident_left = 0;
  /// split_crossings: the faces cut and the pieces they became, the pieces dropped as under
  /// a later face in one plane; the faces left (in groups CGAL could not cut) and why, for
  /// the first such group.
  std::size_t split_faces = 0, split_pieces = 0, split_covered = 0, split_left = 0;
  std::string split_error;
};

struct CleanResult {
  Scene scene;  ///< cameras and defaults carried over
  CleanCounts counts;
};

/// Welds vertices within the tolerance, drops degenerate and duplicate faces, orients each
/// connected part consistently (CGAL's orient_polygon_soup), keeping in each part the
/// winding of the larger area so a room stays inward and an object outward, drops a face
/// that lies within a coincident face of its material facing the same way (validate.cpp,
/// covered_faces), and keeps every face's material and sidedness.
CleanResult clean(const Scene& scene, const CleanOptions& options = {});

}  // namespace qmcrad::scene
