#pragma once
// A walk's step, written once (internal): both layouts of the particle pass (particle_paths.cpp,
// particle_array.cpp) call it. A step is two halves, because the element layout draws a
// bounce's numbers only after a whole generation has arrived:
//  - arrive(): the particle's ray found a hit, or escaped. The surface's response
//    (scene/surface.hpp) says the rest: the back of a one-sided face absorbs it, a
//    specular lobe reflects it and a transmission lobe lets it through (it goes on, unless
//    its power is zero or it is at the cap; a pane chooses between the two by a number),
//    a diffuse lobe lands it, where the caller deposits its power and asks capped() whether
//    it ends there;
//  - bounce(): after a diffuse landing, the termination's rule (WalkOptions::termination)
//    with the bounce's first coordinate: the particle goes on with its new power, or is
//    absorbed. The direction is the caller's (cosine-distributed from the next two
//    coordinates); a discrete walk's new start on the element hit is restart().
// A new termination is a case in bounce() and an entry of the catalogue (particle.cpp).
// Power is exact (power.hpp): at every end, emitted = absorbed + escaped + truncated.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/scene/scene.hpp"
#include "qmcrad/scene/surface.hpp"
#include "qmcrad/solver/particle.hpp"

#include "emitters/emission.hpp"
#include "power.hpp"
#include "sampling.hpp"

namespace qmcrad::solver::detail {

// What both layouts keep of a particle in flight.
struct Particle {
  scene::Vec3 p, n, d;  // where it is, the normal of the side it is on, its next direction
  std::array<std::uint64_t, 3> power;
  std::uint64_t window;    // hybrid: the weight window in power units (of its largest start channel)
  std::uint32_t segment;   // the segment its next ray casts (0: the one from the light)
  std::uint32_t triangle;  // the one p lies on (kNoTriangle: none)
  float hu, hv;            // where it last landed on a textured triangle (Hit's u, v): the texture's reflectance there
};

class WalkStep {
 public:
  WalkStep(const scene::Scene& s, const WalkOptions& o)
      : s_(s), o_(o), roulette_(o.termination == Termination::Roulette || o.termination == Termination::Discrete),
        hybrid_(o.termination == Termination::Hybrid) {}

  // A particle's start from an emitter with power (counted as emitted). Its first
  // direction is the caller's (e.cosine: from the walk's coordinates 2 and 3).
  void start(Particle& w, const Emission& e, const std::array<std::uint64_t, 3>& power, Tallies& out) const {
    w.p = e.p;
    w.n = e.n;
    w.d = e.d;
    w.triangle = e.triangle;
    // An emission texture's start carries L0(x) over the emitter's bound (at most 1).
    w.power = e.weighted ? scaled(power, e.weight) : power;
    w.window = static_cast<std::uint64_t>(o_.weight_window * static_cast<double>(largest(w.power)));
    w.segment = 0;
    add(out.emitted, w.power);
    ++out.paths;
  }

  enum class Arrival { Ended, Onward, Diffuse };
  // The particle's ray found hit (counted), and the surface's response (scene/surface.hpp)
  // says what happens: Ended (escaped, or absorbed: the unlit back of a one-sided face,
  // counted, or a surface of no lobe), Onward (reflected by a mirror or a pane, or
  // transmitted by a pane: cast it again from p along d) or Diffuse (p, n, triangle, hu and
  // hv are the landing's and rho, when given, its diffuse reflectance, for bounce(); the
  // caller deposits). A pane's choice between its lobes takes choice(), a uniform number in
  // [0, 1) that only this arrival uses, asked for only then.
  template <class Choice>
  Arrival arrive(Particle& w, const scene::Hit& hit, Tallies& out, Choice&& choice, scene::Color* rho = nullptr) const {
    ++out.rays;
    if (!hit.hit()) {
      add(out.escaped, w.power);
      return Arrival::Ended;
    }
    const std::uint32_t t = hit.triangle;
    // A walker keeps where it landed in floats (reflectance()): the response is read there.
    const float hu = static_cast<float>(hit.u), hv = static_cast<float>(hit.v);
    const scene::Response r = scene::respond(s_, t, hit.back_face, hu, hv, w.d);
    if (!r.lit) {  // flipped normals, usually: absorbed, counted
      ++out.back_face_hits;
      add(out.absorbed, w.power);
      return Arrival::Ended;
    }
    w.p = hit.point;  // moved off the triangle's edges before the next cast (inset)
    w.triangle = t;
    w.n = hit.back_face ? -1.0 * hit.normal : hit.normal;  // the side the particle arrived on
    if (r.lobes.has(scene::Lobes::kDiffuse)) {
      w.hu = hu;
      w.hv = hv;
      if (rho) *rho = r.diffuse;
      return Arrival::Diffuse;
    }
    const bool reflects = r.lobes.has(scene::Lobes::kSpecular), transmits = r.lobes.has(scene::Lobes::kTransmission);
    if (!reflects && !transmits) {
      add(out.absorbed, w.power);
      return Arrival::Ended;
    }
    if (reflects && transmits) {
      // A pane: reflected with probability pr = max R, transmitted with pt = max T, absorbed
      // otherwise. pr + pt <= 1, as R and T peak in the same channel (scene::pane), and the
      // lobe kept carries its weight over its probability, at most 1 in every channel: the
      // power stays exact and never grows.
      double pr = r.specular.max(), pt = r.transmitted.max();
      if (pr + pt > 1) {  // rounding only
        pr /= pr + pt;
        pt = 1 - pr;
      }
      const double u = choice();
      if (u < pr) {
        take(w, scaled(w.power, at_most_one((1 / pr) * r.specular)), out);
        w.d = reflect(w.d, hit.normal);
      } else if (u < pr + pt) {
        take(w, scaled(w.power, at_most_one((1 / pt) * r.transmitted)), out);  // straight on through the pane
      } else {
        add(out.absorbed, w.power);
        return Arrival::Ended;
      }
      return next_segment(w, out) ? Arrival::Onward : Arrival::Ended;
    }
    if (transmits) {
      take(w, scaled(w.power, r.transmitted), out);
    } else {
      take(w, scaled(w.power, r.specular), out);
      w.d = reflect(w.d, hit.normal);
    }
    return next_segment(w, out) ? Arrival::Onward : Arrival::Ended;
  }

