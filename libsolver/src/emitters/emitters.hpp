#pragma once
// A scene's emitters, the one way both passes reach its light (internal). Emitter k has a
// kind (EmitterKind) and the kind's own index; each call below dispatches on the kind to
// its file (triangle.hpp, punctual.hpp, goniometric.hpp, sky.hpp, sun.hpp), where the kind also
// declares its type (kType: EmitterType, what the passes ask of it). A new kind: a file
// beside them, an EmitterKind, its emitters appended in the constructor, and a case in
// each switch below (every switch names every kind: the compiler lists one left out).

#include <cstdint>
#include <numbers>
#include <vector>

#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/emitters.hpp"

#include "emission.hpp"
#include "goniometric.hpp"
#include "portals.hpp"
#include "punctual.hpp"
#include "sky.hpp"
#include "sun.hpp"
#include "triangle.hpp"

namespace qmcrad::solver::detail {

class Emitters {
 public:
  // Every emitting triangle, in the order of scene.lights, then the light sources in
  // theirs. The scene must outlive this.
  explicit Emitters(const scene::Scene& s)
      : s_(s), goniometric_(s.light_sources().size()), sky_(s.light_sources().size()), ground_(s.light_sources().size()),
        portals_(s) {
    for (const scene::Material& m : s.materials()) varying_ = varying_ || (m.emits() && (m.emission_map || m.mask));
    for (std::size_t k = 0; k < s.lights().size(); ++k) {
      const std::uint32_t t = s.lights()[k];
      const bool two = s.is_two_sided(t);
      refs_.push_back({t, EmitterKind::Triangle, two});
      const double sides = two ? 2.0 : 1.0;
      // Untextured: the scene's light_power; an emission texture's: its bound's (TriangleLights::bound).
      const scene::Color p =
          s.material_of(t).emission_map ? (std::numbers::pi * s.area()[t]) * TriangleLights::bound(s, t) : s.light_power()[k];
      power_.push_back(sides * p);
    }
    for (std::uint32_t k = 0; k < s.light_sources().size(); ++k) {
      const scene::Light& l = s.light_sources()[k];
      switch (l.kind) {
        case scene::Light::Kind::Point:
        case scene::Light::Kind::Spot:
          refs_.push_back({k, l.kind == scene::Light::Kind::Point ? EmitterKind::Point : EmitterKind::Spot, false});
          power_.push_back(PointLights::power(l));
          break;
        case scene::Light::Kind::Directional:
          refs_.push_back({k, EmitterKind::Directional, false});
          power_.push_back(DirectionalLights::power(s, l));
          break;
        case scene::Light::Kind::Goniometric:
          goniometric_[k] = GoniometricLight(l);
          refs_.push_back({k, EmitterKind::Goniometric, false});
          power_.push_back(goniometric_[k].total() * l.intensity);
          break;
        case scene::Light::Kind::Sky:
          sky_[k] = SkyLight(s, l);
          refs_.push_back({k, EmitterKind::Sky, false});
          power_.push_back(sky_[k].power());
          if (l.ground.sum() > 0) {
            ground_[k] = GroundLight(l);
            refs_.push_back({k, EmitterKind::Ground, false});
            power_.push_back(ground_[k].power(s));
          }
          break;
        case scene::Light::Kind::Sun:
          refs_.push_back({k, EmitterKind::Sun, false});
          power_.push_back(SunLights::power(s, l));
          break;
      }
    }
    for (std::uint32_t k = 0; k < refs_.size(); ++k) {
      if (type(k) == EmitterType::Infinite) infinite_.push_back(k);
      // Births aimed at the portals (aimed()) carry at most 1 - kAimed of the table's
      // power each: the table holds the emitter's power over that.
      if (aims(k)) power_[k] = (1 / (1 - kAimed)) * power_[k];
    }
  }

  // The share of a sky's, a ground's and a sun's particles born on lines through the
  // portals, when the scene has portals (aimed()).
  static constexpr double kAimed = 0.5;

  std::size_t size() const { return refs_.size(); }
  bool empty() const { return refs_.empty(); }
  const EmitterRef& ref(std::size_t k) const { return refs_[k]; }
  // Emitter k's power per channel (both sides of a two-sided one): what the power table
  // chooses by; a start's Emission::weight may scale it down.
  const scene::Color& power(std::size_t k) const { return power_[k]; }
  // The power it emits in expectation: its power but for those whose starts are weighted
  // (an emission texture's triangle: the scene's mean over it; a CIE sky: its luminance's
  // integral, not the bound its particles are drawn from).
  scene::Color flux(std::size_t k) const {
    const EmitterRef& e = refs_[k];
    switch (e.kind) {
      case EmitterKind::Triangle: return (e.two_sided ? 2.0 : 1.0) * s_.light_power()[k];  // the triangles come first, in order
      case EmitterKind::Sky: return sky_[e.index].flux();
      case EmitterKind::Ground:
      case EmitterKind::Sun:
        if (!portals_.empty()) return (1 - kAimed) * power_[k];  // (the table's is raised: aimed())
        break;
      case EmitterKind::Point:
      case EmitterKind::Spot:
      case EmitterKind::Directional:
      case EmitterKind::Goniometric: break;  // every start carries the power
    }
    return power_[k];
  }

