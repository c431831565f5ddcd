#pragma once
// Portals (internal; docs/DAYLIGHT.md, "Openings"): the rectangles a scene names as the
// openings of its rooms (scene::Portal), through which the gather pass samples the sky and
// the ground besides their own tables. The directions from a point split into those that
// cross a portal and the rest: a sky's table sample counts only for the rest, and a second
// sample, through the portals, for the others. Each part is estimated by its own density,
// so the sum is unbiased whatever the portals are (a portal over a wall only costs rays),
// and a point that sees the sky through a small opening gets its light without noise from
// missing it. Overlapping portals split their common directions by order: a direction
// belongs to the first portal it crosses.
//  - A portal is chosen in proportion to its solid angle times its corners' mean cosine
//    (zero for one wholly below the point's plane), the sample's first coordinate rescaled.
//  - Inside it, a direction uniform in solid angle over the spherical rectangle (Urena,
//    Fajardo and King 2013), its coordinates first warped by the bilinear density of the
//    cosines at the rectangle's corners (as pbrt-v4 does), so that the samples follow the
//    cosine too: the density is bilinear(u) / solid angle, exact whatever the warp.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <vector>

#include "qmcrad/scene/scene.hpp"

namespace qmcrad::solver::detail {

class Portals {
 public:
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

  Portals() = default;
  explicit Portals(const scene::Scene& s) {
    for (const scene::Portal& p : s.portals()) {
      Rect r;
      r.corner = p.corner;
      r.lu = scene::length(p.u);
      r.lv = scene::length(p.v);
      r.eu = (1 / r.lu) * p.u;
      r.ev = (1 / r.lv) * p.v;
      r.n = scene::cross(r.eu, r.ev);
      rects_.push_back(r);
      area_ += r.lu * r.lv;
    }
  }
  bool empty() const { return rects_.empty(); }

  // The particle pass's births aimed at the portals (Emitters::emit): a portal in
  // proportion to its area from u (rescaled), a point uniform on it from (u, v).
  double area() const { return area_; }
  scene::Vec3 point(double u, double v) const {
    double pick = u * area_;
    for (std::size_t k = 0; k < rects_.size(); ++k) {
      const Rect& r = rects_[k];
      const double a = r.lu * r.lv;
      if (pick < a || k + 1 == rects_.size()) {
        const double s = std::clamp(pick / a, 0.0, 1.0);
        return r.corner + (s * r.lu) * r.eu + (v * r.lv) * r.ev;
      }
      pick -= a;
    }
    return {};
  }
  // The density over lines of direction w of those births, per unit area across w at the
  // line through x: the sum over the portals the whole line crosses of 1 / (area |w . n|).
  double line_density(scene::Vec3 x, scene::Vec3 w) const {
    double sum = 0;
    for (const Rect& r : rects_) {
      const double den = scene::dot(w, r.n);
      if (den == 0) continue;
      const scene::Vec3 q = x + (scene::dot(r.corner - x, r.n) / den) * w - r.corner;
      const double a = scene::dot(q, r.eu), b = scene::dot(q, r.ev);
      if (a >= 0 && a <= r.lu && b >= 0 && b <= r.lv) sum += 1 / std::abs(den);
    }
    return sum / area_;
  }

  // The first portal (in the scene's order) the ray from x along w crosses, or kNone.
  std::size_t first_crossed(scene::Vec3 x, scene::Vec3 w) const {
    for (std::size_t k = 0; k < rects_.size(); ++k)
      if (crosses(rects_[k], x, w)) return k;
    return kNone;
  }

