#include "qmcrad/solver/render.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <thread>

#include "qmcrad/qmc/bits.hpp"
#include "qmcrad/qmc/radical_inverse.hpp"
#include "qmcrad/qmc/scramble.hpp"
#include "qmcrad/qmc/sequence.hpp"
#include "qmcrad/scene/normals.hpp"
#include "qmcrad/scene/photometry.hpp"
#include "emitters/emitters.hpp"
#include "light_choice.hpp"
#include "parallel.hpp"
#include "sampling.hpp"

namespace qmcrad::solver {

using scene::Color;
using scene::Vec3;

namespace {

using std::numbers::pi;
constexpr std::uint32_t kNone = 0xFFFFFFFFu;

// One eye sample's first diffuse hit, kept for neighbour reuse.
struct Sample {
  std::uint32_t surface = kNone;
  Color weight{1, 1, 1};  // mirror attenuation on the way
  Color rho;
  Color base;    // emission + direct, before weight
  Color gather;  // sum of the gather rays' radiance
  std::uint32_t count = 0;
  Color escaped;  // weight x background when no diffuse hit
};

// A pixel's eye samples that first hit the same surface, summed: what neighbour reuse needs.
struct Group {
  std::uint32_t surface;
  std::uint32_t count;  // gather rays
  Color gather;         // their radiance, summed
  Color weight_rho;     // sum over the samples of weight x rho
};

// One image row: per pixel its constant part (escaped + weight x (emission + direct)) and
// its groups, flat with offsets (most pixels have one or two).
struct Row {
  std::vector<Color> constant;
  std::vector<std::uint32_t> begin;  // groups of pixel x: [begin[x], begin[x + 1])
  std::vector<Group> groups;
};

// A pixel's eye samples so far: their count and the sum and sum of squares of their
// luminance (Rec. 709 weights of the linear RGB).
struct PixelStats {
  double sum = 0, sum_sq = 0;
  std::uint32_t n = 0;
  double mean() const { return n ? sum / n : 0.0; }
  // The standard error of the mean, from the samples' spread (infinite below 2 samples).
  double standard_error() const {
    if (n < 2) return std::numeric_limits<double>::infinity();
    return std::sqrt(std::max(0.0, (sum_sq - sum * sum / n) / (n - 1)) / n);
  }
};

inline double luminance(const Color& c) { return scene::luma(c); }

struct Counters {
  std::uint64_t eye = 0, shadow = 0, gather = 0;
};

// A shading point: the position, the geometric normal n (of the side seen) and the shading
// normal ns (n itself where the triangle is shaded flat). Cosines are ns's; a direction
// below the geometric surface (n . d <= 0) brings nothing, whatever ns says.
struct Point {
  Vec3 x, n, ns;
  bool smooth = false;
  // The cosine of direction d for the estimators: 0 when d is below either plane.
  double cosine(Vec3 d) const {
    const double c = scene::dot(ns, d);
    if (smooth && !(scene::dot(n, d) > 0)) return 0;
    return c;
  }
};

// A thread's working space: the light rule's, and its picks.
struct Scratch {
  detail::LightScratch light;
  detail::LightPicks picks;
};

class Renderer {
 public:
  Renderer(const scene::Scene& s, const scene::RayCaster& c, const Solution& sol, const RenderOptions& o)
      : s_(s), caster_(c), o_(o), table_(s), emitters_(s), cap_(std::max(o.spp, o.max_spp)),
        rule_(detail::make_light_rule(emitters_, o, cap_)) {
    if (o.crease_angle > 0) shading_ = scene::crease_normals(s, o.crease_angle);
    for (const scene::Light& l : s.light_sources)
      if (l.kind == scene::Light::Kind::Sky) skies_.push_back(&l);
    if (sol.triangle_count() != s.triangle_count()) throw std::invalid_argument("the solution is of another scene");
    textured_ = std::any_of(s.materials.begin(), s.materials.end(),
                            [](const scene::Material& m) { return !m.mirror && m.reflectance_map; });
    if (sol.per_triangle() && !o.smooth) {
      surface_radiance_.assign(table_.size(), {});
      for (std::uint32_t t = 0; t < s.triangle_count(); ++t) {
        surface_radiance_[t] = sol.reflected[t];
        if (table_.has_back(t)) surface_radiance_[table_.back(t)] = sol.reflected_back[t];
      }
      if (textured_) surface_incident_ = incident_light(sol, table_);
      return;
    }
    // Per element (a per-triangle solution's triangles are whole elements): fronts are
    // elements, backs follow (SurfaceMap).
    mesh_.emplace(elements_of(sol), s.triangle_count());
    elements_.emplace(s, *mesh_);
    surface_radiance_ = sol.reflected;
    surface_radiance_.resize(elements_->size());
    for (std::uint32_t i = 0; i < elements_->pieces(); ++i)
      if (elements_->has_back(i)) surface_radiance_[elements_->back(i)] = sol.reflected_back[i];
    if (textured_) surface_incident_ = incident_light(sol, *elements_);
    if (o.smooth) {
      // The linear reconstruction of the reflected radiance (front sides): per vertex the
      // area-weighted mean of the elements sharing it (smooth_radiance, on L_A alone), and
      // the same of the incident light a texture multiplies.
      std::vector<Color> fronts;
      if (textured_)
        fronts.assign(surface_incident_.begin(), surface_incident_.begin() + static_cast<std::ptrdiff_t>(elements_->pieces()));
      SmoothRadiance sm = smooth_radiance(sol, s, false, textured_ ? &fronts : nullptr);
      vertex_radiance_ = std::move(sm.values);
      vertex_incident_ = std::move(sm.irradiance);
      corners_ = std::move(sm.corners);
    }
  }

