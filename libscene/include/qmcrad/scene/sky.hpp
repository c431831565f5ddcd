#pragma once
// The CIE general standard skies (ISO 15469:2004 / CIE S 011/E:2003; docs/DAYLIGHT.md): the
// relative luminance of a sky element at zenith angle Z and angle chi from the sun, with
// the sun at zenith angle Zs,
//     L / Lz = phi(Z) f(chi) / (phi(0) f(Zs)),
//     phi(Z) = 1 + a exp(b / cos Z)   (gradation; phi = 1 at the horizon),
//     f(chi) = 1 + c (exp(d chi) - exp(d pi / 2)) + e cos^2 chi   (indicatrix),
// of the type's five parameters.

#include <span>

#include "qmcrad/scene/scene.hpp"

namespace qmcrad::scene {

struct CieSkyType {
  int type;
  double a, b, c, d, e;
  const char* description;
};
/// The 15 types, in order.
std::span<const CieSkyType> cie_sky_types();
/// Type t (1 to 15); throws std::invalid_argument for another.
const CieSkyType& cie_sky_type(int t);

/// The gradation phi at cos Z = s in [0, 1] (1 at the horizon, s = 0).
double cie_gradation(const CieSkyType& t, double s);
/// The indicatrix f at angle chi (radians) from the sun.
double cie_indicatrix(const CieSkyType& t, double chi);
/// phi(Z) f(chi) of a Cie sky light towards the unit direction w above the horizon (the
/// luminance up to the factor sky_scale times its irradiance).
double cie_shape(const Light& sky, const Vec3& w);
/// The integral of cie_shape times cos Z over the upper hemisphere (midpoint rule on 512 x
/// 1024 cells of equal solid angle: within 1e-6 of the integral, tested): 1 / sky_scale.
double cie_shape_integral(const Light& sky);
/// An upper bound of phi(Z) f(chi) where cos Z lies in [s0, s1] and chi in [chi0, chi1]
/// (each factor is monotone in its angle but for the indicatrix's cos^2 term, bounded
/// exactly): what the particle pass draws the sky's directions from.
double cie_shape_bound(const CieSkyType& t, double s0, double s1, double chi0, double chi1);

}  // namespace qmcrad::scene
