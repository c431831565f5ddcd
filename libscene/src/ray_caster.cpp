#include "qmcrad/scene/ray_caster.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <embree3/rtcore.h>

#include "text.hpp"

namespace qmcrad::scene {

// What the cut-out filter reads (pass_clear, below).
struct CutOuts {
  const Scene* scene;
  std::vector<std::uint8_t> masked;  // per triangle
};

struct RayCaster::Embree {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::unique_ptr<CutOuts> cut_outs;  // what the filter reads; none without cut-outs
  std::mutex error_mutex;
  std::string error;  // the first error Embree reported
  ~Embree() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {

void on_embree_error(void* user, RTCError, const char* message) {
  auto* e = static_cast<RayCaster::Embree*>(user);
  std::lock_guard lock(e->error_mutex);
  if (e->error.empty()) e->error = message ? message : "unknown Embree error";
}

void validate(const Ray& r) {
  // One test for the six coordinates: a finite sum means each is finite (an infinity or a
  // NaN makes it infinite or NaN); only a sum that overflows tests them one by one.
  const double sum = r.origin.x + r.origin.y + r.origin.z + r.direction.x + r.direction.y + r.direction.z;
  const bool finite = std::isfinite(sum) || (is_finite(r.origin) && is_finite(r.direction));
  if (!finite || !(dot(r.direction, r.direction) > 0) || !(r.tmin >= 0) || !(r.tmin <= r.tmax) || std::isnan(r.tmax))
    throw detail::invalid({"ray", 0}, "invalid ray: origin (" + std::to_string(r.origin.x) + ", " + std::to_string(r.origin.y) +
                                          ", " + std::to_string(r.origin.z) + "), direction (" + std::to_string(r.direction.x) +
                                          ", " + std::to_string(r.direction.y) + ", " + std::to_string(r.direction.z) +
                                          "), t in [" + std::to_string(r.tmin) + ", " + std::to_string(r.tmax) +
                                          "]: needs finite values, a non-zero direction and 0 <= tmin <= tmax");
}

float f(double v) { return static_cast<float>(v); }

// The Embree ray for r, its origin relative to the BVH's centre.
void to_embree(const Ray& r, Vec3 centre, RTCRay& e) {
  const Vec3 o = r.origin - centre;
  e.org_x = f(o.x);
  e.org_y = f(o.y);
  e.org_z = f(o.z);
  e.dir_x = f(r.direction.x);
  e.dir_y = f(r.direction.y);
  e.dir_z = f(r.direction.z);
  e.tnear = f(r.tmin);
  e.tfar = std::isinf(r.tmax) ? std::numeric_limits<float>::infinity() : f(r.tmax);
  e.mask = 0xFFFFFFFFu;
  e.time = 0;
  e.flags = 0;
}

// An intersect context that rejects one triangle: to look past a hit (below).
struct SkipContext {
  RTCIntersectContext context;  // first: Embree passes a pointer to it
  unsigned skip;
};

void skip_one(const RTCFilterFunctionNArguments* args) {
  const auto* c = reinterpret_cast<const SkipContext*>(args->context);
  for (unsigned k = 0; k < args->N; ++k)
    if (args->valid[k] != 0 && RTCHitN_primID(args->hit, args->N, k) == c->skip) args->valid[k] = 0;
}

// Cut-outs (Scene::clear_at): a hit where the triangle's mask is clear is rejected, so the
// ray goes on to what lies behind, for intersect and occluded alike. Installed only when
// the scene has a cut-out; a triangle of another material costs one table look-up.
void pass_clear(const RTCFilterFunctionNArguments* args) {
  const auto* c = static_cast<const CutOuts*>(args->geometryUserPtr);
  for (unsigned k = 0; k < args->N; ++k) {
    if (args->valid[k] == 0) continue;
    const unsigned t = RTCHitN_primID(args->hit, args->N, k);
    if (!c->masked[t]) continue;
    // Embree's (u, v) are the weights of vertices 1 and 2, as Hit's are.
    const double u = std::clamp(static_cast<double>(RTCHitN_u(args->hit, args->N, k)), 0.0, 1.0);
    const double v = std::clamp(static_cast<double>(RTCHitN_v(args->hit, args->N, k)), 0.0, 1.0);
    if (c->scene->clear_at(t, u, v)) args->valid[k] = 0;
  }
}

// Distance from p (on the triangle's plane) to the nearest edge of triangle t.
double edge_distance(const Scene& s, std::uint32_t t, Vec3 p) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const Vec3 a = s.vertex(t, k), b = s.vertex(t, (k + 1) % 3);
    const Vec3 e = b - a;
    const double l2 = dot(e, e);
    const double u = l2 > 0 ? std::clamp(dot(p - a, e) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, length(p - (a + u * e)));
  }
  return best;
}

}  // namespace