  // E / pi of every surface from its tally (fronts are pieces, backs follow): the light a
  // textured surface reflects at a point times its reflectance there.
  static std::vector<Color> incident_light(const Solution& sol, const SurfaceMap& map) {
    std::vector<Color> out(map.size());
    for (std::uint32_t i = 0; i < map.pieces(); ++i) {
      if (sol.mirror[i] || !(sol.area[i] > 0)) continue;
      const double k = 1.0 / (pi * sol.area[i]);
      for (const std::uint32_t u : {i, map.back(i)})
        out[u] = k * Color{incoming_power(sol, u, 0), incoming_power(sol, u, 1), incoming_power(sol, u, 2)};
    }
    return out;
  }

  // The reflected radiance at a hit: its triangle side's, or its element's (piecewise
  // constant, or linear across the element with smooth); on a textured surface, the
  // texture's reflectance at the hit times the incident light there.
  Color reflected_at(const scene::Hit& h) const {
    if (textured_ && s_.material_of(h.triangle).reflectance_map)
      return s_.reflectance_at(h.triangle, h.u, h.v) * value_at(h, surface_incident_, vertex_incident_);
    return value_at(h, surface_radiance_, vertex_radiance_);
  }

  // A per-surface value at a hit (per_vertex: its linear reconstruction on front sides).
  Color value_at(const scene::Hit& h, const std::vector<Color>& per_surface, const std::vector<Color>& per_vertex) const {
    if (!mesh_) return per_surface[table_.surface(h.triangle, h.back_face)];
    Barycentric w{1 - h.u - h.v, h.u, h.v};
    const std::uint32_t e = mesh_->locate(h.triangle, w);
    if (h.back_face && elements_->has_back(e)) return per_surface[elements_->back(e)];
    if (corners_.empty()) return per_surface[e];
    // The hit's coordinates inside its element: the same descent locate made.
    for (unsigned l = 0; l < mesh_->elements()[e].level; ++l) descend(w);
    const auto& c = corners_[e];
    return w[0] * per_vertex[c[0]] + w[1] * per_vertex[c[1]] + w[2] * per_vertex[c[2]];
  }

  const detail::LightRule& rule() const { return *rule_; }

  bool two_sided(std::uint32_t t) const { return s_.is_two_sided(t); }

