#pragma once
// The samplers of the particle and gather passes, by name (internal): frames and cosine
// directions, points on triangles, directions in a triangle's solid angle, stratified pairs.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <numbers>
#include <utility>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "qmcrad/qmc/bits.hpp"
#include "qmcrad/qmc/radical_inverse.hpp"
#include "qmcrad/qmc/scramble.hpp"
#include "qmcrad/qmc/sequence.hpp"
#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/render.hpp"

namespace qmcrad::solver::detail {

using scene::Vec3;

// An orthonormal frame about unit n (Duff et al. 2017, "Building an orthonormal basis, revisited").
inline void frame(Vec3 n, Vec3& t, Vec3& b) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double c = n.x * n.y * a;
  t = {1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x};
  b = {c, sign + n.y * n.y * a, -n.y};
}

// (sin 2 pi u, cos 2 pi u) for u in [0, 1), within about 1 ulp, by the same operations on
// every machine: libm's sincos is chosen per CPU (an FMA variant or not), and its last
// bits with it, so a walk's directions, amplified over its bounces, would differ between
// machines. u is reduced exactly to the nearest quarter turn q/4 (|u - q/4| <= 1/8,
// Sterbenz), then r = 2 pi (u - q/4) in [-pi/4, pi/4] goes through Taylor polynomials to
// r^15 and r^16, whose first terms left out are below 5e-17 there.
// The Taylor coefficients of sin(r)/r - 1 and cos(r) - 1 in r^2, innermost (highest)
// first: both versions below evaluate p = k0, p = k + r^2 p, ... in this order.
inline constexpr double kSinTerms[] = {-1.0 / 1307674368000, 1.0 / 6227020800, -1.0 / 39916800, 1.0 / 362880,
                                       -1.0 / 5040,          1.0 / 120,        -1.0 / 6};
inline constexpr double kCosTerms[] = {1.0 / 20922789888000, -1.0 / 87178291200, 1.0 / 479001600, -1.0 / 3628800,
                                       1.0 / 40320,          -1.0 / 720,         1.0 / 24,        -0.5};

inline void sincos_2pi(double u, double& sin_out, double& cos_out) {
  const double q = std::floor(4 * u + 0.5);
  const double r = 2 * std::numbers::pi * (u - 0.25 * q);
  const double r2 = r * r;
  double sp = kSinTerms[0], cp = kCosTerms[0];
#pragma GCC unroll 8
  for (std::size_t k = 1; k < std::size(kSinTerms); ++k) sp = kSinTerms[k] + r2 * sp;
#pragma GCC unroll 8
  for (std::size_t k = 1; k < std::size(kCosTerms); ++k) cp = kCosTerms[k] + r2 * cp;
  const double sr = r * (1 + r2 * sp);
  const double cr = 1 + r2 * cp;
  switch (static_cast<int>(q) & 3) {
    case 0: sin_out = sr, cos_out = cr; break;
    case 1: sin_out = cr, cos_out = -sr; break;
    case 2: sin_out = -sr, cos_out = -cr; break;
    default: sin_out = -cr, cos_out = sr; break;
  }
}

// A cosine-distributed direction about n: theta = arcsin(sqrt(u1)), phi = 2 pi u2.
inline Vec3 cosine_direction(Vec3 n, double u1, double u2) {
  Vec3 t, b;
  frame(n, t, b);
  const double sin_theta = std::sqrt(u1), cos_theta = std::sqrt(std::max(0.0, 1.0 - u1));
  double sp, cp;
  sincos_2pi(u2, sp, cp);
  return (sin_theta * cp) * t + (sin_theta * sp) * b + cos_theta * n;
}

