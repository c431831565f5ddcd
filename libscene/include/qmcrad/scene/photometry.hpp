#pragma once
// The photometric convention of qmcrad (docs/PHOTOMETRY.md): linear RGB with the Rec.709 /
// sRGB primaries and D65 white, so that the photometric Y of a value is 0.2126 R +
// 0.7152 G + 0.0722 B (the Y row of the RGB-to-XYZ matrix), and radiometric watts become
// lumens through 179 lm/W, the luminous efficacy of equal-energy white over the visible
// range (Radiance's WHITE_EFFICACY, so that figures agree with its tools). Here because
// scene files give lights in lumens or cd/m^2; the solver's photometry uses the same.

#include "qmcrad/scene/scene.hpp"

namespace qmcrad::scene {

inline constexpr double kLuminousEfficacy = 179;                            ///< lm/W, equal-energy white (Radiance's)
inline constexpr double kLumaR = 0.2126, kLumaG = 0.7152, kLumaB = 0.0722;  ///< Rec.709 Y

/// The photometric Y of a linear RGB value (its unit unchanged).
inline double luma(const Color& c) { return kLumaR * c.r + kLumaG * c.g + kLumaB * c.b; }
/// cd/m^2 of a radiance in W/(sr m^2).
inline double luminance_cd(const Color& radiance) { return kLuminousEfficacy * luma(radiance); }
/// lx of an irradiance in W/m^2.
inline double illuminance_lux(const Color& irradiance) { return kLuminousEfficacy * luma(irradiance); }

}  // namespace qmcrad::scene