RayCaster::RayCaster(const Scene& scene, const RayCasterOptions& options) : scene_(scene), embree_(std::make_unique<Embree>()) {
  const auto t0 = std::chrono::steady_clock::now();
  centre_ = scene.bounds().centre();
  epsilon_ = 1e-6 * std::max(scene.bounds().diagonal(), 1e-300);
  std::string config = options.threads ? "threads=" + std::to_string(options.threads) : "";
  if (!options.isa.empty()) {
    if (options.isa != "sse4.2" && options.isa != "avx" && options.isa != "avx2" && options.isa != "avx512")
      throw detail::invalid({scene.source(), 0},
                            "unknown Embree instruction set '" + options.isa + "' (known: sse4.2, avx, avx2, avx512)");
    config += (config.empty() ? "" : ",") + std::string("max_isa=") + options.isa;
  }
  embree_->device = rtcNewDevice(config.c_str());
  if (!embree_->device) throw detail::invalid({scene.source(), 0}, "Embree: cannot create a device");
  rtcSetDeviceErrorFunction(embree_->device, on_embree_error, embree_.get());

  RTCGeometry geometry = rtcNewGeometry(embree_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                        scene.vertices().size()));
  auto* idx = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                  3 * sizeof(std::uint32_t), scene.triangle_count()));
  if (!v || !idx) {
    rtcReleaseGeometry(geometry);
    throw detail::invalid({scene.source(), 0}, "Embree: cannot allocate geometry buffers: " + embree_->error);
  }
  for (std::size_t k = 0; k < scene.vertices().size(); ++k) {
    const Vec3 p = scene.vertices()[k] - centre_;
    v[3 * k] = f(p.x);
    v[3 * k + 1] = f(p.y);
    v[3 * k + 2] = f(p.z);
  }
  for (std::size_t t = 0; t < scene.triangle_count(); ++t)
    for (std::size_t c = 0; c < 3; ++c) idx[3 * t + c] = scene.triangles()[t][c];
  if (scene.has_cut_outs()) {
    embree_->cut_outs = std::make_unique<CutOuts>();
    CutOuts& c = *embree_->cut_outs;
    c.scene = &scene;
    c.masked.resize(scene.triangle_count());
    for (std::size_t t = 0; t < scene.triangle_count(); ++t) c.masked[t] = scene.material_of(t).mask ? 1 : 0;
    rtcSetGeometryUserData(geometry, &c);
    rtcSetGeometryIntersectFilterFunction(geometry, pass_clear);
    rtcSetGeometryOccludedFilterFunction(geometry, pass_clear);
  }
  rtcCommitGeometry(geometry);
  embree_->scene = rtcNewScene(embree_->device);
  rtcSetSceneFlags(embree_->scene, static_cast<RTCSceneFlags>(RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION));
  rtcSetSceneBuildQuality(embree_->scene, RTC_BUILD_QUALITY_HIGH);
  rtcAttachGeometry(embree_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(embree_->scene);
  if (!embree_->error.empty()) throw detail::invalid({scene.source(), 0}, "Embree: " + embree_->error);
  build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

RayCaster::~RayCaster() = default;

void* RayCaster::embree_scene() const { return embree_->scene; }

Hit RayCaster::intersect(const Ray& ray) const {
  validate(ray);
  return settle(ray, closest(ray, kNoHit));
}

Hit RayCaster::closest(const Ray& ray, std::uint32_t skip) const {
  SkipContext sc{};
  rtcInitIntersectContext(&sc.context);
  if (skip != kNoHit) {
    sc.context.filter = skip_one;
    sc.skip = skip;
  }
  RTCRayHit rh{};
  to_embree(ray, centre_, rh.ray);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(embree_->scene, &sc.context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return Hit{};
  Hit hit;
  make_hit(ray, rh.hit.primID, rh.ray.tfar, rh.hit.u, rh.hit.v, hit);
  return hit;
}

void RayCaster::make_hit(const Ray& ray, std::uint32_t triangle, float t, float u, float v, Hit& hit) const {
  hit.triangle = triangle;
  hit.t = static_cast<double>(t);
  hit.normal = scene_.normal()[hit.triangle];
  // The point from the hit's barycentric coordinates, clamped into the triangle, in
  // double: origin + t direction with Embree's float t can land 1e-7 outside the
  // triangle, beyond a neighbouring wall's plane, where the next ray would start outside
  // the room. Then it is put back on the plane exactly.
  double bu = std::clamp(static_cast<double>(u), 0.0, 1.0), bv = std::clamp(static_cast<double>(v), 0.0, 1.0);
  if (bu + bv > 1) {
    const double sum = bu + bv;
    bu /= sum;
    bv /= sum;
  }
  const Vec3 a = scene_.vertex(hit.triangle, 0);
  const Vec3 p = a + bu * (scene_.vertex(hit.triangle, 1) - a) + bv * (scene_.vertex(hit.triangle, 2) - a);
  hit.point = p - dot(p - a, hit.normal) * hit.normal;
  hit.u = bu;
  hit.v = bv;
  hit.back_face = dot(ray.direction, hit.normal) > 0;
}

Hit RayCaster::settle(const Ray& ray, const Hit& hit) const {
  if (!hit.hit() || !hit.back_face || (scene_.two_sided().size() > hit.triangle && scene_.two_sided()[hit.triangle])) return hit;
  // A ray that passes exactly through a box's convex edge touches both faces there at the
  // same distance, and Embree may return the one that turns its back to the ray (then a
  // particle would be absorbed on it: docs/NUMERICS.md). In a scene with consistent
  // normals a one-sided face is only ever reached from behind that way, so a back-face hit
  // within a few offsets of the face's edge is looked past: the answer is the next hit
  // (the face the ray sees at the same distance, or what lies beyond the edge when the
  // ray only grazes it).
  if (edge_distance(scene_, hit.triangle, hit.point) <= 8 * epsilon_) return closest(ray, hit.triangle);
  // A sheet drawn as two one-sided faces back to back (a wall's two finishes) puts both at
  // the same distance everywhere, and Embree returns either: the one facing the ray, found
  // within a few offsets beyond, is the hit. A face with flipped normals is still hit from
  // behind, and counted.
  const Hit next = closest(ray, hit.triangle);
  if (next.hit() && !next.back_face && std::abs(next.t - hit.t) * length(ray.direction) <= 8 * epsilon_) return next;
  return hit;
}

bool RayCaster::occluded(const Ray& ray) const {
  validate(ray);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r{};
  to_embree(ray, centre_, r);
  rtcOccluded1(embree_->scene, &context, &r);
  return r.tfar == -std::numeric_limits<float>::infinity();
}

void RayCaster::intersect(std::span<const Ray> rays, std::span<Hit> hits) const {
  if (hits.size() < rays.size()) throw detail::invalid({"ray", 0}, "fewer hit slots than rays");
  // The same hits as intersect(ray) one by one, cast in chunks: the casts of a chunk do
  // not wait on each other (the processor overlaps one's traversal with the next's), and
  // the scene data of a chunk's hits is fetched before it is used (a large scene's
  // triangles are out of cache: Embree reads its own copies of them).
  constexpr std::size_t kChunk = 64;
  std::array<RTCRayHit, kChunk> rh;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  for (std::size_t at = 0; at < rays.size(); at += kChunk) {
    const std::size_t n = std::min(kChunk, rays.size() - at);
    for (std::size_t k = 0; k < n; ++k) {
      validate(rays[at + k]);
      to_embree(rays[at + k], centre_, rh[k].ray);
      rh[k].hit.geomID = RTC_INVALID_GEOMETRY_ID;
    }
    for (std::size_t k = 0; k < n; ++k) {
      rtcIntersect1(embree_->scene, &context, &rh[k]);
      if (rh[k].hit.geomID != RTC_INVALID_GEOMETRY_ID) {
        const std::uint32_t t = rh[k].hit.primID;
        __builtin_prefetch(&scene_.triangles()[t]);
        __builtin_prefetch(&scene_.normal()[t]);
      }
    }
    for (std::size_t k = 0; k < n; ++k)
      if (rh[k].hit.geomID != RTC_INVALID_GEOMETRY_ID)
        for (const std::uint32_t v : scene_.triangles()[rh[k].hit.primID]) __builtin_prefetch(&scene_.vertices()[v]);
    for (std::size_t k = 0; k < n; ++k) {
      Hit& hit = hits[at + k];
      if (rh[k].hit.geomID == RTC_INVALID_GEOMETRY_ID) {
        hit = Hit{};
        continue;
      }
      make_hit(rays[at + k], rh[k].hit.primID, rh[k].ray.tfar, rh[k].hit.u, rh[k].hit.v, hit);
      if (hit.back_face) hit = settle(rays[at + k], hit);
    }
  }
}

void RayCaster::occluded(std::span<const Ray> rays, std::span<std::uint8_t> blocked) const {
  if (blocked.size() < rays.size()) throw detail::invalid({"ray", 0}, "fewer result slots than rays");
  for (std::size_t k = 0; k < rays.size(); ++k) blocked[k] = occluded(rays[k]) ? 1 : 0;
}

Ray RayCaster::spawn_to(Vec3 point, Vec3 n, Vec3 target) const {
  Ray r = spawn(point, n, target - point);
  const double len = length(target - r.origin);
  r.direction = target - r.origin;
  r.tmax = len > 2 * epsilon_ ? 1.0 - epsilon_ / len : 0.0;
  return r;
}

}  // namespace qmcrad::scene