  struct Sample {
    bool valid = false;
    scene::Vec3 w{};     // the unit direction
    double inv_pdf = 0;  // 1 / its density in solid angle
  };
  // One direction through the portals from x (unit normal n) from (u1, u2); none where no
  // portal is above x's plane, or the direction crosses an earlier portal than the one
  // chosen (it is that one's).
  Sample sample(scene::Vec3 x, scene::Vec3 n, double u1, double u2) const {
    double total = 0;
    for (const Rect& r : rects_) total += weight(Spherical(r, x), r, x, n);
    if (!(total > 0)) return {};
    double pick = u1 * total;
    for (std::size_t k = 0; k < rects_.size(); ++k) {
      const Rect& r = rects_[k];
      const Spherical sq(r, x);
      const double wk = weight(sq, r, x, n);
      if (!(wk > 0) || (pick >= wk && k + 1 < rects_.size())) {
        pick -= wk;
        continue;
      }
      const double u = std::clamp(pick / wk, 0.0, std::nextafter(1.0, 0.0));  // the rescaled coordinate
      const Corners c = corner_cosines(r, x, n);
      double a = 0, b = 0;
      warp(c, u, u2, a, b);
      const scene::Vec3 p = sq.point(a, b);
      const scene::Vec3 d = p - x;
      const double len = scene::length(d);
      if (!(len > 0)) return {};
      Sample out;
      out.w = (1 / len) * d;
      for (std::size_t j = 0; j < k; ++j)
        if (crosses(rects_[j], x, out.w)) return {};
      const double pdf = (wk / total) * bilinear_pdf(c, a, b) / sq.solid_angle;
      if (!(pdf > 0) || !std::isfinite(pdf)) return {};
      out.inv_pdf = 1 / pdf;
      out.valid = true;
      return out;
    }
    return {};
  }

 private:
  struct Rect {
    scene::Vec3 corner, eu, ev, n;  // eu, ev: the unit edges; n = eu x ev
    double lu = 0, lv = 0;
  };
  // The cosines at the corners (0, 0), (1, 0), (0, 1), (1, 1) of the rectangle's (u, v).
  struct Corners {
    double w[4];
  };

  static bool crosses(const Rect& r, scene::Vec3 x, scene::Vec3 w) {
    const double den = scene::dot(w, r.n);
    if (den == 0) return false;
    const double t = scene::dot(r.corner - x, r.n) / den;
    if (!(t > 0)) return false;
    const scene::Vec3 q = x + t * w - r.corner;
    const double a = scene::dot(q, r.eu), b = scene::dot(q, r.ev);
    return a >= 0 && a <= r.lu && b >= 0 && b <= r.lv;
  }

  // The rectangle as seen from x: its spherical rectangle (Urena et al. 2013, section 3).
  struct Spherical {
    Spherical(const Rect& r, scene::Vec3 x) : o(x), ex(r.eu), ey(r.ev), ez(r.n) {
      const scene::Vec3 d = r.corner - x;
      z0 = scene::dot(d, ez);
      if (z0 > 0) {  // the frame's z points away from the rectangle
        z0 = -z0;
        ez = -1.0 * ez;
      }
      x0 = scene::dot(d, ex);
      y0 = scene::dot(d, ey);
      x1 = x0 + r.lu;
      y1 = y0 + r.lv;
      // A point in the rectangle's plane sees it edge-on: no solid angle.
      if (!(-z0 > 1e-12 * (r.lu + r.lv))) return;
      const scene::Vec3 v00{x0, y0, z0}, v01{x0, y1, z0}, v10{x1, y0, z0}, v11{x1, y1, z0};
      const scene::Vec3 n0 = unit(scene::cross(v00, v10)), n1 = unit(scene::cross(v10, v11)), n2 = unit(scene::cross(v11, v01)),
                        n3 = unit(scene::cross(v01, v00));
      const double g0 = angle(n0, n1), g1 = angle(n1, n2), g2 = angle(n2, n3), g3 = angle(n3, n0);
      b0 = n0.z;
      b1 = n2.z;
      k = 2 * std::numbers::pi - g2 - g3;
      solid_angle = std::max(0.0, g0 + g1 - k);
    }
    // The point of the rectangle whose direction is the one of coordinates (u, v) in
    // [0, 1)^2 (u along x from x0, v along y from y0), uniform in solid angle.
    scene::Vec3 point(double u, double v) const {
      const double au = u * solid_angle + k;
      const double s = std::sin(au);
      const double fu = (std::cos(au) * b0 - b1) / (s != 0 ? s : 1e-300);
      double cu = std::copysign(1.0, fu) / std::sqrt(fu * fu + b0 * b0);
      cu = std::clamp(cu, -1.0, 1.0);
      double xu = -(cu * z0) / std::sqrt(std::max(1e-300, 1 - cu * cu));
      xu = std::clamp(xu, x0, x1);
      const double d = std::sqrt(xu * xu + z0 * z0);
      const double h0 = y0 / std::sqrt(d * d + y0 * y0), h1 = y1 / std::sqrt(d * d + y1 * y1);
      const double hv = h0 + v * (h1 - h0), hv2 = hv * hv;
      const double yv = hv2 < 1 - 1e-12 ? std::clamp(hv * d / std::sqrt(1 - hv2), y0, y1) : y1;
      return o + xu * ex + yv * ey + z0 * ez;
    }
    static scene::Vec3 unit(scene::Vec3 v) { return (1 / scene::length(v)) * v; }
    static double angle(scene::Vec3 a, scene::Vec3 b) { return std::acos(std::clamp(-scene::dot(a, b), -1.0, 1.0)); }