  // Emitter k's type, as its kind declares it.
  EmitterType type(std::size_t k) const {
    switch (refs_[k].kind) {
      case EmitterKind::Triangle: return TriangleLights::kType;
      case EmitterKind::Point:
      case EmitterKind::Spot: return PointLights::kType;
      case EmitterKind::Directional: return DirectionalLights::kType;
      case EmitterKind::Goniometric: return GoniometricLight::kType;
      case EmitterKind::Sky: return SkyLight::kType;
      case EmitterKind::Ground: return GroundLight::kType;
      case EmitterKind::Sun: return SunLights::kType;
    }
    return EmitterType::Area;
  }
  // Whether emitter k sends light to a point from one direction only (is_delta).
  bool delta(std::size_t k) const { return is_delta(type(k)); }

  // What a ray that leaves the scene along d (any length) sees: the sum of the infinite
  // emitters' radiance towards it (pbrt's Le of its infinite lights).
  scene::Color escaped(scene::Vec3 d) const {
    scene::Color sum{};
    if (infinite_.empty()) return sum;
    const scene::Vec3 w = (1 / scene::length(d)) * d;
    for (const std::uint32_t k : infinite_) sum = sum + radiance_towards(k, w);
    return sum;
  }

  // A particle's start on e from u0 (uniform in [0, 1): the power choice's remainder, which
  // a two-sided emitter splits for the side), u1 (the birth's second coordinate) and the
  // direction's two, u2 and u3: a Triangle leaves them to the caller (Emission::cosine),
  // the others draw their direction from them.
  Emission emit(const EmitterRef& e, double u0, double u1, double u2, double u3) const {
    switch (e.kind) {
      case EmitterKind::Triangle: return TriangleLights::emit(s_, e.index, e.two_sided, varying_, u0, u1);
      case EmitterKind::Point:
      case EmitterKind::Spot: return PointLights::emit(s_.light_sources()[e.index], u2, u3);
      case EmitterKind::Directional: return DirectionalLights::emit(s_, s_.light_sources()[e.index], u0, u1);
      case EmitterKind::Goniometric: {
        const scene::Light& l = s_.light_sources()[e.index];
        Emission em;
        em.p = l.position;
        em.d = goniometric_[e.index].direction(l, u0, u2, u3);
        em.n = em.d;  // no surface: the ray starts epsilon along its own direction
        em.triangle = kNoTriangle;
        em.cosine = false;
        return em;
      }
      case EmitterKind::Sky:
        if (!portals_.empty()) return aimed(e, u0, u1, u2, u3);
        return sky_[e.index].emit(s_, u0, u1, u2, u3);
      case EmitterKind::Ground:
        if (!portals_.empty()) return aimed(e, u0, u1, u2, u3);
        return ground_[e.index].emit(s_, u0, u1, u2, u3);
      case EmitterKind::Sun:
        if (!portals_.empty()) return aimed(e, u0, u1, u2, u3);
        return SunLights::emit(s_, s_.light_sources()[e.index], u0, u1, u2, u3);
    }
    return {};
  }
  // Fetches what emit(e, ...) reads (stage 0), then what that points to (stage 1), for a
  // caller that starts many particles at once; neither changes emit's answer.
  void prefetch(const EmitterRef& e, unsigned stage) const {
    switch (e.kind) {
      case EmitterKind::Triangle: TriangleLights::prefetch(s_, e.index, stage); return;
      case EmitterKind::Point:
      case EmitterKind::Spot:
      case EmitterKind::Directional:
      case EmitterKind::Goniometric:
      case EmitterKind::Sky:
      case EmitterKind::Ground:
      case EmitterKind::Sun: return;  // a light source's record is small, and one of few
    }
  }

