#include "qmcrad/qmc/radical_inverse.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>

#include "qmcrad/qmc/error.hpp"

namespace qmcrad::qmc {

Radix::Radix(std::uint32_t b) : base(b), div(b), max_digits(0), precision_digits(0) {
  if (b < 2) throw QmcError("radical inverse: base " + std::to_string(b) + " is below 2");
  // K = the largest exponent with b^K <= 2^64 - 1.
  std::uint64_t p = 1;
  power.push_back(1.0L);
  while (p <= std::numeric_limits<std::uint64_t>::max() / b) {
    p *= b;
    ++max_digits;
    power.push_back(static_cast<long double>(p));
  }
  long double q = 1;
  while (q < 0x1p53L && precision_digits < max_digits + 1) {
    q *= b;
    ++precision_digits;
  }
}

unsigned index_digits(const Radix& radix, std::uint64_t i, std::span<std::uint32_t> digits) {
  unsigned n = 0;
  while (i != 0) {
    const std::uint64_t q = radix.div.quotient(i);
    digits[n++] = static_cast<std::uint32_t>(i - q * radix.base);
    i = q;
  }
  return n;
}

double fold_digits(const Radix& radix, std::span<const std::uint32_t> digits) {
  const unsigned k = std::min<unsigned>(static_cast<unsigned>(digits.size()), radix.max_digits);
  std::uint64_t numerator = 0;  // < b^k <= 2^64 - 1: exact
  for (unsigned r = 0; r < k; ++r) numerator = numerator * radix.base + digits[r];
  // A 64-bit index has at most one digit past the K that fit: it adds y_K / b units of b^-K.
  const long double tail = digits.size() > k ? static_cast<long double>(digits[k]) / radix.base : 0.0L;
  return std::min(static_cast<double>((static_cast<long double>(numerator) + tail) / radix.power[k]), kOneMinusEpsilon);
}

double radical_inverse(const Radix& radix, std::uint64_t i) {
  if (radix.base == 2) return fixed_to_double(reverse_bits(i));
  // Reverse the digits into an integer as they are peeled off (the least significant digit
  // of i is the most significant of Phi), at most K of them so that it cannot overflow.
  std::uint64_t reversed = 0;
  unsigned d = 0;
  while (i != 0 && d < radix.max_digits) {
    const std::uint64_t q = radix.div.quotient(i);
    reversed = reversed * radix.base + (i - q * radix.base);
    i = q;
    ++d;
  }
  // i < b now (b^(K+1) > 2^64 > index): the last digit adds i / b units of b^-K.
  const long double tail = i != 0 ? static_cast<long double>(i) / radix.base : 0.0L;
  return std::min(static_cast<double>((static_cast<long double>(reversed) + tail) / radix.power[d]), kOneMinusEpsilon);
}

double radical_inverse(std::uint32_t base, std::uint64_t i) { return radical_inverse(Radix(base), i); }

bool is_prime(std::uint64_t n) {
  if (n < 2) return false;
  for (std::uint64_t p = 2; p * p <= n; ++p)
    if (n % p == 0) return false;
  return true;
}

std::uint32_t next_prime(std::uint32_t n) {
  if (n > (1u << 31)) throw QmcError("next_prime: " + std::to_string(n) + " is above 2^31");
  while (!is_prime(n)) ++n;
  return n;
}

std::vector<std::uint32_t> first_primes(std::size_t count) {
  if (count > kMaxPrimes)
    throw QmcError(std::to_string(count) + " primes requested; at most " + std::to_string(kMaxPrimes) + " are served");
  // One sieve up to the 100000th prime (1299709), built on first use.
  static std::vector<std::uint32_t> primes;
  static std::once_flag once;
  std::call_once(once, [] {
    constexpr std::uint32_t limit = 1299710;
    std::vector<bool> composite(limit, false);
    for (std::uint32_t p = 2; p < limit; ++p) {
      if (composite[p]) continue;
      primes.push_back(p);
      for (std::uint64_t m = std::uint64_t{p} * p; m < limit; m += p) composite[m] = true;
    }
  });
  return {primes.begin(), primes.begin() + static_cast<std::ptrdiff_t>(count)};
}

}  // namespace qmcrad::qmc
