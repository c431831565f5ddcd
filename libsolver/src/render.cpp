#include "qmcrad/solver/render.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <thread>

#include "qmcrad/qmc/bits.hpp"
#include "qmcrad/qmc/radical_inverse.hpp"
#include "qmcrad/qmc/scramble.hpp"
#include "qmcrad/qmc/sequence.hpp"
#include "qmcrad/scene/normals.hpp"
#include "light_selection.hpp"
#include "parallel.hpp"
#include "sampling.hpp"

namespace qmcrad::solver {

using scene::Color;
using scene::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::uint32_t kNone = 0xFFFFFFFFu;

// One eye sample's first diffuse hit, kept for neighbour reuse.
struct Sample {
  std::uint32_t surface = kNone;
  Color weight{1, 1, 1};  // mirror attenuation on the way
  Color rho;
  Color base;             // emission + direct, before weight
  Color gather;           // sum of the gather rays' radiance
  std::uint32_t count = 0;
  Color escaped;          // weight x background when no diffuse hit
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

inline double luminance(const Color& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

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

// A thread's working space: the pixel's light permutation, a local light table.
struct Scratch {
  std::vector<std::uint32_t> perm;
  std::vector<double> cdf;
};

class Renderer {
 public:
  Renderer(const scene::Scene& s, const scene::RayCaster& c, const Solution& sol, const RenderOptions& o)
      : s_(s), caster_(c), o_(o), table_(s), selection_(s, o), cap_(std::max(o.spp, o.max_spp)) {
    if (o.crease_angle > 0) shading_ = scene::crease_normals(s, o.crease_angle);
    if (sol.triangle_count() != s.triangle_count()) throw std::invalid_argument("the solution is of another scene");
    if (sol.per_triangle() && !o.smooth) {
      surface_radiance_.assign(table_.size(), {});
      for (std::uint32_t t = 0; t < s.triangle_count(); ++t) {
        surface_radiance_[t] = sol.reflected[t];
        if (table_.has_back(t)) surface_radiance_[table_.back(t)] = sol.reflected_back[t];
      }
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
    if (o.smooth) {
      // The linear reconstruction of the reflected radiance (front sides): per vertex the
      // area-weighted mean of the elements sharing it (smooth_radiance, on L_A alone).
      SmoothRadiance sm = smooth_radiance(sol, s, false);
      vertex_radiance_ = std::move(sm.values);
      corners_ = std::move(sm.corners);
    }
  }

  // The reflected radiance at a hit: its triangle side's, or its element's (piecewise
  // constant, or linear across the element with smooth).
  Color reflected_at(const scene::Hit& h) const {
    if (!mesh_) return surface_radiance_[table_.surface(h.triangle, h.back_face)];
    Barycentric w{1 - h.u - h.v, h.u, h.v};
    const std::uint32_t e = mesh_->locate(h.triangle, w);
    if (h.back_face && elements_->has_back(e)) return surface_radiance_[elements_->back(e)];
    if (corners_.empty()) return surface_radiance_[e];
    // The hit's coordinates inside its element: the same descent locate made.
    for (unsigned l = 0; l < mesh_->elements()[e].level; ++l) descend(w);
    const auto& c = corners_[e];
    return w[0] * vertex_radiance_[c[0]] + w[1] * vertex_radiance_[c[1]] + w[2] * vertex_radiance_[c[2]];
  }

  const detail::LightSelection& selection() const { return selection_; }

  bool two_sided(std::uint32_t t) const { return !s_.two_sided.empty() && s_.two_sided[t]; }

  // The light that light k sends to x (surface normal n) reflected by rho, one sample.
  // By solid angle (Arvo 1995, "Stratified sampling of spherical triangles"): the
  // estimate rho/pi L0 cos(theta) Omega is bounded by 2 rho L0, where area sampling's
  // 1/r^2 is not (a shading point next to a light). Tiny or degenerate spherical
  // triangles (Omega < 1e-7: far lights) fall back to area sampling.
  // N samples of light k (eq. 6's N), from an Owen-scrambled Sobol (0,2)-net: stratified.
  Color light_sample(std::size_t k, const Point& p, const Color& rho, std::uint64_t key, Counters& c) const {
    Color sum{};
    const std::uint64_t k0 = qmc::mix64(key), k1 = qmc::mix64(key ^ 0x9e3779b97f4a7c15ULL);
    const LightView v = view(k, p);
    for (std::uint32_t i = 0; i < o_.light_samples; ++i) {
      const auto [u1, u2] = pairs_(i, k0, k1);
      sum = sum + light_point(v, p, rho, u1, u2, c);
    }
    return (1.0 / o_.light_samples) * sum;
  }

  // Light k as seen from p: whether p is on its lit side, and its spherical triangle (the
  // set-up its samples from p share).
  struct LightView {
    std::uint32_t l;
    bool lit;
    detail::SphericalTriangle sph;
  };
  LightView view(std::size_t k, const Point& p) const {
    LightView v{s_.lights[k], selection_.lit_from(s_.lights[k], p.x), {}};
    if (v.lit) v.sph = detail::spherical_triangle(p.x, s_.vertex(v.l, 0), s_.vertex(v.l, 1), s_.vertex(v.l, 2));
    return v;
  }

  Color light_point(const LightView& v, const Point& p, const Color& rho, double u1, double u2, Counters& c) const {
    if (!v.lit) return {};
    const Vec3 x = p.x, n = p.n;
    const std::uint32_t l = v.l;
    const Vec3 A = s_.vertex(l, 0), B = s_.vertex(l, 1), C = s_.vertex(l, 2);
    const Color emitted = rho * s_.material_of(l).emission;
    if (v.sph.valid) {
      const Vec3 dir = detail::spherical_triangle_sample(v.sph, u1, u2);
      const double omega = v.sph.omega;
      const double cos_x = p.cosine(dir);
      if (!(cos_x > 0) || !scene::is_finite(dir)) return {};
      const double tl = scene::dot(A - x, s_.normal[l]) / scene::dot(dir, s_.normal[l]);
      if (!(tl > 0) || !std::isfinite(tl)) return {};
      ++c.shadow;
      if (caster_.occluded(caster_.spawn_to(x, n, off_light(l, x + tl * dir, x)))) return {};
      return (cos_x * omega / kPi) * emitted;
    }
    // Area sampling: a uniform point y on the triangle, pdf 1/|A|.
    const Vec3 y = detail::uniform_triangle_point(A, B, C, u1, u2);
    const Vec3 d = y - x;
    const double r2 = scene::dot(d, d);
    if (!(r2 > 0)) return {};
    const Vec3 dn = (1 / std::sqrt(r2)) * d;
    const double cos_x = p.cosine(dn), cos_l = std::abs(scene::dot(s_.normal[l], dn));
    if (!(cos_x > 0)) return {};
    ++c.shadow;
    if (caster_.occluded(caster_.spawn_to(x, n, off_light(l, y, x)))) return {};
    return (cos_x * cos_l / r2 * s_.area[l] / kPi) * emitted;
  }

  // A shadow ray's end: epsilon off the light's surface towards x, along the light's
  // normal. (Stopping epsilon short along the ray instead leaves a grazing ray, from a
  // point near an edge to a perpendicular light, within float error of the light's own
  // plane, where Embree reports it occluded by the light itself.)
  Vec3 off_light(std::uint32_t l, Vec3 y, Vec3 x) const {
    const double side = scene::dot(s_.normal[l], x - y) >= 0 ? 1.0 : -1.0;
    return y + (side * caster_.epsilon()) * s_.normal[l];
  }

  // Direct light at x (eq. 6) for eye sample j of pixel. Local and Stratified: N light
  // samples, each one light and one point on it from point j N + i of the pixel's
  // Owen-scrambled Sobol (0,2)-sequence (the light from the first coordinate, rescaled
  // into the light's interval for the point), weighted by 1 / the light's probability.
  // All: every light, N points each. Permutation: the lights the rule picks, each by
  // light_sample (N points of a net of the sample's own), their sum weighted as the rule
  // says.
  Color direct(const Point& pt, const Color& rho, std::uint64_t pixel, std::uint32_t j, Scratch& scratch, Counters& c) const {
    if (s_.lights.empty()) return {};
    if (selection_.picks()) {
      const std::vector<double>* table = &selection_.power_table();
      if (selection_.choice() == LightChoice::Local) {
        selection_.local_table(pt.x, pt.ns, scratch.cdf);
        if (!(scratch.cdf.back() > 0)) return {};
        table = &scratch.cdf;
      }
      const std::uint64_t k0 = qmc::hash_words(o_.seed, pixel, 0x57a7), k1 = qmc::mix64(k0 ^ 0x9e3779b97f4a7c15ULL);
      Color sum{};
      for (std::uint32_t i = 0; i < o_.light_samples; ++i) {
        const auto [u1, u2] = pairs_(std::uint64_t{j} * o_.light_samples + i, k0, k1);
        const detail::LightSelection::Pick p = detail::LightSelection::pick(*table, u1);
        sum = sum + (1 / p.probability) * light_point(view(p.light, pt), pt, rho, p.u, u2, c);
      }
      return (1.0 / o_.light_samples) * sum;
    }
    if (selection_.choice() == LightChoice::All) {
      // Every light, each from its own Owen-scrambled (0,2)-sequence over the pixel's
      // samples (points j N .. j N + N - 1): stratified per light across the pixel.
      Color sum{};
      for (std::uint32_t k = 0; k < s_.lights.size(); ++k) {
        const LightView v = view(k, pt);
        if (!v.lit) continue;
        const std::uint64_t k0 = qmc::hash_words(o_.seed, pixel, 0xa11000000ULL + k), k1 = qmc::mix64(k0 ^ 0x9e3779b97f4a7c15ULL);
        Color light{};
        for (std::uint32_t i = 0; i < o_.light_samples; ++i) {
          const auto [u1, u2] = pairs_(std::uint64_t{j} * o_.light_samples + i, k0, k1);
          light = light + light_point(v, pt, rho, u1, u2, c);
        }
        sum = sum + light;
      }
      return (1.0 / o_.light_samples) * sum;
    }
    const std::uint64_t key = qmc::hash_words(o_.seed, pixel * cap_ + j, 0x11647);
    Color sum{};
    const double weight = selection_.choose(key, j, scratch.perm, [&](std::uint32_t k, std::uint64_t light_key) {
      sum = sum + light_sample(k, pt, rho, light_key, c);
    });
    return weight * sum;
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
        ray = caster_.spawn(detail::inset(s_, h.triangle, h.point, caster_.epsilon()), h.normal, detail::reflect(ray.direction, h.normal));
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
        if (!o_.irradiance) smp.escaped = smp.weight * o_.background;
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
      smp.rho = o_.irradiance ? Color{1, 1, 1} : m.reflectance;
      smp.base = o_.emission && !o_.irradiance ? m.emission : scene::Color{};
      if (o_.direct) smp.base = smp.base + direct(pt, smp.rho, pixel, j, scratch, c);
      if (o_.indirect) {
        const std::uint64_t k0 = qmc::hash_words(o_.seed, pixel * cap_ + j, 0x6a7e), k1 = qmc::mix64(k0 + 1);
        for (std::uint32_t g = 0; g < o_.gather; ++g) {
          const auto [u1, u2] = pairs_(g, k0, k1);
          const Vec3 d = detail::cosine_direction(pt.ns, u1, u2);
          // A direction below the geometric surface (a shading normal tilted away) is lost.
          if (!pt.smooth || scene::dot(n, d) > 0) smp.gather = smp.gather + gather_ray(x, n, d, c);
        }
        smp.count = o_.gather;
      }
      return smp;
    }
  }

  const scene::Scene& s_;
  const scene::RayCaster& caster_;
  const RenderOptions& o_;
  SurfaceMap table_;  // the triangles' sides
  detail::LightSelection selection_;
  detail::ScrambledSobolPairs pairs_;
  // Eye sample j of pixel p is sample p cap + j of the image for its keys: a pixel's
  // samples never share keys with another's (and fixed OS keeps the keys it always had).
  std::uint64_t cap_;
  std::vector<Color> surface_radiance_;
  std::optional<ElementMesh> mesh_;
  std::optional<SurfaceMap> elements_;  // the element mesh's sides
  std::vector<Color> vertex_radiance_;
  std::vector<std::array<std::uint32_t, 3>> corners_;
  scene::ShadingNormals shading_;  // empty: flat shading
};

}  // namespace

RenderedImage render(const scene::Scene& s, const scene::RayCaster& caster, const Solution& solution,
                     const scene::Camera& camera, const RenderOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  RenderOptions o = options;
  if (!o.width) o.width = camera.width;
  if (!o.height) o.height = camera.height;
  if (o.spp == 0) throw std::invalid_argument("--spp must be at least 1");
  if (o.max_spp > (1u << 16)) throw std::invalid_argument("--max-spp must be at most 65536");
  if (!(o.seconds >= 0) || !std::isfinite(o.seconds)) throw std::invalid_argument("--seconds must be a finite number >= 0");
  if (o.max_spp > o.spp && !(o.pixel_error > 0 && std::isfinite(o.pixel_error)))
    throw std::invalid_argument("--pixel-error must be a positive number");
  if (o.light_samples == 0) throw std::invalid_argument("--light-samples must be at least 1");
  if (!o.width || !o.height || std::uint64_t{o.width} * o.height > (std::uint64_t{1} << 28))
    throw std::invalid_argument("image size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                                " must have 1 to 2^28 pixels");
  scene::validate_camera(camera, {"camera", 0});
  const Renderer r(s, caster, solution, o);

  // The pinhole: right = normalize(cross(forward, up)), row 0 at the top.
  const Vec3 forward = (1 / scene::length(camera.look_at - camera.eye)) * (camera.look_at - camera.eye);
  const Vec3 cr = scene::cross(forward, camera.up);
  const Vec3 right = (1 / scene::length(cr)) * cr;
  const Vec3 up = scene::cross(right, forward);
  const double tan_half = std::tan(camera.fov_y * kPi / 360.0);
  const double aspect = static_cast<double>(o.width) / static_cast<double>(o.height);
  const std::uint32_t w = o.width, h = o.height;
  const std::uint32_t cap = std::max(o.spp, o.max_spp);
  std::vector<std::array<double, 2>> offsets(cap);
  for (std::uint32_t j = 0; j < cap; ++j) offsets[j] = detail::halton_pixel_offset(j);
  std::vector<Row> rows(h);
  std::vector<PixelStats> stats(std::size_t{w} * h);
  const unsigned threads = std::max(1u, o.threads);
  std::vector<Counters> counters(threads);
  std::vector<Scratch> scratch(threads);
  auto parallel_rows = [&](auto&& body) {
    std::atomic<std::uint32_t> next_row{0};
    detail::run_threads(threads, [&](unsigned id) {
      for (std::uint32_t y; (y = next_row.fetch_add(1)) < h;) {
        body(id, y);
        if (o.progress) o.progress->rows.fetch_add(1, std::memory_order_relaxed);
      }
    });
  };

  // Eye samples [j0, j1) of pixel (x, y) into row, whose last groups are the pixel's: its
  // constant part, its groups, and its samples' luminance statistics.
  const bool uses_permutation = r.selection().uses_permutation();
  auto sample_pixel = [&](Row& row, std::uint32_t x, std::uint32_t y, std::uint32_t j0, std::uint32_t j1, unsigned id) {
    const std::uint64_t pixel = std::uint64_t{y} * w + x;
    // A permutation of the lights per pixel (Fisher-Yates, keyed by the pixel), built only
    // where direct() uses it: O(LS) per pixel is too much when every triangle emits.
    if (uses_permutation) r.selection().permutation(pixel, scratch[id].perm);
    PixelStats& st = stats[pixel];
    for (std::uint32_t j = j0; j < j1; ++j) {
      const double px = (2 * (x + offsets[j][0]) / w - 1) * tan_half * aspect;
      const double py = (1 - 2 * (y + offsets[j][1]) / h) * tan_half;
      const Sample smp = r.eye_sample(camera.eye, forward + px * right + py * up, pixel, j, scratch[id], counters[id]);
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
  };

  // The first pass: every pixel's first OS eye samples.
  parallel_rows([&](unsigned id, std::uint32_t y) {
    Row& row = rows[y];
    row.constant.assign(w, {});
    row.begin.assign(w + 1, 0);
    for (std::uint32_t x = 0; x < w; ++x) {
      row.begin[x] = static_cast<std::uint32_t>(row.groups.size());
      sample_pixel(row, x, y, 0, o.spp, id);
    }
    row.begin[w] = static_cast<std::uint32_t>(row.groups.size());
  });

  // Adaptive rounds: every pixel above the target doubles its samples (up to cap). A
  // pixel's target is pixel_error x the larger of its mean luminance and the image's
  // (the first pass's, summed in pixel order: the same for any thread count).
  RenderedImage out;
  double target = o.pixel_error;
  if (cap > o.spp) {
    double image_mean = 0;
    for (const PixelStats& st : stats) image_mean += st.mean();
    image_mean /= static_cast<double>(stats.size());
    const auto needs = [&](const PixelStats& st) {
      return st.n < cap && st.standard_error() > target * std::max(st.mean(), image_mean);
    };
    const auto sampling_start = t0;
    std::vector<std::uint8_t> extend_mask(stats.size());
    for (;;) {
      // The pixels this round extends: those above the target, and in the first round
      // also their 8 neighbours, so that an edge the first OS samples all missed (their
      // spread zero) is still looked for where the next pixel sees it.
      std::uint64_t extend = 0, added = 0, done = 0, open = 0;
      for (std::size_t p = 0; p < stats.size(); ++p) extend_mask[p] = needs(stats[p]) ? 1 : 0;
      if (out.stats.rounds == 0) {
        std::vector<std::uint8_t> own = extend_mask;
        for (std::uint32_t y = 0; y < h; ++y)
          for (std::uint32_t x = 0; x < w; ++x) {
            if (own[std::size_t{y} * w + x] || stats[std::size_t{y} * w + x].n >= cap) continue;
            for (std::uint32_t ny = y ? y - 1 : 0; ny <= std::min(y + 1, h - 1) && !extend_mask[std::size_t{y} * w + x]; ++ny)
              for (std::uint32_t nx = x ? x - 1 : 0; nx <= std::min(x + 1, w - 1); ++nx)
                if (own[std::size_t{ny} * w + nx]) {
                  extend_mask[std::size_t{y} * w + x] = 1;
                  break;
                }
          }
      }
      for (std::size_t p = 0; p < stats.size(); ++p) {
        done += stats[p].n;
        if (stats[p].n < cap) ++open;
        if (extend_mask[p]) {
          ++extend;
          added += std::min(stats[p].n, cap - stats[p].n);
        }
      }
      if (o.seconds > 0) {
        // A time budget: when no pixel is above the target, the target halves (down to
        // 1e-6, far below any pixel's reachable error); a round starts only when it is
        // expected, at the mean cost per sample so far, to end within the budget.
        if (!extend && open && target > 1e-6) {
          target /= 2;
          continue;
        }
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - sampling_start).count();
        if (!extend || elapsed + elapsed * static_cast<double>(added) / static_cast<double>(done) > o.seconds) break;
      } else if (!extend) {
        break;
      }
      ++out.stats.rounds;
      if (o.progress) {
        o.progress->rows = 0;
        o.progress->pixels = static_cast<std::uint32_t>(std::min<std::uint64_t>(extend, 0xFFFFFFFFu));
        o.progress->round = out.stats.rounds;
      }
      parallel_rows([&](unsigned id, std::uint32_t y) {
        const std::uint8_t* mask = &extend_mask[std::size_t{y} * w];
        if (std::none_of(mask, mask + w, [](std::uint8_t m) { return m != 0; })) return;
        const Row& old = rows[y];
        Row row;
        row.constant = old.constant;
        row.begin.assign(w + 1, 0);
        row.groups.reserve(old.groups.size());
        for (std::uint32_t x = 0; x < w; ++x) {
          row.begin[x] = static_cast<std::uint32_t>(row.groups.size());
          row.groups.insert(row.groups.end(), old.groups.begin() + old.begin[x], old.groups.begin() + old.begin[x + 1]);
          const std::uint32_t n = stats[std::size_t{y} * w + x].n;
          if (mask[x]) sample_pixel(row, x, y, n, n + std::min(n, cap - n), id);
        }
        row.begin[w] = static_cast<std::uint32_t>(row.groups.size());
        rows[y] = std::move(row);
      });
    }
  }

  // Resolve: constant + sum over groups of (weight x rho) x indirect, the indirect being
  // the mean of the group's gather rays and (with reuse) those of the same surface in the
  // 8 neighbouring pixels, over the pixel's samples.
  out.width = w;
  out.height = h;
  out.rgb.assign(std::size_t{w} * h * 3, 0.0f);
  parallel_rows([&](unsigned, std::uint32_t y) {
    const Row& row = rows[y];
    for (std::uint32_t x = 0; x < w; ++x) {
      Color sum = row.constant[x];
      for (std::uint32_t k = row.begin[x]; k < row.begin[x + 1]; ++k) {
        const Group& g = row.groups[k];
        Color gather = g.gather;
        std::uint64_t count = g.count;
        if (o.neighbours && o.indirect)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const long nx = static_cast<long>(x) + dx, ny = static_cast<long>(y) + dy;
              if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= static_cast<long>(w) || ny >= static_cast<long>(h)) continue;
              const Row& other = rows[static_cast<std::size_t>(ny)];
              for (std::uint32_t q = other.begin[static_cast<std::size_t>(nx)]; q < other.begin[static_cast<std::size_t>(nx) + 1]; ++q)
                if (other.groups[q].surface == g.surface) {
                  gather = gather + other.groups[q].gather;
                  count += other.groups[q].count;
                }
            }
        const Color indirect = count ? (1.0 / static_cast<double>(count)) * gather : Color{};
        sum = sum + g.weight_rho * indirect;
      }
      const std::size_t pixel = std::size_t{y} * w + x;
      const double inv = 1.0 / stats[pixel].n;
      out.rgb[3 * pixel] = static_cast<float>(sum.r * inv);
      out.rgb[3 * pixel + 1] = static_cast<float>(sum.g * inv);
      out.rgb[3 * pixel + 2] = static_cast<float>(sum.b * inv);
    }
  });
  for (const Counters& c : counters) {
    out.stats.eye_rays += c.eye;
    out.stats.shadow_rays += c.shadow;
    out.stats.gather_rays += c.gather;
  }
  double error_sq = 0, mean_sq = 0;
  for (const PixelStats& st : stats) {
    out.stats.samples += st.n;
    out.stats.max_spp = std::max(out.stats.max_spp, st.n);
    const double se = st.n > 1 ? st.standard_error() : 0.0;
    error_sq += se * se;
    mean_sq += st.mean() * st.mean();
  }
  out.stats.estimated_error = mean_sq > 0 ? std::sqrt(error_sq / mean_sq) : 0;
  out.stats.pixel_error = cap > o.spp ? target : 0;
  out.stats.pixels = std::uint64_t{w} * h;
  out.stats.light_choice = r.selection().choice();
  out.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::optional<LightChoice> parse_light_choice(const std::string& name) {
  for (const LightChoice c : {LightChoice::Auto, LightChoice::Local, LightChoice::Stratified, LightChoice::All, LightChoice::Permutation})
    if (name == light_choice_name(c)) return c;
  return std::nullopt;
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
