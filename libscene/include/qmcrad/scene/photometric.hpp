#pragma once
// Luminaires' photometric files (docs/PHOTOMETRY.md, "Photometric files"): IES LM-63
// (-1986, -1991, -1995, -2002, -2019) and EULUMDAT (.ldt), type C photometry. A file's
// table is unfolded once to the full sphere of directions: C-planes over [0, 360] (the
// last the first again, so that the 0/360 seam interpolates like any other pair) whatever
// symmetry the file uses, vertical angles gamma as the file gives them (0 the nadir, the
// luminaire's "down"); outside the file's gamma range the luminaire sends nothing.
// Between the table's angles intensity is linear in C and in gamma (bilinear in the two
// angles), as LM-63 and EULUMDAT readers interpolate; flux is that interpolated table's
// exact integral over the sphere.

#include <string>
#include <vector>

#include "qmcrad/scene/error.hpp"

namespace qmcrad::scene {

struct PhotometricTable {
  std::string source;           ///< the file it was read from
  std::string format;           ///< "IES LM-63-2002", "EULUMDAT", ...
  std::vector<double> c;        ///< C angles, degrees, ascending, from 0 to 360
  std::vector<double> gamma;    ///< vertical angles, degrees, ascending, within [0, 180]
  std::vector<double> candela;  ///< c.size() x gamma.size(): candela[i * gamma.size() + j] at (c[i], gamma[j]), >= 0
  /// The lamps' flux the file names (lm; relative photometry), 0 for absolute photometry.
  double rated_lumens = 0;
  /// EULUMDAT: each lamp set's flux (lm), alternatives of which the first is the table's.
  std::vector<double> lamp_set_lumens;
  /// The interpolated table's integral over the sphere (lm): table_flux().
  double flux = 0;

  /// IES tilt data (TILT=INCLUDE, or a tilt file): the lamp output's multiplying factor by
  /// the luminaire's tilt from its measured position (degrees, ascending); empty: none.
  std::vector<double> tilt_angles, tilt_factors;
  /// The factor at a tilt (degrees), linear between the file's angles, its ends beyond
  /// them; 1 without tilt data.
  double tilt_factor(double tilt_deg) const;

  /// Candela towards (C, gamma) in degrees (C in any turn; 0 outside the gamma range).
  double candela_at(double c_deg, double gamma_deg) const;
};

/// The exact integral of the bilinearly interpolated table over the sphere, in lm: per
/// cell, the C-integral of a bilinear function is linear in gamma, and the integral of
/// (p + q gamma) sin(gamma) has a closed form.
double table_flux(const PhotometricTable& table);

/// Reads an IES LM-63 file: TILT=NONE, TILT=INCLUDE or TILT=FILE (its tilt data, a file
/// beside it: tilt_angles, tilt_factors),
/// type C photometry (B and A refused by name), every horizontal symmetry (0; 0-90;
/// 0-180; 90-270; 0-360), vertical angles within 0-180; candela times the multiplier and
/// the ballast factor (and, before LM-63-2002, the ballast-lamp photometric factor).
/// Throws SceneError naming the file, line and value: Unreadable when it cannot be read
/// or is truncated, Invalid when its values contradict one another.
PhotometricTable read_ies(const std::string& path);
/// Reads a EULUMDAT file: every symmetry Isym 0-4, intensities in cd/klm times the first
/// lamp set's flux over 1000 and the conversion factor (the sets are alternatives; each
/// set's six lines together, or field by field: photometric.cpp's ldt_lamp_sets), absolute
/// photometry (a negative number of lamps: the flux the luminaire's) as relative.
PhotometricTable read_ldt(const std::string& path);
/// read_ies or read_ldt by the extension (.ies, .ldt; any case); anything else is refused.
PhotometricTable read_photometric(const std::string& path);

}  // namespace qmcrad::scene