  // One sample of the light emitter view v sends to p, reflected by rho: the emitter's
  // incident sample (emitters/), its cosine at p and a shadow ray.
  Color light_point(const detail::EmitterView& v, const Point& p, const Color& rho, double u1, double u2, Counters& c) const {
    const detail::Incident in = emitters_.incident(v, p.x, u1, u2, caster_.epsilon());
    if (!in.valid) return {};
    const double cos_x = p.cosine(in.direction);
    if (!(cos_x > 0)) return {};
    ++c.shadow;
    if (caster_.occluded(caster_.spawn_to(p.x, p.n, in.target))) return {};
    return (cos_x * in.inv_pdf / pi) * (rho * in.radiance);
  }

  // Direct light at x (eq. 6) for eye sample j of pixel: the emitters the light rule picks,
  // each the mean over the light samples (eq. 6's N) of its weight times its points'
  // estimates.
  Color direct(const Point& pt, const Color& rho, std::uint64_t pixel, std::uint32_t j, Scratch& scratch, Counters& c) const {
    if (emitters_.empty()) return {};
    rule_->sample({pt.x, pt.ns, pixel, j, scratch.light}, scratch.picks);
    Color sum{};
    for (const detail::LightPicks::Pick& pick : scratch.picks.picks) {
      const detail::EmitterView v = emitters_.view(pick.emitter, pt.x, pt.ns);
      if (!v.lit) continue;
      Color light{};
      for (std::uint32_t k = pick.first; k < pick.first + pick.count; ++k)
        light = light + light_point(v, pt, rho, scratch.picks.points[k][0], scratch.picks.points[k][1], c);
      sum = sum + pick.weight * light;
    }
    return (1.0 / o_.light_samples) * sum;
  }

  // The reflected radiance a gather ray from x in direction d brings back.
  Color gather_ray(Vec3 x, Vec3 n, Vec3 d, Counters& c) const {
    Color w{1, 1, 1};
    scene::Ray ray = caster_.spawn(x, n, d);
    for (std::uint32_t depth = 0;; ++depth) {
      ++c.gather;
      const scene::Hit h = caster_.intersect(ray);
      if (!h.hit()) return w * o_.background;
      const scene::Material& m = s_.material_of(h.triangle);
      if (h.back_face && !two_sided(h.triangle)) return {};
      if (m.mirror && depth < o_.mirror_depth) {
        w = w * m.reflectance;
        ray = caster_.spawn(detail::inset(s_, h.triangle, h.point, caster_.epsilon()), h.normal,
                            detail::reflect(ray.direction, h.normal));
        continue;
      }
      if (m.mirror) return {};
      return w * reflected_at(h);
    }
  }

  Sample eye_sample(Vec3 origin, Vec3 dir, std::uint64_t pixel, std::uint32_t j, Scratch& scratch, Counters& c) const {
    Sample smp;
    scene::Ray ray{origin, dir};
    for (std::uint32_t depth = 0;; ++depth) {
      ++c.eye;
      const scene::Hit h = caster_.intersect(ray);
      if (!h.hit()) {
        // Irradiance: no surface, no value (the background lights surfaces, through gathers).
        if (!o_.irradiance) smp.escaped = smp.weight * (o_.background + sky(ray.direction));
        return smp;
      }
      const std::uint32_t t = h.triangle;
      const scene::Material& m = s_.material_of(t);
      if (h.back_face && !two_sided(t)) return smp;  // the unlit back of a one-sided face: black
      const Vec3 x = detail::inset(s_, t, h.point, caster_.epsilon());
      if (m.mirror) {
        if (depth >= o_.mirror_depth) return smp;
        // A mirror shows the surface behind it; its irradiance is that surface's own.
        if (!o_.irradiance) smp.weight = smp.weight * m.reflectance;
        ray = caster_.spawn(x, h.normal, detail::reflect(ray.direction, h.normal));
        continue;
      }
      const Vec3 n = h.back_face ? -1.0 * h.normal : h.normal;
      Point pt{x, n, n};
      if (!shading_.smooth.empty() && shading_.smooth[t]) {
        const Vec3 ns = scene::shading_normal(s_, shading_, t, 1 - h.u - h.v, h.u, h.v);
        pt.ns = h.back_face ? -1.0 * ns : ns;
        pt.smooth = true;
      }
      smp.surface = table_.surface(t, h.back_face);
      // Irradiance: the same estimate with reflectance 1 and no emission is E / pi.
      smp.rho = o_.irradiance ? Color{1, 1, 1} : s_.reflectance_at(t, h.u, h.v);
      smp.base = o_.emission && !o_.irradiance ? s_.emission_at(t, h.u, h.v) : scene::Color{};
      if (o_.direct) smp.base = smp.base + direct(pt, smp.rho, pixel, j, scratch, c);
      if (o_.indirect) {
        smp.gather = gather(pt, pixel, j, c);
        smp.count = o_.gather;
      }
      return smp;
    }
  }

