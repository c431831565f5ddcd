#pragma once
// The Triangle emitter kind (internal; emitters.hpp dispatches to it): a scene triangle
// whose material emits Lambertian radiance L0 on its front, or on both sides when it is
// two-sided. Power pi L0 A a side.
//  - A particle starts at a uniform point (uniform_triangle_point) on the side the
//    remainder's upper half picks (two-sided), cosine-distributed about that side's normal.
//  - Light at x is sampled by solid angle (Arvo 1995, "Stratified sampling of spherical
//    triangles"): the estimate rho/pi L0 cos(theta) Omega is bounded by 2 rho L0, where
//    area sampling's 1/r^2 is not (a shading point next to a light); a tiny or degenerate
//    spherical triangle (Omega <= 1e-7: a far light) is sampled by area instead.
//  - Its unoccluded contribution at x is L0 times the projected solid angle of the part of
//    it above x's tangent plane (Lambert's polygon formula), exact.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/emitters.hpp"

#include "../sampling.hpp"
#include "emission.hpp"

namespace qmcrad::solver::detail {

struct TriangleLights {
  static constexpr EmitterType kType = EmitterType::Area;

  // Triangle t's emitted radiance, or its bound with an emission texture (the factor times
  // the largest texel on it: Scene::max_emission). Its power (the choice among emitters) is
  // pi |A| times this; a start's power is then weighted by L0(x) over it (at most 1), which
  // is the power in expectation and never more than the table gives one start.
  static scene::Color bound(const scene::Scene& s, std::uint32_t t) { return s.max_emission(t); }

  // A particle's start on triangle t from the choice's remainder u0 and u1; varying: some
  // emitter of the scene has an emission texture or a cut-out (else none is looked up).
  static Emission emit(const scene::Scene& s, std::uint32_t t, bool two_sided, bool varying, double u0, double u1) {
    bool back = false;
    if (two_sided) {  // one bit of the remainder picks the side
      back = u0 >= 0.5;
      u0 = back ? 2 * u0 - 1 : 2 * u0;
    }
    Emission e{uniform_triangle_point(s.vertex(t, 0), s.vertex(t, 2), s.vertex(t, 1), u0, u1),
               back ? -1.0 * s.normal()[t] : s.normal()[t], t};
    if (!varying) return e;
    const scene::Material& m = s.material_of(t);
    if (m.emission_map || m.mask) {
      // The point's weights: vertex 1 sqrt(u0) u1, vertex 2 sqrt(u0) (1 - u1). Where a
      // cut-out is clear nothing is there to emit.
      const double r = std::sqrt(u0), b1 = r * u1, b2 = r * (1 - u1);
      e.weighted = true;
      e.weight = s.clear_at(t, b1, b2) ? scene::Color{} : ratio(s.emission_at(t, b1, b2), bound(s, t));
    }
    return e;
  }

  // a / b per channel, 0 where b is.
  static scene::Color ratio(const scene::Color& a, const scene::Color& b) {
    return {b.r > 0 ? a.r / b.r : 0, b.g > 0 ? a.g / b.g : 0, b.b > 0 ? a.b / b.b : 0};
  }

  // The emitted radiance at the point of weights b of triangle t: none where it is cut out.
  static scene::Color radiance_at(const scene::Scene& s, std::uint32_t t, std::array<double, 2> b) {
    b = {std::clamp(b[0], 0.0, 1.0), std::clamp(b[1], 0.0, 1.0)};
    return s.clear_at(t, b[0], b[1]) ? scene::Color{} : s.emission_at(t, b[0], b[1]);
  }

  // The weights of vertices 1 and 2 of the point y on triangle t's plane.
  static std::array<double, 2> weights(const scene::Scene& s, std::uint32_t t, scene::Vec3 y) {
    const scene::Vec3 a = s.vertex(t, 0), n = s.normal()[t];
    const double twice = 2 * s.area()[t];
    if (!(twice > 0)) return {0, 0};
    return {-scene::dot(scene::cross(s.vertex(t, 2) - a, y - a), n) / twice,
            scene::dot(scene::cross(s.vertex(t, 1) - a, y - a), n) / twice};
  }

  static void prefetch(const scene::Scene& s, std::uint32_t t, unsigned stage) {
    if (stage == 0) {
      __builtin_prefetch(&s.triangles()[t]);
      __builtin_prefetch(&s.normal()[t]);
    } else {
      for (const std::uint32_t v : s.triangles()[t]) __builtin_prefetch(&s.vertices()[v]);
    }
  }

  // Whether x is on a lit side of triangle t (not in its plane).
  static bool illuminates(const scene::Scene& s, std::uint32_t t, bool two_sided, scene::Vec3 x) {
    const double facing = scene::dot(s.normal()[t], x - s.vertex(t, 0));
    return facing > 0 || (two_sided && facing < 0);
  }

