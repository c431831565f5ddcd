#pragma once
// A solution's exports: CSV tables, a PLY of the element mesh, a glTF mesh (the viewer's).
// A new export: a function here, its body in libsolver/src/export.cpp, and a flag of
// qmcrad-preprocess (apps/qmcrad-preprocess/main.cpp, Exports).

#include <string>

#include "qmcrad/scene/export.hpp"
#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/solution.hpp"

namespace qmcrad::solver {

/// Per triangle: triangle,area,emitted_r,emitted_g,emitted_b,reflected_r,reflected_g,reflected_b.
/// Per element: element,triangle,level,area, the corners' barycentric weights of vertices
/// 1 and 2 (corner0_w1 .. corner2_w2), emitted, reflected and reflected_back (RGB each).
std::string solution_csv(const Solution& solution, const scene::Scene& scene);
/// The element mesh (a per-triangle solution's is the scene's triangles) with per-face
/// radiance (float properties) and a display colour (the radiance over the largest one,
/// gamma 1/2.2), and per vertex the smooth radiance (smooth_radiance) and its display
/// colour (what Blender and MeshLab show), ascii PLY.
std::string solution_ply(const Solution& solution, const scene::Scene& scene);

/// The solution as a glTF 2.0 mesh (scene::write_glb): the element mesh with per vertex
/// the smooth radiance (smooth_radiance: linear, emitted + reflected, front side, the
/// scene's unit) as _RADIANCE, and as COLOR_0 over the brightest reflecting element's
/// (glTF's colours lie in [0, 1]: emitters clip at 1), unlit (KHR_materials_unlit, so
/// that viewers show COLOR_0 as it is), the scene's cameras as camera nodes. One-sided elements first, then
/// the two-sided ones (their glTF material doubleSided). Per glTF triangle, in that order,
/// binary accessors named in the mesh's extras.qmcrad.arrays: element (its index in the
/// solution and the CSV), triangle (the scene triangle it lies on), area (m^2), radiance,
/// irradiance (RGB, W/m^2, front side), illuminance_lux, mirror (1: a mirror, whose
/// diffuse radiance is 0); the extras also hold the solution's paths, sequence, walk and scene
/// fingerprint; per vertex _IRRADIANCE, the smooth irradiance.
scene::GltfExport solution_gltf(const Solution& solution, const scene::Scene& scene);

}  // namespace qmcrad::solver