  // What an eye ray that leaves the scene along d sees of the skies (with emission on).
  Color sky(Vec3 d) const {
    Color sum{};
    if (!o_.emission || skies_.empty()) return sum;
    const Vec3 w = (1 / scene::length(d)) * d;
    for (const scene::Light* l : skies_) sum = sum + scene::sky_radiance(*l, w);
    return sum;
  }

  // The sum of eye sample j's gather rays' radiance at pt (cosine-distributed about ns).
  Color gather(const Point& pt, std::uint64_t pixel, std::uint32_t j, Counters& c) const {
    const std::uint64_t k0 = qmc::hash_words(o_.seed, pixel * cap_ + j, detail::salt::kGather), k1 = qmc::mix64(k0 + 1);
    Color sum{};
    for (std::uint32_t g = 0; g < o_.gather; ++g) {
      const auto [u1, u2] = pairs_(g, k0, k1);
      const Vec3 d = detail::cosine_direction(pt.ns, u1, u2);
      // A direction below the geometric surface (a shading normal tilted away) is lost.
      if (!pt.smooth || scene::dot(pt.n, d) > 0) sum = sum + gather_ray(pt.x, pt.n, d, c);
    }
    return sum;
  }

  // The irradiance at point i (x, unit normal n): the mean over spp samples of pi times
  // direct()'s and gather()'s estimates with reflectance 1 (each estimates E / pi).
  PointIrradiance irradiance(std::uint64_t i, Vec3 x, Vec3 n, Scratch& scratch, Counters& c) const {
    const Point pt{x, n, n};
    rule_->begin_pixel(i, scratch.light);
    PointIrradiance out;
    for (std::uint32_t j = 0; j < o_.spp; ++j) {
      if (o_.direct) out.direct = out.direct + direct(pt, {1, 1, 1}, i, j, scratch, c);
      if (o_.indirect && o_.gather) out.indirect = out.indirect + (1.0 / o_.gather) * gather(pt, i, j, c);
    }
    out.direct = (pi / o_.spp) * out.direct;
    out.indirect = (pi / o_.spp) * out.indirect;
    return out;
  }

  const scene::Scene& s_;
  const scene::RayCaster& caster_;
  const RenderOptions& o_;
  SurfaceMap table_;  // the triangles' sides
  detail::Emitters emitters_;
  detail::ScrambledSobolPairs pairs_;
  // Eye sample j of pixel p is sample p cap + j of the image for its keys: a pixel's
  // samples never share keys with another's (and fixed OS keeps the keys it always had).
  std::uint64_t cap_;
  std::unique_ptr<detail::LightRule> rule_;
  std::vector<const scene::Light*> skies_;  // what escaping eye rays see
  std::vector<Color> surface_radiance_;
  bool textured_ = false;                // some diffuse reflectance is textured
  std::vector<Color> surface_incident_;  // textured: E / pi per surface
  std::vector<Color> vertex_incident_;   // and per vertex with smooth
  std::optional<ElementMesh> mesh_;
  std::optional<SurfaceMap> elements_;  // the element mesh's sides
  std::vector<Color> vertex_radiance_;
  std::vector<std::array<std::uint32_t, 3>> corners_;
  scene::ShadingNormals shading_;  // empty: flat shading
};

// The pinhole: right = normalize(cross(forward, up)), row 0 at the top; the eye ray of a
// position (x, y) in pixels of a w x h image.
class Pinhole {
 public:
  Pinhole(const scene::Camera& camera, std::uint32_t w, std::uint32_t h) : eye_(camera.eye), w_(w), h_(h) {
    forward_ = (1 / scene::length(camera.look_at - camera.eye)) * (camera.look_at - camera.eye);
    const Vec3 cr = scene::cross(forward_, camera.up);
    right_ = (1 / scene::length(cr)) * cr;
    up_ = scene::cross(right_, forward_);
    tan_half_ = std::tan(camera.fov_y * pi / 360.0);
    aspect_ = static_cast<double>(w) / static_cast<double>(h);
  }
  Vec3 eye() const { return eye_; }
  Vec3 direction(double x, double y) const {
    const double px = (2 * x / w_ - 1) * tan_half_ * aspect_;
    const double py = (1 - 2 * y / h_) * tan_half_;
    return forward_ + px * right_ + py * up_;
  }