  static void view(const scene::Scene& s, std::uint32_t t, scene::Vec3 x, EmitterView& v) {
    v.sph = spherical_triangle(x, s.vertex(t, 0), s.vertex(t, 1), s.vertex(t, 2));
  }

  // One sample of the light triangle t sends to x; varying as for emit().
  static Incident incident(const scene::Scene& s, std::uint32_t t, bool varying, const EmitterView& v, scene::Vec3 x, double u1,
                           double u2, double epsilon) {
    const scene::Vec3 A = s.vertex(t, 0), N = s.normal()[t];
    Incident in;
    const bool textured = varying && (s.material_of(t).emission_map || s.material_of(t).mask);
    in.radiance = s.material_of(t).emission;
    if (v.sph.valid) {
      in.direction = spherical_triangle_sample(v.sph, u1, u2);
      if (!scene::is_finite(in.direction)) return {};
      const double tl = scene::dot(A - x, N) / scene::dot(in.direction, N);
      if (!(tl > 0) || !std::isfinite(tl)) return {};
      const scene::Vec3 y = x + tl * in.direction;
      if (textured) in.radiance = radiance_at(s, t, weights(s, t, y));
      in.target = off_light(N, y, x, epsilon);
      in.inv_pdf = v.sph.omega;
      in.valid = true;
      return in;
    }
    // Area sampling: a uniform point y on the triangle, pdf 1/|A| in area, r^2 / (cos_l |A|)
    // in solid angle.
    const scene::Vec3 y = uniform_triangle_point(A, s.vertex(t, 1), s.vertex(t, 2), u1, u2);
    if (textured) in.radiance = radiance_at(s, t, {std::sqrt(u1) * (1 - u2), std::sqrt(u1) * u2});
    const scene::Vec3 d = y - x;
    const double r2 = scene::dot(d, d);
    if (!(r2 > 0)) return {};
    in.direction = (1 / std::sqrt(r2)) * d;
    in.target = off_light(N, y, x, epsilon);
    in.inv_pdf = std::abs(scene::dot(N, in.direction)) / r2 * s.area()[t];
    in.valid = true;
    return in;
  }

  static double unoccluded(const scene::Scene& s, std::uint32_t t, scene::Vec3 x, scene::Vec3 n) {
    return bound(s, t).sum() * projected_solid_angle(x, n, s.vertex(t, 0), s.vertex(t, 1), s.vertex(t, 2));
  }

  // The integral of cos(theta) over the directions from x (unit normal n) to the part of
  // triangle (A, B, C) above x's tangent plane: the triangle clipped to the plane (at most
  // a quadrilateral), then Lambert's formula, half the absolute sum over its edges of the
  // edge's angle times n . the unit normal of the plane through x and the edge.
  static double projected_solid_angle(scene::Vec3 x, scene::Vec3 n, scene::Vec3 A, scene::Vec3 B, scene::Vec3 C) {
    const scene::Vec3 in[3] = {A - x, B - x, C - x};
    scene::Vec3 poly[4];
    int m = 0;
    for (int i = 0; i < 3; ++i) {
      const scene::Vec3 p = in[i], q = in[(i + 1) % 3];
      const double hp = scene::dot(n, p), hq = scene::dot(n, q);
      if (hp >= 0) poly[m++] = p;  // the plane's own points are kept (a wall meeting a floor)
      if ((hp > 0 && hq < 0) || (hp < 0 && hq > 0)) poly[m++] = p + (hp / (hp - hq)) * (q - p);
    }
    if (m < 3) return 0;
    double sum = 0;
    for (int i = 0; i < m; ++i) {
      const double lp = scene::length(poly[i]), lq = scene::length(poly[(i + 1) % m]);
      if (!(lp > 0) || !(lq > 0)) continue;  // a corner at x: its edges add nothing
      const scene::Vec3 a = (1 / lp) * poly[i], b = (1 / lq) * poly[(i + 1) % m];
      const scene::Vec3 c = scene::cross(a, b);
      const double lc = scene::length(c);
      if (!(lc > 0)) continue;
      sum += std::atan2(lc, scene::dot(a, b)) * scene::dot(n, c) / lc;
    }
    return 0.5 * std::abs(sum);
  }

  // A shadow ray's end: epsilon off the light's surface towards x, along its normal N.
  // (Stopping epsilon short along the ray instead leaves a grazing ray, from a point near
  // an edge to a perpendicular light, within float error of the light's own plane, where
  // Embree reports it occluded by the light itself.)
  static scene::Vec3 off_light(scene::Vec3 N, scene::Vec3 y, scene::Vec3 x, double epsilon) {
    const double side = scene::dot(N, x - y) >= 0 ? 1.0 : -1.0;
    return y + (side * epsilon) * N;
  }
};

}  // namespace qmcrad::solver::detail
