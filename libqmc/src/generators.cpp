#include "qmcrad/qmc/generators.hpp"

namespace qmcrad::qmc {

std::uint64_t pow_mod(std::uint64_t a, std::uint64_t e, std::uint64_t m) {
  std::uint64_t result = 1 % m;
  a %= m;
  while (e != 0) {  // operands < 2^32, so products fit in 64 bits
    if (e & 1) result = result * a % m;
    a = a * a % m;
    e >>= 1;
  }
  return result;
}

std::uint64_t inverse_mod(std::uint64_t x, std::uint64_t p) {
  // Extended Euclid on signed 64-bit values (|values| < p < 2^32).
  if (x % p == 0) return 0;
  std::int64_t r0 = static_cast<std::int64_t>(p), r1 = static_cast<std::int64_t>(x % p);
  std::int64_t t0 = 0, t1 = 1;
  while (r1 != 0) {
    const std::int64_t q = r0 / r1;
    const std::int64_t r2 = r0 - q * r1, t2 = t0 - q * t1;
    r0 = r1;
    r1 = r2;
    t0 = t1;
    t1 = t2;
  }
  if (t0 < 0) t0 += static_cast<std::int64_t>(p);
  return static_cast<std::uint64_t>(t0);
}

std::uint64_t lcg_state(std::uint64_t n) { return pow_mod(kLcgMultiplier, n % kLcgPeriod, kMersenne31); }

Mat2 mat2_pow_mod(Mat2 m, std::uint64_t e, std::uint64_t p) {
  auto mul = [p](const Mat2& a, const Mat2& b) {
    return Mat2{(a[0] * b[0] + a[1] * b[2]) % p, (a[0] * b[1] + a[1] * b[3]) % p, (a[2] * b[0] + a[3] * b[2]) % p,
                (a[2] * b[1] + a[3] * b[3]) % p};
  };
  Mat2 r{1, 0, 0, 1};
  while (e != 0) {
    if (e & 1) r = mul(r, m);
    m = mul(m, m);
    e >>= 1;
  }
  return r;
}

std::uint64_t icg_state(std::uint64_t n) {
  // x -> b + a/x is the projective map (X, Z) -> (bX + aZ, X), matrix [[b, a], [1, 0]].
  // From x_0 = 0 = (0 : 1) it visits infinity = (1 : 0) next and then b = x_1: the ICG
  // (which defines inv(0) = 0) is this orbit with infinity skipped, so for 1 <= n < p,
  // x_n = M^(n+1) (0 : 1). The orbit has p + 1 points (M has order p + 1 in PGL(2, p)).
  n %= kIcgPeriod;
  if (n == 0) return 0;
  const Mat2 m = mat2_pow_mod({1, 1, 1, 0}, n + 1, kMersenne31);
  const std::uint64_t x = m[1], z = m[3];  // M^(n+1) applied to (0, 1)
  return x * inverse_mod(z, kMersenne31) % kMersenne31;
}

std::array<std::uint32_t, 4> philox4x32_10(std::array<std::uint32_t, 4> c, std::array<std::uint32_t, 2> k) {
  constexpr std::uint32_t kM0 = 0xD2511F53u, kM1 = 0xCD9E8D57u;
  constexpr std::uint32_t kW0 = 0x9E3779B9u, kW1 = 0xBB67AE85u;
  for (int round = 0; round < 10; ++round) {
    if (round > 0) {
      k[0] += kW0;
      k[1] += kW1;
    }
    const std::uint64_t p0 = std::uint64_t{kM0} * c[0];
    const std::uint64_t p1 = std::uint64_t{kM1} * c[2];
    c = {static_cast<std::uint32_t>(p1 >> 32) ^ c[1] ^ k[0], static_cast<std::uint32_t>(p1),
         static_cast<std::uint32_t>(p0 >> 32) ^ c[3] ^ k[1], static_cast<std::uint32_t>(p0)};
  }
  return c;
}

}  // namespace qmcrad::qmc