 private:
  Vec3 eye_, forward_, right_, up_;
  double tan_half_, aspect_;
  std::uint32_t w_, h_;
};

// One render's image while it is sampled: per row its pixels' constant parts and groups,
// per pixel its samples' statistics, per thread its counters and scratch. The steps:
// first_pass(), adaptive_rounds(), resolve().
class Frame {
 public:
  Frame(const Renderer& r, const scene::Camera& camera, const RenderOptions& o)
      : r_(r), o_(o), pinhole_(camera, o.width, o.height), w_(o.width), h_(o.height), cap_(std::max(o.spp, o.max_spp)),
        threads_(std::max(1u, o.threads)), pixel_sampler_(o.pixel_samples, o.seed), rows_(h_), stats_(std::size_t{w_} * h_),
        counters_(threads_), scratch_(threads_) {}

  // Every pixel's first OS eye samples.
  void first_pass() {
    parallel_rows([&](unsigned id, std::uint32_t y) {
      Row& row = rows_[y];
      row.constant.assign(w_, {});
      row.begin.assign(w_ + 1, 0);
      for (std::uint32_t x = 0; x < w_; ++x) {
        row.begin[x] = static_cast<std::uint32_t>(row.groups.size());
        sample_pixel(row, x, y, 0, o_.spp, id);
      }
      row.begin[w_] = static_cast<std::uint32_t>(row.groups.size());
    });
  }

  // Adaptive rounds: every pixel above the target doubles its samples (up to cap). A
  // pixel's target is pixel_error x the larger of its mean luminance and the image's (the
  // first pass's, summed in pixel order: the same for any thread count). With a time
  // budget, when no pixel is above the target, the target halves (down to 1e-6, far below
  // any pixel's reachable error); a round starts only when it is expected, at the mean cost
  // per sample so far, to end within the budget (of seconds since start).
  void adaptive_rounds(std::chrono::steady_clock::time_point start) {
    target_ = o_.pixel_error;
    if (cap_ <= o_.spp) return;
    double image_mean = 0;
    for (const PixelStats& st : stats_) image_mean += st.mean();
    image_mean /= static_cast<double>(stats_.size());
    std::vector<std::uint8_t> mask(stats_.size());
    for (;;) {
      mark(mask, image_mean);
      std::uint64_t extend = 0, added = 0, done = 0, open = 0;
      for (std::size_t p = 0; p < stats_.size(); ++p) {
        done += stats_[p].n;
        if (stats_[p].n < cap_) ++open;
        if (mask[p]) {
          ++extend;
          added += std::min(stats_[p].n, cap_ - stats_[p].n);
        }
      }
      if (o_.seconds > 0) {
        if (!extend && open && target_ > 1e-6) {
          target_ /= 2;
          continue;
        }
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!extend || elapsed + elapsed * static_cast<double>(added) / static_cast<double>(done) > o_.seconds) break;
      } else if (!extend) {
        break;
      }
      ++rounds_;
      if (o_.progress) {
        o_.progress->rows = 0;
        o_.progress->pixels = static_cast<std::uint32_t>(std::min<std::uint64_t>(extend, 0xFFFFFFFFu));
        o_.progress->round = rounds_;
      }
      extend_rows(mask);
    }
  }

