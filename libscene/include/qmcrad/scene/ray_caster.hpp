#pragma once
// Ray casting on a Scene with Embree 3: closest hit and occlusion, single rays and
// batches. The BVH holds float coordinates relative to the scene's centre, and rays are
// translated likewise, so a scene far from the origin (10^5 m) is cast as precisely as one
// at it. Hit points are recomputed in double and projected onto the triangle's plane.
//
// Self-intersection: a ray that leaves a surface starts epsilon() = 1e-6 x the scene's
// bounding-box diagonal off the surface, on the side it leaves towards (spawn()). That is
// about 30 float ulps of the largest centred coordinate, above Embree's float error, and
// below the size of any feature a radiosity mesh resolves. Rays are validated before
// Embree sees them (its Debian build aborts on a NaN ray): a bad ray throws SceneError.

#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>

#include "qmcrad/scene/scene.hpp"

namespace qmcrad::scene {

struct Ray {
  Vec3 origin;
  Vec3 direction;  ///< need not be unit; t is in units of its length
  double tmin = 0;
  double tmax = std::numeric_limits<double>::infinity();
};

inline constexpr std::uint32_t kNoHit = std::numeric_limits<std::uint32_t>::max();

struct Hit {
  std::uint32_t triangle = kNoHit;
  double t = std::numeric_limits<double>::infinity();  ///< point = origin + t direction
  Vec3 point;                                          ///< on the triangle's plane
  Vec3 normal;                                         ///< the triangle's unit normal (its counter-clockwise side)
  bool back_face = false;                              ///< the ray arrived from the side opposite the normal
  /// The point's barycentric weights of the triangle's vertices 1 and 2 (clamped into the
  /// triangle; vertex 0's is 1 - u - v): where the hit lies on the triangle, for the
  /// element that holds it.
  double u = 0, v = 0;
  bool hit() const { return triangle != kNoHit; }
};

struct RayCasterOptions {
  unsigned threads = 0;  ///< Embree's build threads; 0: all cores
  /// The widest instruction set Embree may use ("sse4.2", "avx", "avx2", "avx512"; empty:
  /// the best the CPU has). Embree's kernels for different sets round the hits'
  /// coordinates differently in the last float bits, and long walks amplify that, so a
  /// result is bitwise the same on two machines only at the same set: pin "sse4.2" (every
  /// x86-64 machine of the last decade has it) to compare bytes across machines. Another
  /// name throws SceneError.
  std::string isa;
};

class RayCaster {
 public:
  /// Builds the BVH (robust mode, high quality). The scene must outlive the caster. Throws
  /// SceneError when Embree fails.
  explicit RayCaster(const Scene& scene, const RayCasterOptions& options = {});
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  Hit intersect(const Ray& ray) const;
  bool occluded(const Ray& ray) const;
  /// The hits of many rays, each what intersect(ray) gives, faster: the casts of a batch
  /// overlap, and their hits' scene data is fetched ahead. A bad ray throws SceneError.
  void intersect(std::span<const Ray> rays, std::span<Hit> hits) const;
  void occluded(std::span<const Ray> rays, std::span<std::uint8_t> blocked) const;

  double epsilon() const { return epsilon_; }
  /// A ray leaving point (on a surface of unit normal n) in direction d, its origin moved
  /// epsilon() off the surface on d's side.
  Ray spawn(Vec3 point, Vec3 n, Vec3 d, double tmax = std::numeric_limits<double>::infinity()) const {
    const double side = dot(d, n) >= 0 ? 1.0 : -1.0;
    return {point + (side * epsilon_) * n, d, 0, tmax};
  }
  /// A ray from point to target (for shadow rays): it stops epsilon() short of target.
  Ray spawn_to(Vec3 point, Vec3 n, Vec3 target) const;

  double build_seconds() const { return build_seconds_; }
  /// Embree's scene (an RTCScene), for a benchmark that casts plain Embree rays against the
  /// same BVH (bench/ceiling.hpp); its coordinates are relative to centre().
  void* embree_scene() const;
  Vec3 centre() const { return centre_; }
  const Scene& scene() const { return scene_; }

  struct Embree;  ///< Embree's device and scene (implementation detail)

 private:
  /// The closest hit, skipping triangle skip (kNoHit: none).
  Hit closest(const Ray& ray, std::uint32_t skip) const;
  /// The hit of ray on triangle at Embree's distance t and barycentric (u, v), in double,
  /// written into hit in place: a returned one's copy into the batch's slot read it back
  /// in 16-byte loads of the 8-byte stores that had just made it, which cannot be
  /// forwarded and stall (the profile's share of the two fell from 8.7% to 7.3%).
  void make_hit(const Ray& ray, std::uint32_t triangle, float t, float u, float v, Hit& hit) const;
  /// The hit to take for ray when Embree returned hit: itself, or for the back of a
  /// one-sided face the face beyond it (at its edge, or behind it in its plane).
  Hit settle(const Ray& ray, const Hit& hit) const;
  const Scene& scene_;
  std::unique_ptr<Embree> embree_;
  Vec3 centre_;
  double epsilon_ = 0;
  double build_seconds_ = 0;
};

}  // namespace qmcrad::scene