  // Whether emitter k illuminates x: x is on a side it lights (a triangle's lit side, inside
  // a spot's cone, where a luminaire's table is not zero).
  bool illuminates(std::size_t k, scene::Vec3 x) const {
    const EmitterRef& e = refs_[k];
    switch (e.kind) {
      case EmitterKind::Triangle: return TriangleLights::illuminates(s_, e.index, e.two_sided, x);
      case EmitterKind::Point:
      case EmitterKind::Spot: return PointLights::illuminates(s_.light_sources()[e.index], x);
      case EmitterKind::Directional: return true;
      case EmitterKind::Goniometric: return goniometric_[e.index].illuminates(s_.light_sources()[e.index], x);
      case EmitterKind::Sky:
      case EmitterKind::Ground:
      case EmitterKind::Sun: return true;
    }
    return false;
  }
  // Emitter k as seen from x, of (shading) normal n.
  EmitterView view(std::size_t k, scene::Vec3 x, scene::Vec3 n) const {
    EmitterView v;
    v.emitter = static_cast<std::uint32_t>(k);
    v.n = n;
    v.lit = illuminates(k, x);
    if (!v.lit) return v;
    switch (refs_[k].kind) {
      case EmitterKind::Triangle: TriangleLights::view(s_, refs_[k].index, x, v); break;
      case EmitterKind::Point:
      case EmitterKind::Spot:
      case EmitterKind::Directional:
      case EmitterKind::Goniometric:
      case EmitterKind::Sky:
      case EmitterKind::Ground:
      case EmitterKind::Sun: break;  // nothing to set up
    }
    return v;
  }
  // Whether emitter k is a sky or its ground (the gather pass may take several of its samples at once).
  bool sky_or_ground(std::size_t k) const { return refs_[k].kind == EmitterKind::Sky || refs_[k].kind == EmitterKind::Ground; }
  // Whether emitter k's particles are aimed at the scene's portals (aimed()): a sky's, its
  // ground's or a sun's, when it has portals.
  bool aims(std::size_t k) const { return !portals_.empty() && (sky_or_ground(k) || refs_[k].kind == EmitterKind::Sun); }
  // Whether emitter k's light is also sampled through the scene's portals (portals.hpp):
  // a sky's or its ground's, when the scene has portals. Then incident() leaves out the
  // directions that cross a portal, and through_portals() samples those.
  bool samples_portals(std::size_t k) const {
    return !portals_.empty() && (refs_[k].kind == EmitterKind::Sky || refs_[k].kind == EmitterKind::Ground);
  }
  // One sample of the light of view v at x through the portals (samples_portals(v.emitter)).
  Incident through_portals(const EmitterView& v, scene::Vec3 x, double u1, double u2) const {
    if (!v.lit) return {};
    const Portals::Sample p = portals_.sample(x, v.n, u1, u2);
    if (!p.valid) return {};
    return from_outside_at(s_, x, v.n, p.w, radiance_towards(v.emitter, p.w), p.inv_pdf);
  }

  // One sample (u1, u2 uniform in [0, 1)) of the light of view v at x; epsilon is the ray
  // caster's (how far off the emitter's surface the shadow ray ends). A delta emitter's
  // sample is the same for every (u1, u2).
  Incident incident(const EmitterView& v, scene::Vec3 x, double u1, double u2, double epsilon) const {
    if (!v.lit) return {};
    if (samples_portals(v.emitter)) {  // the directions through a portal are through_portals()'s
      const Incident in = infinite_incident(v, x, u1, u2);
      return in.valid && portals_.first_crossed(x, in.direction) != Portals::kNone ? Incident{} : in;
    }
    switch (refs_[v.emitter].kind) {
      case EmitterKind::Triangle: return TriangleLights::incident(s_, refs_[v.emitter].index, varying_, v, x, u1, u2, epsilon);
      case EmitterKind::Point:
      case EmitterKind::Spot: return PointLights::incident(s_.light_sources()[refs_[v.emitter].index], x);
      case EmitterKind::Directional: return DirectionalLights::incident(s_, s_.light_sources()[refs_[v.emitter].index], x);
      case EmitterKind::Goniometric: {
        const std::uint32_t k = refs_[v.emitter].index;
        return goniometric_[k].incident(s_.light_sources()[k], x);
      }
      case EmitterKind::Sky:
      case EmitterKind::Ground: return infinite_incident(v, x, u1, u2);
      case EmitterKind::Sun: return SunLights::incident(s_, s_.light_sources()[refs_[v.emitter].index], x, v.n, u1, u2);
    }
    return {};
  }
  // A sky's, a ground's or a sun's particle where the scene has portals: its direction w as its own
  // (u2, u3), its line of direction w from a mixture, with probability kAimed a line
  // through a point uniform on the portals (by area), else one over the bounding disc as
  // without portals (u0 chooses and is rescaled; u1 the second coordinate). Its weight is
  // the disc's density over the mixture's, times 1 - kAimed (the table holds the power
  // over that): at most 1, and the expected power is the emitter's. A room lit through a
  // window then gets far more of its sky's particles (the disc's births meet its outside
  // walls) without bias.
  Emission aimed(const EmitterRef& e, double u0, double u1, double u2, double u3) const {
    const bool through = u0 < kAimed;
    const double v0 = through ? u0 / kAimed : (u0 - kAimed) / (1 - kAimed);
    Emission em = e.kind == EmitterKind::Sky      ? sky_[e.index].emit(s_, v0, u1, u2, u3)
                  : e.kind == EmitterKind::Ground ? ground_[e.index].emit(s_, v0, u1, u2, u3)
                                                  : SunLights::emit(s_, s_.light_sources()[e.index], v0, u1, u2, u3);
    const scene::Vec3 w = -1.0 * em.d;  // towards the sky
    if (through) {
      const scene::Vec3 p = portals_.point(v0, u1);
      em.p = DirectionalLights::beyond(s_, p, w);
    }
    const double R = DirectionalLights::radius(s_), disc = 1 / (std::numbers::pi * R * R);
    const scene::Vec3 c = s_.bounds().centre(), off = em.p - c;
    const bool in_disc = scene::length(off - scene::dot(off, w) * w) < R;
    const double mixture = (1 - kAimed) * (in_disc ? disc : 0.0) + kAimed * portals_.line_density(em.p, w);
    const double f = mixture > 0 && in_disc ? std::min(1.0, (1 - kAimed) * disc / mixture) : 0.0;
    em.weight = em.weighted ? f * em.weight : scene::Color{f, f, f};
    em.weighted = true;
    return em;
  }