// Two cosine-distributed directions at once, each bitwise what cosine_direction gives: the
// same operations in the same order, in the two lanes of SSE2 registers (every x86-64
// processor has them; no fused multiply-add). The particle pass computes a wave's
// directions in pairs: half the instructions, and the two dependency chains of the
// polynomials overlap.
#if defined(__SSE2__)
inline void cosine_directions(const Vec3 n[2], const double u1[2], const double u2[2], Vec3 out[2]) {
  const __m128d one = _mm_set1_pd(1.0), zero = _mm_setzero_pd(), sign_bit = _mm_set1_pd(-0.0);
  const __m128d nx = _mm_set_pd(n[1].x, n[0].x), ny = _mm_set_pd(n[1].y, n[0].y), nz = _mm_set_pd(n[1].z, n[0].z);
  // frame()
  const __m128d sign = _mm_or_pd(_mm_and_pd(nz, sign_bit), one);
  const __m128d a = _mm_div_pd(_mm_set1_pd(-1.0), _mm_add_pd(sign, nz));
  const __m128d c = _mm_mul_pd(_mm_mul_pd(nx, ny), a);
  const __m128d tx = _mm_add_pd(one, _mm_mul_pd(_mm_mul_pd(_mm_mul_pd(sign, nx), nx), a));
  const __m128d ty = _mm_mul_pd(sign, c);
  const __m128d tz = _mm_mul_pd(_mm_xor_pd(sign, sign_bit), nx);
  const __m128d bx = c;
  const __m128d by = _mm_add_pd(sign, _mm_mul_pd(_mm_mul_pd(ny, ny), a));
  const __m128d bz = _mm_xor_pd(ny, sign_bit);
  const __m128d v1 = _mm_set_pd(u1[1], u1[0]), v2 = _mm_set_pd(u2[1], u2[0]);
  const __m128d sin_theta = _mm_sqrt_pd(v1), cos_theta = _mm_sqrt_pd(_mm_max_pd(zero, _mm_sub_pd(one, v1)));
  // sincos_2pi(): 4 u + 1/2 lies in [1/2, 9/2), so its floor is its truncation.
  const __m128i qi = _mm_cvttpd_epi32(_mm_add_pd(_mm_mul_pd(_mm_set1_pd(4.0), v2), _mm_set1_pd(0.5)));
  const __m128d q = _mm_cvtepi32_pd(qi);
  const __m128d r = _mm_mul_pd(_mm_set1_pd(2 * std::numbers::pi), _mm_sub_pd(v2, _mm_mul_pd(_mm_set1_pd(0.25), q)));
  const __m128d r2 = _mm_mul_pd(r, r);
  __m128d sp = _mm_set1_pd(kSinTerms[0]), cp = _mm_set1_pd(kCosTerms[0]);
#pragma GCC unroll 8
  for (std::size_t k = 1; k < std::size(kSinTerms); ++k) sp = _mm_add_pd(_mm_set1_pd(kSinTerms[k]), _mm_mul_pd(r2, sp));
#pragma GCC unroll 8
  for (std::size_t k = 1; k < std::size(kCosTerms); ++k) cp = _mm_add_pd(_mm_set1_pd(kCosTerms[k]), _mm_mul_pd(r2, cp));
  const __m128d sr = _mm_mul_pd(r, _mm_add_pd(one, _mm_mul_pd(r2, sp)));
  const __m128d cr = _mm_add_pd(one, _mm_mul_pd(r2, cp));
  // The quadrant: odd swaps sine and cosine; the sine is negative in quadrants 2 and 3,
  // the cosine in 1 and 2 (a negation is exact, as the scalar version's).
  const __m128i q32 = _mm_shuffle_epi32(qi, _MM_SHUFFLE(1, 1, 0, 0));  // each lane's q in both halves of a 64-bit lane
  const __m128i lane = _mm_set1_epi32(1);
  const __m128d odd = _mm_castsi128_pd(_mm_cmpeq_epi32(_mm_and_si128(q32, lane), lane));
  const __m128d s_neg = _mm_castsi128_pd(_mm_cmpeq_epi32(_mm_and_si128(q32, _mm_set1_epi32(2)), _mm_set1_epi32(2)));
  const __m128d c_neg =
      _mm_castsi128_pd(_mm_cmpeq_epi32(_mm_and_si128(_mm_add_epi32(q32, lane), _mm_set1_epi32(2)), _mm_set1_epi32(2)));
  const __m128d s_abs = _mm_or_pd(_mm_and_pd(odd, cr), _mm_andnot_pd(odd, sr));
  const __m128d c_abs = _mm_or_pd(_mm_and_pd(odd, sr), _mm_andnot_pd(odd, cr));
  const __m128d sin_phi = _mm_xor_pd(s_abs, _mm_and_pd(s_neg, sign_bit));
  const __m128d cos_phi = _mm_xor_pd(c_abs, _mm_and_pd(c_neg, sign_bit));
  // (sin_theta cos_phi) t + (sin_theta sin_phi) b + cos_theta n
  const __m128d ka = _mm_mul_pd(sin_theta, cos_phi), kb = _mm_mul_pd(sin_theta, sin_phi);
  auto combine = [&](__m128d t, __m128d b, __m128d nn) {
    return _mm_add_pd(_mm_add_pd(_mm_mul_pd(ka, t), _mm_mul_pd(kb, b)), _mm_mul_pd(cos_theta, nn));
  };
  const __m128d dx = combine(tx, bx, nx), dy = combine(ty, by, ny), dz = combine(tz, bz, nz);
  out[0] = {_mm_cvtsd_f64(dx), _mm_cvtsd_f64(dy), _mm_cvtsd_f64(dz)};
  out[1] = {_mm_cvtsd_f64(_mm_unpackhi_pd(dx, dx)), _mm_cvtsd_f64(_mm_unpackhi_pd(dy, dy)),
            _mm_cvtsd_f64(_mm_unpackhi_pd(dz, dz))};
}
#else
inline void cosine_directions(const Vec3 n[2], const double u1[2], const double u2[2], Vec3 out[2]) {
  for (int k = 0; k < 2; ++k) out[k] = cosine_direction(n[k], u1[k], u2[k]);
}
#endif

