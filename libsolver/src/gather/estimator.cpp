#include "estimator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "qmcrad/qmc/bits.hpp"
#include "qmcrad/scene/photometry.hpp"
#include "qmcrad/scene/surface.hpp"

namespace qmcrad::solver::detail {

using scene::Color;
using scene::Vec3;
using std::numbers::pi;

Estimator::Estimator(const scene::Scene& s, const scene::RayCaster& c, const Solution& sol, const RenderOptions& o)
    : s_(s), caster_(c), o_(o), lookup_(s, sol, o.smooth), emitters_(s), cap_(std::max(o.spp, o.max_spp)),
      rule_(make_light_rule(emitters_, o, cap_)), sol_(sol) {
  if (o.crease_angle > 0) shading_ = scene::crease_normals(s, o.crease_angle);
  for (std::size_t t = 0; t < s.triangle_count() && !panes_; ++t)
    panes_ = scene::lobes(s.material_of(t).kind).has(scene::Lobes::kTransmission);
  pane_key_ = qmc::mix64(o.seed ^ salt::kPane);
}

// What reaches x (geometric normal n) from target along the straight line: 1 with nothing
// between, 0 past a surface that does not transmit, and the product of the transmittances
// (at each crossing's angle) of the panes it crosses. A scene without panes asks the ray
// caster's occlusion test; with them, a ray crosses at most kMaxCrossings (a pane is one
// surface: a glazing of two panes is two crossings; past that many it is taken as blocked).
Color Estimator::transmitted(Vec3 x, Vec3 n, Vec3 target, Counters& c) const {
  ++c.shadow;
  scene::Ray ray = caster_.spawn_to(x, n, target);
  if (!panes_) return caster_.occluded(ray) ? Color{} : Color{1, 1, 1};
  constexpr int kMaxCrossings = 16;
  Color w{1, 1, 1};
  for (int crossing = 0;; ++crossing) {
    const scene::Hit h = caster_.intersect(ray);
    if (!h.hit()) return w;
    const scene::Response r = scene::respond(s_, h.triangle, h.back_face, h.u, h.v, ray.direction);
    if (!r.lobes.has(scene::Lobes::kTransmission) || crossing == kMaxCrossings) return {};
    w = w * r.transmitted;
    if (!(w.max() > 0)) return {};
    ++c.shadow;
    ray = caster_.spawn_to(inset(s_, h.triangle, h.point, caster_.epsilon()), h.normal, target);
  }
}

// At a pane (reflectance R, transmittance T for the arriving ray), the lobe a ray follows,
// chosen with probability in proportion to the lobes' mean weights by the number u: true
// for the reflection. weight is multiplied by the chosen lobe's weight over its probability.
bool Estimator::choose_lobe(const scene::Response& r, double u, Color& weight) {
  const double sr = r.specular.sum(), st = r.transmitted.sum();
  if (!(sr + st > 0)) {
    weight = {};
    return true;
  }
  const double pr = sr / (sr + st);
  const bool reflect = u < pr;
  weight = weight * (reflect ? (1 / pr) * r.specular : (1 / (1 - pr)) * r.transmitted);
  return reflect;
}

// One sample of the light emitter view v sends to p: the emitter's incident sample
// (emitters/); a sky's or ground's the mean of sky_samples of them when more than one, and
// with portals, besides, the mean of portal_samples directions through them (the two
// cover the directions between them: emitters/portals.hpp), an Owen-scrambled (0,2)-net
// keyed by the eye sample, the light point and the emitter. Each incident sample goes to
// sink(in, portal, factor): through a portal or not, and its weight in the sample's sum.
template <class Sink>
void Estimator::light_samples(const EmitterView& v, const ShadingPoint& p, double u1, double u2, std::uint64_t sample,
                              std::uint32_t point, Sink&& sink) const {
  if (o_.sky_samples > 1 && emitters_.sky_or_ground(v.emitter)) {  // a net of the sky's own directions
    const std::uint64_t k0 = qmc::hash_words(qmc::hash_words(o_.seed ^ salt::kSkySamples, sample, point), v.emitter);
    const std::uint64_t k1 = qmc::mix64(k0 ^ salt::kSecondKey);
    for (std::uint32_t g = 0; g < o_.sky_samples; ++g) {
      const auto [a, b] = pairs_(g, k0, k1);
      sink(emitters_.incident(v, p.x, a, b, caster_.epsilon()), false, 1.0 / o_.sky_samples);
    }
  } else {
    sink(emitters_.incident(v, p.x, u1, u2, caster_.epsilon()), false, 1.0);
  }
  if (!emitters_.samples_portals(v.emitter)) return;
  const std::uint64_t k0 = qmc::hash_words(qmc::hash_words(o_.seed ^ salt::kPortals, sample, point), v.emitter);
  const std::uint64_t k1 = qmc::mix64(k0 ^ salt::kSecondKey);
  for (std::uint32_t g = 0; g < o_.portal_samples; ++g) {
    const auto [a, b] = pairs_(g, k0, k1);
    sink(emitters_.through_portals(v, p.x, a, b), true, 1.0 / o_.portal_samples);
  }
}

// One sample of the light emitter view v sends to p, reflected by rho: light_samples'
// means (each sum scaled once, as their weights say).
Color Estimator::light_point(const EmitterView& v, const ShadingPoint& p, const Color& rho, double u1, double u2,
                             std::uint64_t sample, std::uint32_t point, Counters& c) const {
  Color out{}, through{};
  light_samples(v, p, u1, u2, sample, point, [&](const Incident& in, bool portal, double) {
    Color& sum = portal ? through : out;
    sum = sum + reflected(in, p, rho, c);
  });
  if (o_.sky_samples > 1 && emitters_.sky_or_ground(v.emitter)) out = (1.0 / o_.sky_samples) * out;
  if (!emitters_.samples_portals(v.emitter)) return out;
  return out + (1.0 / o_.portal_samples) * through;
}

// What the incident sample in brings to p, reflected by rho (none when it is not valid,
// below p's plane or in shadow).
Color Estimator::reflected(const Incident& in, const ShadingPoint& p, const Color& rho, Counters& c) const {
  if (!in.valid) return {};
  const double cos_x = p.cosine(in.direction);
  if (!(cos_x > 0)) return {};
  const Color through = transmitted(p.x, p.n, in.target, c);
  if (!(through.max() > 0)) return {};
  return (cos_x * in.inv_pdf / pi) * (through * rho * in.radiance);
}

// The light rule's picks at pt for eye sample j of pixel: per_pick(pick, view) for each
// emitter that lights pt.
template <class PerPick>
void Estimator::for_each_pick(const ShadingPoint& pt, std::uint64_t pixel, std::uint32_t j, Scratch& scratch,
                              PerPick&& per_pick) const {
  if (emitters_.empty()) return;
  rule_->sample({pt.x, pt.ns, pixel, j, scratch.light}, scratch.picks);
  for (const LightPicks::Pick& pick : scratch.picks.picks) {
    const EmitterView v = emitters_.view(pick.emitter, pt.x, pt.ns);
    if (v.lit) per_pick(pick, v);
  }
}

// Direct light at x (eq. 6) for eye sample j of pixel: the emitters the light rule picks,
// each the mean over the light samples (eq. 6's N) of its weight times its points'
// estimates.
Color Estimator::direct(const ShadingPoint& pt, const Color& rho, std::uint64_t pixel, std::uint32_t j, Scratch& scratch,
                        Counters& c, Color* sky, Color* ground) const {
  Color sum{};
  for_each_pick(pt, pixel, j, scratch, [&](const LightPicks::Pick& pick, const EmitterView& v) {
    Color light{};
    for (std::uint32_t k = pick.first; k < pick.first + pick.count; ++k)
      light = light + light_point(v, pt, rho, scratch.picks.points[k][0], scratch.picks.points[k][1], pixel * cap_ + j, k, c);
    sum = sum + pick.weight * light;
    if (sky && emitters_.ref(pick.emitter).kind == EmitterKind::Sky) *sky = *sky + (pick.weight / o_.light_samples) * light;
    if (ground && emitters_.ref(pick.emitter).kind == EmitterKind::Ground)
      *ground = *ground + (pick.weight / o_.light_samples) * light;
  });
  return (1.0 / o_.light_samples) * sum;
}

// The reflected radiance a gather ray from x in direction d brings back: through up to
// mirror_depth specular reflections and pane crossings (a pane's lobe chosen by a number
// hashed from key and the depth), the solution's at the diffuse surface it reaches.
template <class Read>
Color Estimator::gather_ray(Vec3 x, Vec3 n, Vec3 d, std::uint64_t key, Counters& c, Read&& read) const {
  Color w{1, 1, 1};
  scene::Ray ray = caster_.spawn(x, n, d);
  for (std::uint32_t depth = 0;; ++depth) {
    ++c.gather;
    const scene::Hit h = caster_.intersect(ray);
    if (!h.hit()) return w * o_.background;
    const scene::Response r = scene::respond(s_, h.triangle, h.back_face, h.u, h.v, ray.direction);
    if (r.lobes.has(scene::Lobes::kDiffuse)) return read(h, r, w);
    if (!onward(r, h, key, depth, w, ray)) return {};
  }
}

// After a specular surface h (response r) on a ray's way: false when the ray ends there
// (a surface of no lobe, the depth cap); else the ray goes on, reflected or through the
// pane (the lobe chosen by a number hashed from key and depth), and w takes its weight.
bool Estimator::onward(const scene::Response& r, const scene::Hit& h, std::uint64_t key, std::uint32_t depth, Color& w,
                       scene::Ray& ray) const {
  const bool reflects = r.lobes.has(scene::Lobes::kSpecular), transmits = r.lobes.has(scene::Lobes::kTransmission);
  if ((!reflects && !transmits) || depth >= o_.mirror_depth) return false;
  bool reflect_it = reflects;
  if (reflects && transmits) {
    reflect_it = choose_lobe(r, qmc::fixed_to_double(qmc::hash_words(pane_key_, key, depth)), w);
  } else {
    w = w * (reflects ? r.specular : r.transmitted);
  }
  const Vec3 d = reflect_it ? reflect(ray.direction, h.normal) : ray.direction;
  ray = caster_.spawn(inset(s_, h.triangle, h.point, caster_.epsilon()), h.normal, d);
  return w.max() > 0;
}

// Eye sample j of pixel: through up to mirror_depth specular reflections and pane
// crossings (each scaling the sample by its weight), the first diffuse surface's emission,
// direct light and gather rays; what escapes sees the background and the skies.
Sample Estimator::eye_sample(Vec3 origin, Vec3 dir, std::uint64_t pixel, std::uint32_t j, Scratch& scratch, Counters& c) const {
  Sample smp;
  scene::Ray ray{origin, dir};
  const std::uint64_t key = qmc::mix64(pixel * cap_ + j);
  for (std::uint32_t depth = 0;; ++depth) {
    ++c.eye;
    const scene::Hit h = caster_.intersect(ray);
    if (!h.hit()) {
      // Irradiance: no surface, no value (the background lights surfaces, through gathers).
      if (!o_.irradiance) smp.escaped = smp.escaped + smp.weight * (o_.background + escaped(ray.direction));
      return smp;
    }
    const scene::Response r = scene::respond(s_, h.triangle, h.back_face, h.u, h.v, ray.direction);
    if (r.lobes.has(scene::Lobes::kDiffuse)) return shade(h, r.diffuse, smp, pixel, j, scratch, c);
    // A pane the eye sees: its transmission followed (the sample's weight times T) and its
    // reflection added at once (reflection_seen), not a choice between them, whose rare
    // reflections would speckle a window. Irradiance: the surface behind it, its own.
    if (r.lobes.has(scene::Lobes::kSpecular) && r.lobes.has(scene::Lobes::kTransmission) && depth < o_.mirror_depth) {
      if (!o_.irradiance) {
        smp.escaped = smp.escaped + reflection_seen(h, ray, smp.weight * r.specular, c);
        smp.weight = smp.weight * r.transmitted;
        if (!(smp.weight.max() > 0)) return smp;
      }
      ray = caster_.spawn(inset(s_, h.triangle, h.point, caster_.epsilon()), h.normal, ray.direction);
      continue;
    }
    // The unlit back of a one-sided face, or a surface of no lobe: black. A mirror or a
    // pane shows the surface it reflects or lets through; its irradiance is that surface's own.
    Color w = smp.weight;
    if (!onward(r, h, key, depth, w, ray)) return smp;
    if (!o_.irradiance) smp.weight = w;
  }
}

// What a pane at h reflects to the eye along ray, times w: the radiance the reflected ray
// meets, the solution's there (its emission and L_A, as a gather ray reads it), or the
// background and the skies where it leaves the scene; a mirror or a pane seen in the pane
// is left out (a reflection of a reflection, below 1% of the view through clear glass).
Color Estimator::reflection_seen(const scene::Hit& h, const scene::Ray& ray, const Color& w, Counters& c) const {
  if (!(w.max() > 0)) return {};
  const scene::Ray rr =
      caster_.spawn(inset(s_, h.triangle, h.point, caster_.epsilon()), h.normal, reflect(ray.direction, h.normal));
  ++c.eye;
  const scene::Hit m = caster_.intersect(rr);
  if (!m.hit()) return w * (o_.background + escaped(rr.direction));
  const scene::Response r = scene::respond(s_, m.triangle, m.back_face, m.u, m.v, rr.direction);
  if (!r.lobes.has(scene::Lobes::kDiffuse)) return {};
  Color L = lookup_.reflected_at(m, r.diffuse);
  if (o_.emission) L = L + s_.emission_at(m.triangle, m.u, m.v);
  return w * L;
}

// The eye sample smp's first diffuse hit h, of reflectance rho: its surface, emission,
// direct light and gather rays.
Sample Estimator::shade(const scene::Hit& h, const Color& rho, Sample smp, std::uint64_t pixel, std::uint32_t j, Scratch& scratch,
                        Counters& c) const {
  const std::uint32_t t = h.triangle;
  const Vec3 x = inset(s_, t, h.point, caster_.epsilon());
  const Vec3 n = h.back_face ? -1.0 * h.normal : h.normal;
  ShadingPoint pt{x, n, n};
  if (!shading_.smooth.empty() && shading_.smooth[t]) {
    const Vec3 ns = scene::shading_normal(s_, shading_, t, 1 - h.u - h.v, h.u, h.v);
    pt.ns = h.back_face ? -1.0 * ns : ns;
    pt.smooth = true;
  }
  smp.surface = lookup_.side_of(h);
  // Irradiance: the same estimate with reflectance 1 and no emission is E / pi.
  smp.rho = o_.irradiance ? Color{1, 1, 1} : rho;
  smp.base = o_.emission && !o_.irradiance ? s_.emission_at(t, h.u, h.v) : scene::Color{};
  if (o_.direct) smp.base = smp.base + direct(pt, smp.rho, pixel, j, scratch, c);
  if (o_.indirect) {
    smp.gather = gather(pt, pixel, j, c);
    smp.count = o_.gather;
  }
  return smp;
}

// What an eye ray that leaves the scene along d sees of the emitters (with emission on).
Color Estimator::escaped(Vec3 d) const { return o_.emission ? emitters_.escaped(d) : Color{}; }

// The sum of eye sample j's gather rays' radiance at pt (cosine-distributed about ns),
// each the read of its diffuse hit.
template <class Read>
Color Estimator::gather(const ShadingPoint& pt, std::uint64_t pixel, std::uint32_t j, Counters& c, Read&& read) const {
  const std::uint64_t k0 = qmc::hash_words(o_.seed, pixel * cap_ + j, salt::kGather), k1 = qmc::mix64(k0 + 1);
  Color sum{};
  for (std::uint32_t g = 0; g < o_.gather; ++g) {
    const auto [u1, u2] = pairs_(g, k0, k1);
    const Vec3 d = cosine_direction(pt.ns, u1, u2);
    // A direction below the geometric surface (a shading normal tilted away) is lost.
    if (!pt.smooth || scene::dot(pt.n, d) > 0) sum = sum + gather_ray(pt.x, pt.n, d, k1 ^ g, c, read);
  }
  return sum;
}

// The solution's reflected radiance at each gather ray's hit.
Color Estimator::gather(const ShadingPoint& pt, std::uint64_t pixel, std::uint32_t j, Counters& c) const {
  return gather(pt, pixel, j, c, [&](const scene::Hit& h, const scene::Response& r, const Color& w) {
    return w * lookup_.reflected_at(h, r.diffuse);
  });
}

void Estimator::coefficients(std::uint64_t i, Vec3 x, Vec3 n, std::span<double> direct, std::span<double> indirect,
                             Scratch& scratch, Counters& c) const {
  const SkyBasis& basis = *sol_.basis;
  const ShadingPoint pt{x, n, n};
  rule_->begin_pixel(i, scratch.light);
  for (std::uint32_t j = 0; j < o_.spp; ++j) {
    // Direct: each incident sample into its function's bin, weighted as irradiance()'s
    // estimate weighs it (pi / spp, the pick's weight over the light samples, its own).
    if (o_.direct)
      for_each_pick(pt, i, j, scratch, [&](const LightPicks::Pick& pick, const EmitterView& v) {
        const EmitterKind kind = emitters_.ref(pick.emitter).kind;
        if (kind != EmitterKind::Sky && kind != EmitterKind::Ground) return;  // a sun's direct light is found apart
        const bool ground = kind == EmitterKind::Ground;
        const double scale = pi / o_.spp * pick.weight / o_.light_samples;
        for (std::uint32_t k = pick.first; k < pick.first + pick.count; ++k)
          light_samples(v, pt, scratch.picks.points[k][0], scratch.picks.points[k][1], i * cap_ + j, k,
                        [&](const Incident& in, bool, double factor) {
                          const Color e = reflected(in, pt, {1, 1, 1}, c);
                          if (e.max() > 0) direct[basis.of(in.direction, ground)] += scale * factor * scene::luma(e);
                        });
      });
    // Indirect: each gather ray's hit, every function's reflected radiance there.
    if (o_.indirect && o_.gather) {
      const double scale = pi / (static_cast<double>(o_.spp) * o_.gather);
      gather(pt, i, j, c, [&](const scene::Hit& h, const scene::Response&, const Color& w) {
        const SolutionLookup::Piece piece = lookup_.piece_at(h);
        const Color* values =
            (piece.back ? sol_.basis_reflected_back : sol_.basis_reflected).data() + piece.index * indirect.size();
        // luma(w * value) with the way's weight and the luma's folded together once a hit.
        const Color lw{scale * scene::kLumaR * w.r, scale * scene::kLumaG * w.g, scale * scene::kLumaB * w.b};
        for (std::size_t k = 0; k < indirect.size(); ++k)
          indirect[k] += lw.r * values[k].r + lw.g * values[k].g + lw.b * values[k].b;
        return Color{};
      });
    }
  }
}

double Estimator::sun_fraction(Vec3 x, Vec3 n, Vec3 w, double radius, std::uint32_t samples, Counters& c) const {
  Vec3 t, b;
  frame(w, t, b);
  const double golden = pi * (3 - std::sqrt(5.0)), reach = std::tan(radius);
  double sum = 0;
  for (std::uint32_t k = 0; k < samples; ++k) {
    const double r = reach * std::sqrt((k + 0.5) / samples), phi = golden * k;
    const Vec3 d = normalized(w + (r * std::cos(phi)) * t + (r * std::sin(phi)) * b);
    const double cos_x = dot(n, d);
    if (!(cos_x > 0)) continue;
    sum += cos_x * scene::luma(transmitted(x, n, DirectionalLights::beyond(s_, x, d), c));
  }
  return sum / samples;
}

PointIrradiance Estimator::irradiance(std::uint64_t i, Vec3 x, Vec3 n, Scratch& scratch, Counters& c) const {
  const ShadingPoint pt{x, n, n};
  rule_->begin_pixel(i, scratch.light);
  PointIrradiance out;
  for (std::uint32_t j = 0; j < o_.spp; ++j) {
    if (o_.direct) out.direct = out.direct + direct(pt, {1, 1, 1}, i, j, scratch, c, &out.sky, &out.ground);
    if (o_.indirect && o_.gather) out.indirect = out.indirect + (1.0 / o_.gather) * gather(pt, i, j, c);
  }
  out.direct = (pi / o_.spp) * out.direct;
  out.sky = (pi / o_.spp) * out.sky;
  out.ground = (pi / o_.spp) * out.ground;
  out.indirect = (pi / o_.spp) * out.indirect;
  return out;
}

}  // namespace qmcrad::solver::detail
