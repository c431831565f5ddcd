#pragma once
// The CIE general standard skies (ISO 15469:2004 / CIE S 011/E:2003; docs/DAYLIGHT.md): the
// relative luminance of a sky element at zenith angle Z and angle chi from the sun, with
// the sun at zenith angle Zs,
//     L / Lz = phi(Z) f(chi) / (phi(0) f(Zs)),
//     phi(Z) = 1 + a exp(b / cos Z)   (gradation; phi = 1 at the horizon),
//     f(chi) = 1 + c (exp(d chi) - exp(d pi / 2)) + e cos^2 chi   (indicatrix),
// of the type's five parameters.

#include <array>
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

/// The form both the CIE skies and Perez's share: gradation (1 + a exp(b / s)) at s = cos Z
/// (held at its value at s_min below it) times indicatrix (1 + c exp(d chi) - offset +
/// e cos^2 chi), each factor held at 0 or above. A CIE type's offset is c exp(d pi / 2),
/// s_min 0; Perez's offset 0 and s_min 0.05 (2.9 degrees: the model is fitted to skies
/// measured above that, and with b > 0, as some of its coefficients give, the gradation
/// would grow without bound towards the horizon).
struct SkyShape {
  double a = 0, b = -1, c = 0, d = -1, e = 0, offset = 0, s_min = 0;
};
/// The shape of a Cie or Perez sky light.
SkyShape sky_shape_of(const Light& sky);
double shape_gradation(const SkyShape& f, double s);
double shape_indicatrix(const SkyShape& f, double chi);
/// The shape of a Cie or Perez sky towards the unit direction w above the horizon
/// (cie_shape for a Cie one).
double sky_shape(const Light& sky, const Vec3& w);
/// Its integral times cos Z over the upper hemisphere (cie_shape_integral's rule).
double sky_shape_integral(const Light& sky);
/// The same on rows x cols cells (a year's 4000 skies take 64 x 128: within 9.5e-5 of it
/// for the Perez skies tested).
double sky_shape_integral(const Light& sky, int rows, int cols);
/// An upper bound of the shape where cos Z lies in [s0, s1] and chi in [chi0, chi1]: each
/// factor's terms are monotone in their angle but cos^2, bounded exactly either way.
double sky_shape_bound(const SkyShape& f, double s0, double s1, double chi0, double chi1);

/// The Perez all-weather sky (Perez, Seals and Michalsky 1993) from a sun and the direct
/// normal and diffuse horizontal irradiances (W/m^2) or illuminances (lx), as Radiance's
/// gendaylit takes them: the sky's clearness epsilon and brightness Delta, its luminance's
/// coefficients (the model's 8 clearness bins; Delta at least 0.2 for epsilon in (1.065,
/// 2.8), epsilon in [1, 12.01), Delta in [0.01, 0.6], as gendaylit holds them), and both
/// pairs through the Perez et al. 1990 luminous efficacy model (precipitable water W cm).
/// From illuminances the irradiances are found by iterating the efficacies.
struct PerezInput {
  double sun_zenith_deg = 45;     ///< in [0, 90] (90: a sun at or below the horizon, as gendaymtx holds it)
  int day_of_year = 172;          ///< 1 to 366: the Earth's distance from the sun (eccentricity)
  double direct_normal = 0;       ///< >= 0
  double diffuse_horizontal = 0;  ///< > 0
  bool illuminance = true;        ///< the two are lx; false: W/m^2
  double precipitable_water = 2;  ///< cm (gendaylit's default dew point of 11 C gives 2.0)
};
struct PerezSky {
  double epsilon = 1, delta = 0.01;                                          ///< clearness and brightness, as the model took them
  double direct_normal_irradiance = 0, diffuse_horizontal_irradiance = 0;    ///< W/m^2
  double direct_normal_illuminance = 0, diffuse_horizontal_illuminance = 0;  ///< lx
  std::array<double, 5> coefficients{};                                      ///< a to e
};
/// Throws std::invalid_argument for values out of range (naming them).
PerezSky perez_sky(const PerezInput& in);
/// The luminance coefficients a to e for the sun's zenith Z (radians), epsilon and Delta
/// (taken as given: perez_sky holds them in the model's range first).
std::array<double, 5> perez_coefficients(double zenith, double epsilon, double delta);
/// The 1990 luminous efficacies (lm/W) of the diffuse horizontal and the direct normal
/// light for epsilon, Delta, the sun's zenith Z (radians) and precipitable water W (cm).
double perez_diffuse_efficacy(double epsilon, double delta, double zenith, double water);
double perez_direct_efficacy(double epsilon, double delta, double zenith, double water);

}  // namespace qmcrad::scene