  // The image: per pixel constant + sum over groups of (weight x rho) x indirect, the
  // indirect being the mean of the group's gather rays and (with reuse) those of the same
  // surface in the 8 neighbouring pixels, over the pixel's samples; and its figures.
  RenderedImage resolve() {
    RenderedImage out;
    out.width = w_;
    out.height = h_;
    out.rgb.assign(std::size_t{w_} * h_ * 3, 0.0f);
    parallel_rows([&](unsigned, std::uint32_t y) {
      for (std::uint32_t x = 0; x < w_; ++x) {
        const Color sum = resolve_pixel(x, y);
        const std::size_t pixel = std::size_t{y} * w_ + x;
        const double inv = 1.0 / stats_[pixel].n;
        out.rgb[3 * pixel] = static_cast<float>(sum.r * inv);
        out.rgb[3 * pixel + 1] = static_cast<float>(sum.g * inv);
        out.rgb[3 * pixel + 2] = static_cast<float>(sum.b * inv);
      }
    });
    for (const Counters& c : counters_) {
      out.stats.eye_rays += c.eye;
      out.stats.shadow_rays += c.shadow;
      out.stats.gather_rays += c.gather;
    }
    double error_sq = 0, mean_sq = 0;
    for (const PixelStats& st : stats_) {
      out.stats.samples += st.n;
      out.stats.max_spp = std::max(out.stats.max_spp, st.n);
      const double se = st.n > 1 ? st.standard_error() : 0.0;
      error_sq += se * se;
      mean_sq += st.mean() * st.mean();
    }
    out.stats.estimated_error = mean_sq > 0 ? std::sqrt(error_sq / mean_sq) : 0;
    out.stats.rounds = rounds_;
    out.stats.pixel_error = cap_ > o_.spp ? target_ : 0;
    out.stats.pixels = std::uint64_t{w_} * h_;
    out.stats.light_choice = r_.rule().choice();
    return out;
  }

 private:
  // body(thread, row) over every row, the rows handed out in order.
  template <class Body>
  void parallel_rows(Body&& body) {
    std::atomic<std::uint32_t> next_row{0};
    detail::run_threads(threads_, [&](unsigned id) {
      for (std::uint32_t y; (y = next_row.fetch_add(1)) < h_;) {
        body(id, y);
        if (o_.progress) o_.progress->rows.fetch_add(1, std::memory_order_relaxed);
      }
    });
  }

  // Eye samples [j0, j1) of pixel (x, y) into row, whose last groups are the pixel's: its
  // constant part, its groups, and its samples' luminance statistics.
  void sample_pixel(Row& row, std::uint32_t x, std::uint32_t y, std::uint32_t j0, std::uint32_t j1, unsigned id) {
    const std::uint64_t pixel = std::uint64_t{y} * w_ + x;
    r_.rule().begin_pixel(pixel, scratch_[id].light);
    PixelStats& st = stats_[pixel];
    for (std::uint32_t j = j0; j < j1; ++j) {
      const auto [dx, dy] = pixel_sampler_(pixel, j);
      const Vec3 dir = pinhole_.direction(x + dx, y + dy);
      const Sample smp = r_.eye_sample(pinhole_.eye(), dir, pixel, j, scratch_[id], counters_[id]);
      Color value = smp.escaped;
      row.constant[x] = row.constant[x] + smp.escaped;
      if (smp.surface != kNone) {
        row.constant[x] = row.constant[x] + smp.weight * smp.base;
        value = value + smp.weight * smp.base;
        if (smp.count) value = value + (1.0 / smp.count) * (smp.weight * smp.rho * smp.gather);
        auto g = std::find_if(row.groups.begin() + row.begin[x], row.groups.end(),
                              [&](const Group& e) { return e.surface == smp.surface; });
        if (g == row.groups.end()) {
          row.groups.push_back({smp.surface, 0, {}, {}});
          g = row.groups.end() - 1;
        }
        g->count += smp.count;
        g->gather = g->gather + smp.gather;
        g->weight_rho = g->weight_rho + smp.weight * smp.rho;
      }
      const double v = luminance(value);
      st.sum += v;
      st.sum_sq += v * v;
    }
    st.n = j1;
  }