    scene::Vec3 o, ex, ey, ez;
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0, z0 = 0, b0 = 0, b1 = 0, k = 0, solid_angle = 0;
  };

  static Corners corner_cosines(const Rect& r, scene::Vec3 x, scene::Vec3 n) {
    const scene::Vec3 p[4] = {r.corner, r.corner + r.lu * r.eu, r.corner + r.lv * r.ev, r.corner + r.lu * r.eu + r.lv * r.ev};
    Corners c{};
    for (int i = 0; i < 4; ++i) {
      const scene::Vec3 d = p[i] - x;
      const double len = scene::length(d);
      c.w[i] = len > 0 ? std::max(0.0, scene::dot(d, n) / len) : 0.0;
    }
    return c;
  }
  // The portal's choice weight: its solid angle times its corners' mean cosine (zero when
  // every corner is below the plane: the rectangle is convex, so all of it is).
  static double weight(const Spherical& sq, const Rect& r, scene::Vec3 x, scene::Vec3 n) {
    if (!(sq.solid_angle > 0)) return 0;
    const Corners c = corner_cosines(r, x, n);
    return sq.solid_angle * 0.25 * (c.w[0] + c.w[1] + c.w[2] + c.w[3]);
  }

  // The bilinear density over [0, 1]^2 of corner values w (each at least a hundredth of
  // their largest, as pbrt-v4 keeps them, so that no part of the rectangle is left out),
  // its sampling by the inverse of the marginal in v then the conditional in u, and its value.
  static Corners floored(const Corners& c) {
    const double top = std::max({c.w[0], c.w[1], c.w[2], c.w[3]});
    Corners f = c;
    for (double& w : f.w) w = top > 0 ? std::max(w, 0.01 * top) : 1.0;
    return f;
  }
  static double sample_linear(double u, double a, double b) {
    if (u == 0 && a == 0) return 0;
    const double x = u * (a + b) / (a + std::sqrt((1 - u) * a * a + u * b * b));
    return std::min(x, std::nextafter(1.0, 0.0));
  }
  static void warp(const Corners& c, double u, double v, double& a, double& b) {
    const Corners f = floored(c);
    b = sample_linear(v, f.w[0] + f.w[1], f.w[2] + f.w[3]);
    a = sample_linear(u, (1 - b) * f.w[0] + b * f.w[2], (1 - b) * f.w[1] + b * f.w[3]);
  }
  static double bilinear_pdf(const Corners& c, double a, double b) {
    const Corners f = floored(c);
    return 4 * ((1 - a) * (1 - b) * f.w[0] + a * (1 - b) * f.w[1] + (1 - a) * b * f.w[2] + a * b * f.w[3]) /
           (f.w[0] + f.w[1] + f.w[2] + f.w[3]);
  }

  std::vector<Rect> rects_;
  double area_ = 0;  // their total
};

}  // namespace qmcrad::solver::detail