  // After a diffuse landing's deposit: true (counted as truncated) when it was the last
  // segment a walk may have.
  bool capped(const Particle& w, Tallies& out) const {
    if (w.segment != o_.bounces) return false;
    add(out.truncated, w.power);
    return true;
  }

  // The diffuse reflectance where the particle landed (what arrive() gave as rho), for a
  // caller that bounces it later: the response at the landing, on its front (a landing that
  // bounces is on a lit side, and both sides of a two-sided face respond alike).
  scene::Color reflectance(const Particle& w) const { return scene::respond(s_, w.triangle, false, w.hu, w.hv).diffuse; }

  // The termination's rule after a diffuse landing of reflectance rho (reflectance()), with
  // u the bounce's first coordinate (a survivor's u is rescaled to stay uniform: a discrete
  // walk reuses it for the direction). True: the particle goes on, its power the new one.
  bool bounce(Particle& w, const scene::Color& rho, double& u, Tallies& out) const {
    std::array<std::uint64_t, 3> after{};
    if (roulette_) {
      // Survive with q = max rho; the coordinate's remainder stays uniform.
      const double q = rho.max();
      if (!(u < q)) {
        add(out.absorbed, w.power);
        return false;
      }
      u = std::min(u / q, std::nextafter(1.0, 0.0));
      after = scaled(w.power, rho / q);
    } else {
      after = scaled(w.power, rho);
      const std::uint64_t most = largest(after);
      if (hybrid_ && most < w.window) {
        // Below the window: survive with q = most / window, the survivor's power after x
        // window / most (its largest channel back at the window): the expected power is
        // after's, and no channel exceeds the window.
        const double q = static_cast<double>(most) / static_cast<double>(w.window);
        if (!(u < q)) {
          add(out.absorbed, w.power);
          return false;
        }
        u = std::min(u / q, std::nextafter(1.0, 0.0));
        for (std::size_t c = 0; c < 3; ++c) after[c] = static_cast<std::uint64_t>(static_cast<double>(after[c]) / q + 0.5);
      }
    }
    take(w, after, out);
    return next_segment(w, out);
  }

  // A discrete walk's new start: uniform on the element (corners c) it landed on, from two
  // coordinates of its own.
  static void restart(Particle& w, const std::array<scene::Vec3, 3>& c, double ua, double ub) {
    w.p = uniform_triangle_point(c[0], c[2], c[1], ua, ub);
  }

 private:
  static scene::Color at_most_one(const scene::Color& c) { return {std::min(c.r, 1.0), std::min(c.g, 1.0), std::min(c.b, 1.0)}; }
  // The particle's power becomes after; the difference is absorbed.
  static void take(Particle& w, const std::array<std::uint64_t, 3>& after, Tallies& out) {
    add_diff(out.absorbed, w.power, after);
    w.power = after;
  }
  // After a reflection or a bounce: false when the power is gone or the cap reached (a
  // mirror's reflection was the last segment: truncated).
  bool next_segment(Particle& w, Tallies& out) const {
    if (zero(w.power)) return false;
    if (++w.segment > o_.bounces) {
      add(out.truncated, w.power);
      return false;
    }
    return true;
  }

  const scene::Scene& s_;
  const WalkOptions& o_;
  bool roulette_, hybrid_;
};

}  // namespace qmcrad::solver::detail