  // The pixels the next round extends: those above the target, and in the first round
  // also their 8 neighbours, so that an edge the first OS samples all missed (their spread
  // zero) is still looked for where the next pixel sees it.
  void mark(std::vector<std::uint8_t>& mask, double image_mean) const {
    const auto needs = [&](const PixelStats& st) {
      return st.n < cap_ && st.standard_error() > target_ * std::max(st.mean(), image_mean);
    };
    for (std::size_t p = 0; p < stats_.size(); ++p) mask[p] = needs(stats_[p]) ? 1 : 0;
    if (rounds_ != 0) return;
    const std::vector<std::uint8_t> own = mask;
    for (std::uint32_t y = 0; y < h_; ++y)
      for (std::uint32_t x = 0; x < w_; ++x) {
        if (own[std::size_t{y} * w_ + x] || stats_[std::size_t{y} * w_ + x].n >= cap_) continue;
        for (std::uint32_t ny = y ? y - 1 : 0; ny <= std::min(y + 1, h_ - 1) && !mask[std::size_t{y} * w_ + x]; ++ny)
          for (std::uint32_t nx = x ? x - 1 : 0; nx <= std::min(x + 1, w_ - 1); ++nx)
            if (own[std::size_t{ny} * w_ + nx]) {
              mask[std::size_t{y} * w_ + x] = 1;
              break;
            }
      }
  }

  // The marked pixels' samples doubled (up to cap), row by row: a row is rebuilt with
  // each pixel's groups followed by its new samples'.
  void extend_rows(const std::vector<std::uint8_t>& extend) {
    parallel_rows([&](unsigned id, std::uint32_t y) {
      const std::uint8_t* mask = &extend[std::size_t{y} * w_];
      if (std::none_of(mask, mask + w_, [](std::uint8_t m) { return m != 0; })) return;
      const Row& old = rows_[y];
      Row row;
      row.constant = old.constant;
      row.begin.assign(w_ + 1, 0);
      row.groups.reserve(old.groups.size());
      for (std::uint32_t x = 0; x < w_; ++x) {
        row.begin[x] = static_cast<std::uint32_t>(row.groups.size());
        row.groups.insert(row.groups.end(), old.groups.begin() + old.begin[x], old.groups.begin() + old.begin[x + 1]);
        const std::uint32_t n = stats_[std::size_t{y} * w_ + x].n;
        if (mask[x]) sample_pixel(row, x, y, n, n + std::min(n, cap_ - n), id);
      }
      row.begin[w_] = static_cast<std::uint32_t>(row.groups.size());
      rows_[y] = std::move(row);
    });
  }

  // Pixel (x, y)'s sum over its samples (see resolve()).
  Color resolve_pixel(std::uint32_t x, std::uint32_t y) const {
    const Row& row = rows_[y];
    Color sum = row.constant[x];
    for (std::uint32_t k = row.begin[x]; k < row.begin[x + 1]; ++k) {
      const Group& g = row.groups[k];
      Color gather = g.gather;
      std::uint64_t count = g.count;
      if (o_.neighbours && o_.indirect)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const long nx = static_cast<long>(x) + dx, ny = static_cast<long>(y) + dy;
            if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= static_cast<long>(w_) || ny >= static_cast<long>(h_)) continue;
            const Row& other = rows_[static_cast<std::size_t>(ny)];
            for (std::uint32_t q = other.begin[static_cast<std::size_t>(nx)]; q < other.begin[static_cast<std::size_t>(nx) + 1];
                 ++q)
              if (other.groups[q].surface == g.surface) {
                gather = gather + other.groups[q].gather;
                count += other.groups[q].count;
              }
          }
      const Color indirect = count ? (1.0 / static_cast<double>(count)) * gather : Color{};
      sum = sum + g.weight_rho * indirect;
    }
    return sum;
  }

  const Renderer& r_;
  const RenderOptions& o_;
  const Pinhole pinhole_;
  const std::uint32_t w_, h_, cap_;
  const unsigned threads_;
  detail::PixelSampler pixel_sampler_;  // eye sample j's position in its pixel
  std::vector<Row> rows_;
  std::vector<PixelStats> stats_;
  std::vector<Counters> counters_;
  std::vector<Scratch> scratch_;
  double target_ = 0;         // the adaptive target reached
  std::uint32_t rounds_ = 0;  // adaptive rounds done
};