// Cosine-distributed directions two at a time (cosine_directions' lanes) for a loop that
// makes one a step: add() writes a direction to *out once it has a pair for it, flush()
// the last one alone. Bitwise cosine_direction's, in any pairing.
class DirectionPairs {
 public:
  void add(Vec3* out, Vec3 n, double u1, double u2) {
    if (!pending_) {
      pending_ = out;
      n_ = n, u1_ = u1, u2_ = u2;
      return;
    }
    const Vec3 ns[2] = {n_, n};
    const double a[2] = {u1_, u1}, b[2] = {u2_, u2};
    Vec3 d[2];
    cosine_directions(ns, a, b, d);
    *pending_ = d[0];
    *out = d[1];
    pending_ = nullptr;
  }
  void flush() {
    if (pending_) *pending_ = cosine_direction(n_, u1_, u2_);
    pending_ = nullptr;
  }

 private:
  Vec3* pending_ = nullptr;
  Vec3 n_;
  double u1_ = 0, u2_ = 0;
};

// Moves p (on triangle t) 2 epsilon towards the triangle's centroid (at most a quarter of
// the way). A point near an edge lies within float rounding of the neighbouring faces'
// planes, where a ray handed to Embree (in float) may start behind them and leave the
// room; 2 epsilon (2e-6 of the scene's size) is 30 times that rounding. The band not
// sampled is 2e-6 of the scene's size wide: a bias far below any estimate's noise.
inline Vec3 inset(const scene::Scene& s, std::uint32_t t, Vec3 p, double epsilon) {
  const Vec3 centroid = (1.0 / 3.0) * (s.vertex(t, 0) + s.vertex(t, 1) + s.vertex(t, 2));
  const double to_centre = scene::length(centroid - p);
  return to_centre > 0 ? p + (std::min(2 * epsilon, 0.25 * to_centre) / to_centre) * (centroid - p) : p;
}

inline Vec3 reflect(Vec3 d, Vec3 n) { return d - (2 * scene::dot(d, n)) * n; }

inline Vec3 normalized(Vec3 v) { return (1 / scene::length(v)) * v; }

// A uniform point on triangle (A, B, C) from (u1, u2) in [0, 1)^2: barycentric
// (1 - sqrt(u1), sqrt(u1) (1 - u2), sqrt(u1) u2).
inline Vec3 uniform_triangle_point(Vec3 A, Vec3 B, Vec3 C, double u1, double u2) {
  const double s = std::sqrt(u1);
  return (1 - s) * A + (s * (1 - u2)) * B + (s * u2) * C;
}

// Directions towards the triangle (A, B, C) seen from x, uniform in the solid angle it
// subtends (Arvo 1995, "Stratified sampling of spherical triangles"), from (u1, u2):
// u1 chooses the area of a sub-triangle, u2 the point along its far edge. The set-up
// (the spherical triangle's vertices and angles) depends on x only, so that the N samples
// of a light from one point share it. omega is the solid angle; valid is false for a
// degenerate or tiny spherical triangle (omega <= 1e-7, a far light, where the formulas
// lose their digits): sample the area instead.
struct SphericalTriangle {
  Vec3 a, b, c_perp;  // unit vertices a, b; the unit part of c orthogonal to a
  double alpha, cos_alpha, sin_alpha, dot_ab, omega;
  bool valid;
};

inline SphericalTriangle spherical_triangle(Vec3 x, Vec3 A, Vec3 B, Vec3 C) {
  SphericalTriangle t{};
  t.a = normalized(A - x);
  t.b = normalized(B - x);
  const Vec3 cc = normalized(C - x);
  const Vec3 nab = normalized(scene::cross(t.a, t.b)), nac = normalized(scene::cross(t.a, cc)),
             nbc = normalized(scene::cross(t.b, cc));
  // The spherical triangle's angles at a, b and c; its area is their excess over pi.
  t.alpha = std::acos(std::clamp(scene::dot(nab, nac), -1.0, 1.0));
  const double beta = std::acos(std::clamp(-scene::dot(nab, nbc), -1.0, 1.0));
  const double gamma = std::acos(std::clamp(scene::dot(nac, nbc), -1.0, 1.0));
  t.omega = t.alpha + beta + gamma - std::numbers::pi;
  t.valid = std::isfinite(t.omega) && t.omega > 1e-7;
  if (!t.valid) return t;
  t.cos_alpha = std::cos(t.alpha);
  t.sin_alpha = std::sin(t.alpha);
  t.dot_ab = scene::dot(t.a, t.b);
  t.c_perp = normalized(cc - scene::dot(cc, t.a) * t.a);
  return t;
}

