#pragma once
// Photometry of a solution: luminance (cd/m^2) from radiance, illuminance (lux) from the
// incident power each element's front side received, and the summaries lighting
// standards ask for (EN 12464-1's minimum, mean, maximum and uniformity U0 = Emin/Emean).
//
// The convention (docs/PHOTOMETRY.md): qmcrad's RGB is linear with the Rec.709 / sRGB
// primaries and D65 white, so the photometric Y of a value is 0.2126 R + 0.7152 G +
// 0.0722 B (the Y row of the RGB-to-XYZ matrix); radiometric RGB in watts becomes lumens
// through 179 lm/W, the luminous efficacy of equal-energy white over the visible range
// (Radiance's WHITE_EFFICACY, so that figures agree with its tools). A radiance of
// (1, 1, 1) W/(sr m^2) is 179 cd/m^2; an irradiance of (pi, pi, pi) W/m^2 (a surface
// under uniform radiance 1 from its whole hemisphere) is 179 pi = 562.3 lx.

#include <string>
#include <vector>

#include "qmcrad/scene/photometry.hpp"
#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/solution.hpp"

namespace qmcrad::solver {

// The convention's constants and conversions (scene/photometry.hpp: scene files give
// lights in lumens or cd/m^2 with the same).
using scene::illuminance_lux;
using scene::kLuminousEfficacy;
using scene::luma;
using scene::luminance_cd;

/// Per element (per triangle for a per-triangle solution), the irradiance of its front
/// side: the incident power the particles brought it over its area, W/m^2 per channel
/// (the scene's unit of radiance times sr). Mirrors receive no tally: 0 there (mirror[i]).
std::vector<scene::Color> irradiance(const Solution& solution);

/// Illuminance and luminance over a set of elements: area-weighted means, the extremes
/// over elements, U0 = Emin / Emean (0 when Emean is 0). Mirrors are left out (their
/// radiance is the view's, their irradiance not tallied).
struct PhotometrySummary {
  std::string name;
  std::size_t elements = 0;
  double area = 0;                                  ///< m^2
  double e_min = 0, e_mean = 0, e_max = 0, u0 = 0;  ///< lx
  double l_mean = 0;                                ///< cd/m^2, area-weighted
};

struct Photometry {
  PhotometrySummary all;                       ///< every non-mirror element
  std::vector<PhotometrySummary> by_material;  ///< in the scene's material order, those with elements
  std::vector<PhotometrySummary> by_surface;   ///< in the scene's surface order (Scene::surface_names)
};

/// The summaries of a solution of this scene. An element's values are those of its
/// area, so a noisy solution lowers Emin (and U0): they are figures of the element mesh
/// at the paths traced; more paths move them up to the converged ones.
Photometry photometry(const Solution& solution, const scene::Scene& scene);

/// The summaries as CSV: kind (all, material, surface), name, elements, area_m2,
/// illuminance_min_lux, illuminance_mean_lux, illuminance_max_lux, uniformity_u0,
/// luminance_mean_cd_m2.
std::string photometry_csv(const Photometry& p);

}  // namespace qmcrad::solver
