#pragma once
// The gather pass's estimators (internal; docs/ALGORITHM.md sections 2 and 5): at the first
// diffuse surface an eye ray reaches, the emission the eye sees, the direct light (eq. 6)
// of the emitters the light rule picks, each by its incident samples and a shadow ray, and
// the indirect light (eq. 9) of cosine-distributed gather rays reading the solution
// (SolutionLookup). The same direct and gather estimates with reflectance 1 give a
// point's irradiance (irradiance_at). What is kept of an eye sample for the adaptive image
// and neighbour reuse is a Sample.

#include <cstdint>
#include <memory>
#include <span>

#include "qmcrad/scene/normals.hpp"
#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/scene/scene.hpp"
#include "qmcrad/scene/surface.hpp"
#include "qmcrad/solver/render.hpp"
#include "qmcrad/solver/solution.hpp"

#include "../emitters/emitters.hpp"
#include "../light_choice.hpp"
#include "../sampling.hpp"
#include "solution_lookup.hpp"

namespace qmcrad::solver::detail {

inline constexpr std::uint32_t kNoSurface = 0xFFFFFFFFu;

// One eye sample's first diffuse hit, kept for neighbour reuse.
struct Sample {
  std::uint32_t surface = kNoSurface;  // the triangle side hit (kNoSurface: none)
  scene::Color weight{1, 1, 1};        // mirror attenuation on the way
  scene::Color rho;
  scene::Color base;    // emission + direct, before weight
  scene::Color gather;  // sum of the gather rays' radiance
  std::uint32_t count = 0;
  scene::Color escaped;  // weight x background when no diffuse hit
};

// The rays a thread cast, by kind.
struct Counters {
  std::uint64_t eye = 0, shadow = 0, gather = 0;
};

// A shading point: the position, the geometric normal n (of the side seen) and the shading
// normal ns (n itself where the triangle is shaded flat). Cosines are ns's; a direction
// below the geometric surface (n . d <= 0) brings nothing, whatever ns says.
struct ShadingPoint {
  scene::Vec3 x, n, ns;
  bool smooth = false;
  // The cosine of direction d for the estimators: 0 when d is below either plane.
  double cosine(scene::Vec3 d) const {
    const double c = scene::dot(ns, d);
    if (smooth && !(scene::dot(n, d) > 0)) return 0;
    return c;
  }
};

// A thread's working space: the light rule's, and its picks.
struct Scratch {
  LightScratch light;
  LightPicks picks;
};

class Estimator {
 public:
  // Everything must outlive this. Throws std::invalid_argument for a solution of another scene.
  Estimator(const scene::Scene& s, const scene::RayCaster& c, const Solution& sol, const RenderOptions& o);

  const LightRule& rule() const { return *rule_; }

  // Eye sample j of pixel: the ray from origin along dir, through up to mirror_depth mirrors.
  Sample eye_sample(scene::Vec3 origin, scene::Vec3 dir, std::uint64_t pixel, std::uint32_t j, Scratch& scratch,
                    Counters& c) const;

  // The irradiance at point i (x, unit normal n): the mean over spp samples of pi times
  // direct()'s and gather()'s estimates with reflectance 1 (each estimates E / pi).
  PointIrradiance irradiance(std::uint64_t i, scene::Vec3 x, scene::Vec3 n, Scratch& scratch, Counters& c) const;

  // The same samples kept apart per function of the solution's sky basis (the scene's
  // light its sky and ground alone): direct[k] the irradiance (W/m^2, luma) the function's
  // directions bring through the panes, indirect[k] what the surfaces reflect of its
  // light (each element's constant: no smooth reconstruction, no texture detail). Both
  // spans hold the basis's size, and are added to.
  void coefficients(std::uint64_t i, scene::Vec3 x, scene::Vec3 n, std::span<double> direct, std::span<double> indirect,
                    Scratch& scratch, Counters& c) const;

  // What a sun towards w (unit) of angular radius brings to x (unit normal n) per unit of
  // its direct normal irradiance: the mean over samples directions of its disc (a
  // Fibonacci spiral, uniform over the disc) of the cosine times the panes' transmittance
  // on the way (luma; 0 past anything else).
  double sun_fraction(scene::Vec3 x, scene::Vec3 n, scene::Vec3 w, double radius, std::uint32_t samples, Counters& c) const;

 private:
  scene::Color transmitted(scene::Vec3 x, scene::Vec3 n, scene::Vec3 target, Counters& c) const;
  scene::Color reflection_seen(const scene::Hit& h, const scene::Ray& ray, const scene::Color& w, Counters& c) const;
  static bool choose_lobe(const scene::Response& r, double u, scene::Color& weight);
  bool onward(const scene::Response& r, const scene::Hit& h, std::uint64_t key, std::uint32_t depth, scene::Color& w,
              scene::Ray& ray) const;
  scene::Color reflected(const Incident& in, const ShadingPoint& p, const scene::Color& rho, Counters& c) const;
  // Every incident sample of one light point (light_point's), each to sink(in, portal,
  // factor): through a portal or not, and its weight in the point's mean.
  template <class Sink>
  void light_samples(const EmitterView& v, const ShadingPoint& p, double u1, double u2, std::uint64_t sample, std::uint32_t point,
                     Sink&& sink) const;
  scene::Color light_point(const EmitterView& v, const ShadingPoint& p, const scene::Color& rho, double u1, double u2,
                           std::uint64_t sample, std::uint32_t point, Counters& c) const;
  // The light rule's picks at pt for eye sample j of pixel, each lit one to per_pick(pick, view).
  template <class PerPick>
  void for_each_pick(const ShadingPoint& pt, std::uint64_t pixel, std::uint32_t j, Scratch& scratch, PerPick&& per_pick) const;
  scene::Color direct(const ShadingPoint& pt, const scene::Color& rho, std::uint64_t pixel, std::uint32_t j, Scratch& scratch,
                      Counters& c, scene::Color* sky = nullptr, scene::Color* ground = nullptr) const;
  Sample shade(const scene::Hit& h, const scene::Color& rho, Sample smp, std::uint64_t pixel, std::uint32_t j, Scratch& scratch,
               Counters& c) const;
  // Inlined into gather() (its only caller): a call per gather ray cost 2% of the pass.
  // read(h, r, w) gives what the diffuse hit h (response r) sends back, times the way's w.
  template <class Read>
  [[gnu::always_inline]] inline scene::Color gather_ray(scene::Vec3 x, scene::Vec3 n, scene::Vec3 d, std::uint64_t key,
                                                        Counters& c, Read&& read) const;
  template <class Read>
  scene::Color gather(const ShadingPoint& pt, std::uint64_t pixel, std::uint32_t j, Counters& c, Read&& read) const;
  scene::Color gather(const ShadingPoint& pt, std::uint64_t pixel, std::uint32_t j, Counters& c) const;
  scene::Color escaped(scene::Vec3 d) const;

  const scene::Scene& s_;
  const scene::RayCaster& caster_;
  const RenderOptions& o_;
  SolutionLookup lookup_;
  Emitters emitters_;
  ScrambledSobolPairs pairs_;
  // Eye sample j of pixel p is sample p cap + j of the image for its keys: a pixel's
  // samples never share keys with another's (and fixed OS keeps the keys it always had).
  std::uint64_t cap_;
  std::unique_ptr<LightRule> rule_;
  scene::ShadingNormals shading_;  // empty: flat shading
  const Solution& sol_;
  bool panes_ = false;          // some triangle transmits: shadow rays cross surfaces
  std::uint64_t pane_key_ = 0;  // the panes' lobe choices' hash key
};

}  // namespace qmcrad::solver::detail