  // A sky's or a ground's own sample (incident()).
  Incident infinite_incident(const EmitterView& v, scene::Vec3 x, double u1, double u2) const {
    const std::uint32_t k = refs_[v.emitter].index;
    return refs_[v.emitter].kind == EmitterKind::Sky ? sky_[k].incident(s_, x, v.n, u1, u2)
                                                     : ground_[k].incident(s_, x, v.n, u1, u2);
  }

  // Emitter k's unoccluded contribution at x (unit normal n; x on a lit side), summed over
  // the channels, before the reflectance: the integral of L cos(theta) over the directions
  // above x's tangent plane, exact (what cos(theta) radiance inv_pdf of incident()'s
  // samples averages to: Emitters.IncidentSamplesAverageToTheUnoccludedContribution).
  double unoccluded(std::size_t k, scene::Vec3 x, scene::Vec3 n) const {
    switch (refs_[k].kind) {
      case EmitterKind::Triangle: return TriangleLights::unoccluded(s_, refs_[k].index, x, n);
      case EmitterKind::Point:
      case EmitterKind::Spot: return PointLights::unoccluded(s_.light_sources()[refs_[k].index], x, n);
      case EmitterKind::Directional: return DirectionalLights::unoccluded(s_.light_sources()[refs_[k].index], n);
      case EmitterKind::Goniometric: {
        const std::uint32_t l = refs_[k].index;
        return goniometric_[l].unoccluded(s_.light_sources()[l], x, n);
      }
      case EmitterKind::Sky: return sky_[refs_[k].index].unoccluded(n);
      case EmitterKind::Ground: return ground_[refs_[k].index].unoccluded(n);
      case EmitterKind::Sun: return SunLights::unoccluded(s_.light_sources()[refs_[k].index], n);
    }
    return 0;
  }

 private:
  // What infinite emitter k sends along the unit direction w (escaped()).
  scene::Color radiance_towards(std::uint32_t k, scene::Vec3 w) const {
    switch (refs_[k].kind) {
      case EmitterKind::Sky: return sky_[refs_[k].index].radiance(w);
      case EmitterKind::Ground: return ground_[refs_[k].index].radiance(w);
      case EmitterKind::Sun: return SunLights::radiance(s_.light_sources()[refs_[k].index], w);
      case EmitterKind::Triangle:
      case EmitterKind::Point:
      case EmitterKind::Spot:
      case EmitterKind::Directional:
      case EmitterKind::Goniometric: break;  // not infinite: no escaping ray sees them
    }
    return {};
  }

  const scene::Scene& s_;
  bool varying_ = false;  // some emitting material has an emission texture or a cut-out
  std::vector<EmitterRef> refs_;
  std::vector<scene::Color> power_;
  std::vector<GoniometricLight> goniometric_;  // per light source (set for the goniometric ones)
  std::vector<SkyLight> sky_;                  // per light source (set for the skies)
  std::vector<GroundLight> ground_;            // per light source (set for skies with a ground)
  std::vector<std::uint32_t> infinite_;        // the emitters of type Infinite, in order
  Portals portals_;                            // the scene's openings (portals.hpp)
};

}  // namespace qmcrad::solver::detail