// The options in effect for camera (its size where none is given). Throws
// std::invalid_argument naming the option that cannot be rendered.
RenderOptions checked(const RenderOptions& options, const scene::Camera& camera) {
  RenderOptions o = options;
  if (!o.width) o.width = camera.width;
  if (!o.height) o.height = camera.height;
  if (o.spp == 0) throw std::invalid_argument("spp (eye samples per pixel) must be at least 1");
  if (o.max_spp > (1u << 16)) throw std::invalid_argument("max_spp must be at most 65536");
  if (!(o.seconds >= 0) || !std::isfinite(o.seconds)) throw std::invalid_argument("seconds must be a finite number >= 0");
  if (o.max_spp > o.spp && !(o.pixel_error > 0 && std::isfinite(o.pixel_error)))
    throw std::invalid_argument("pixel_error must be a positive number");
  if (o.light_samples == 0) throw std::invalid_argument("light_samples must be at least 1");
  if (!o.width || !o.height || std::uint64_t{o.width} * o.height > (std::uint64_t{1} << 28))
    throw std::invalid_argument("image size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                                " must have 1 to 2^28 pixels");
  scene::validate_camera(camera, {"camera", 0});
  return o;
}

}  // namespace

RenderedImage render(const scene::Scene& s, const scene::RayCaster& caster, const Solution& solution, const scene::Camera& camera,
                     const RenderOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const RenderOptions o = checked(options, camera);
  const Renderer r(s, caster, solution, o);
  Frame frame(r, camera, o);
  frame.first_pass();
  frame.adaptive_rounds(t0);
  RenderedImage out = frame.resolve();
  out.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::vector<PointIrradiance> irradiance_at(const scene::Scene& s, const scene::RayCaster& caster, const Solution& solution,
                                           std::span<const IrradiancePoint> points, const RenderOptions& options) {
  RenderOptions o = options;
  if (o.spp == 0) throw std::invalid_argument("spp (samples per point) must be at least 1");
  if (o.light_samples == 0) throw std::invalid_argument("light_samples must be at least 1");
  o.max_spp = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double len = scene::length(points[i].n);
    if (!scene::is_finite(points[i].x) || !(len > 0) || !std::isfinite(len))
      throw std::invalid_argument("point " + std::to_string(i) + ": a finite position and a non-zero normal are needed");
  }
  const Renderer r(s, caster, solution, o);
  std::vector<PointIrradiance> out(points.size());
  const unsigned threads = std::max(1u, o.threads);
  std::atomic<std::size_t> next{0};
  detail::run_threads(threads, [&](unsigned) {
    Scratch scratch;
    Counters c;
    for (std::size_t i; (i = next.fetch_add(1)) < points.size();) {
      const Vec3 n = (1 / scene::length(points[i].n)) * points[i].n;
      out[i] = r.irradiance(i, points[i].x, n, scratch, c);
      if (o.progress) o.progress->pixels.fetch_add(1, std::memory_order_relaxed);
    }
  });
  return out;
}

std::optional<LightChoice> parse_light_choice(const std::string& name) {
  for (const LightChoice c :
       {LightChoice::Auto, LightChoice::Local, LightChoice::Stratified, LightChoice::All, LightChoice::Permutation})
    if (name == light_choice_name(c)) return c;
  return std::nullopt;
}

std::optional<PixelSamples> parse_pixel_samples(const std::string& name) {
  for (const PixelSamples p : {PixelSamples::OwenSobol, PixelSamples::Halton})
    if (name == pixel_samples_name(p)) return p;
  return std::nullopt;
}

const char* pixel_samples_name(PixelSamples p) {
  switch (p) {
    case PixelSamples::OwenSobol: return "owen-sobol";
    case PixelSamples::Halton: return "halton";
  }
  return "?";
}

const char* light_choice_name(LightChoice c) {
  switch (c) {
    case LightChoice::Auto: return "auto";
    case LightChoice::Local: return "local";
    case LightChoice::Stratified: return "stratified";
    case LightChoice::All: return "all";
    case LightChoice::Permutation: return "permutation";
  }
  return "?";
}

}  // namespace qmcrad::solver