// The direction for (u1, u2) of a valid spherical triangle: the sub-triangle (a, b, c_hat)
// of area u1 omega, then a point between b and c_hat.
inline Vec3 spherical_triangle_sample(const SphericalTriangle& t, double u1, double u2) {
  const double omega_hat = u1 * t.omega;
  const double sn = std::sin(omega_hat - t.alpha), cs = std::cos(omega_hat - t.alpha);
  const double uu = cs - t.cos_alpha, vv = sn + t.sin_alpha * t.dot_ab;
  const double q = std::clamp(((vv * cs - uu * sn) * t.cos_alpha - vv) / ((vv * sn + uu * cs) * t.sin_alpha), -1.0, 1.0);
  const Vec3 c_hat = q * t.a + std::sqrt(std::max(0.0, 1 - q * q)) * t.c_perp;
  const double z = 1 - u2 * (1 - scene::dot(c_hat, t.b));
  return z * t.b + std::sqrt(std::max(0.0, 1 - z * z)) * normalized(c_hat - scene::dot(c_hat, t.b) * t.b);
}

// The position in the pixel square of eye sample j (eq. 10): the paper's Halton (2, 3)
// points. Extensible: a pixel given more samples keeps its first ones, which is what an
// adaptive pixel sampler needs. A pixel sampler of another kind is a function beside it.
inline std::array<double, 2> halton_pixel_offset(std::uint32_t j) {
  return {qmc::radical_inverse(2, j), qmc::radical_inverse(3, j)};
}

// The salts of the gather pass's hashed keys, qmc::hash_words(seed, index, salt): one per
// stream of numbers, so that no two streams share a scrambling.
namespace salt {
inline constexpr std::uint64_t kLightTable = 0x57a7;        // Stratified, Local: a pixel's emitters and points
inline constexpr std::uint64_t kAllEmitters = 0xa11000000;  // All: plus the emitter, a pixel's points on it
inline constexpr std::uint64_t kPermutation = 0x11647;      // Permutation: an eye sample's emitters
inline constexpr std::uint64_t kGather = 0x6a7e;            // an eye sample's gather directions
inline constexpr std::uint64_t kPixel = 0x9178;             // a pixel's eye sample positions
inline constexpr std::uint64_t kPane = 0x9a4e;              // a pane's choice of lobe (either pass)
inline constexpr std::uint64_t kPortals = 0x9027a15;        // a light sample's directions through the portals
inline constexpr std::uint64_t kSkySamples = 0x5c75a;       // a light sample's directions from a sky's table
// A key pair's second key from its first: mix64(k0 ^ kSecondKey) (the golden ratio's bits).
inline constexpr std::uint64_t kSecondKey = 0x9e3779b97f4a7c15ULL;
}  // namespace salt

// Points of the first two Sobol dimensions (a (0,2)-sequence), Owen-scrambled by a key
// pair: the stratified 2-D samples of the gather pass (light samples, gather directions).
class ScrambledSobolPairs {
 public:
  ScrambledSobolPairs() : c0_(qmc::sobol_columns(0)), c1_(qmc::sobol_columns(1)) {}
  std::pair<double, double> operator()(std::uint64_t i, std::uint64_t k0, std::uint64_t k1) const {
    std::uint64_t b0 = 0, b1 = 0;
    for (std::uint64_t rest = i; rest; rest &= rest - 1) {
      const int bit = std::countr_zero(rest);
      b0 ^= c0_[static_cast<std::size_t>(bit)];
      b1 ^= c1_[static_cast<std::size_t>(bit)];
    }
    return {qmc::fixed_to_double(qmc::owen_scramble_base2(b0, k0)), qmc::fixed_to_double(qmc::owen_scramble_base2(b1, k1))};
  }

 private:
  std::vector<std::uint64_t> c0_, c1_;
};

// The position in its pixel's square of pixel p's eye sample j (render.hpp, PixelSamples):
// Owen-scrambled Sobol pairs keyed by the pixel, or the paper's Halton points, the same
// in every pixel.
class PixelSampler {
 public:
  PixelSampler(PixelSamples kind, std::uint64_t seed) : kind_(kind), seed_(seed) {}

  std::array<double, 2> operator()(std::uint64_t pixel, std::uint32_t j) const {
    if (kind_ == PixelSamples::Halton) return halton_pixel_offset(j);
    const std::uint64_t k0 = qmc::hash_words(seed_, pixel, salt::kPixel), k1 = qmc::mix64(k0 ^ salt::kSecondKey);
    const auto [x, y] = pairs_(j, k0, k1);
    return {x, y};
  }

 private:
  PixelSamples kind_;
  std::uint64_t seed_;
  ScrambledSobolPairs pairs_;
};

}  // namespace qmcrad::solver::detail
