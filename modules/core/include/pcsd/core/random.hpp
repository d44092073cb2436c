#pragma once
/// A portable random generator. std::normal_distribution and friends are implementation-defined, so
/// results would differ between libstdc++ and libc++ builds; this one gives the same stream everywhere.
#include "pcsd/core/types.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace pcsd {

/// xoshiro256** seeded through splitmix64 (Blackman & Vigna).
class Rng {
 public:
  explicit Rng(std::uint64_t seed, std::uint64_t stream = 0) {
    std::uint64_t x = seed ^ (0x9E3779B97F4A7C15ULL * (stream + 1));
    for (auto& s : s_) s = splitmix(x);
  }
  /// splitmix64 (Vigna): advances x and returns a well-mixed 64-bit value of it.
  static std::uint64_t splitmix(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform integer in [0, n) (n > 0), by rejection so it is unbiased.
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = (~std::uint64_t{0}) - (~std::uint64_t{0}) % n;
    std::uint64_t r;
    do r = next();
    while (r >= limit);
    return r % n;
  }
  /// Random vectors, drawn in a fixed order. Vec3(rng.uniform(), rng.uniform(), rng.uniform()) would not
  /// be portable: function arguments are evaluated in an unspecified order (GCC right to left, clang left
  /// to right). The order is z, y, x, as GCC evaluated those expressions, so existing seeds keep their data.
  Vec3 uniform3() {
    const double z = uniform(), y = uniform();
    return {uniform(), y, z};
  }
  Vec3 normal3() {
    const double z = normal(), y = normal();
    return {normal(), y, z};
  }
  /// Standard normal, Box–Muller (both values of a pair are used).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1;
    do u1 = uniform();
    while (u1 <= 0.0);
    const double u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * 3.14159265358979323846 * u2;
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// A random number drawn by a point's coordinates (and the run's seed) rather than by its place in the
/// cloud: the same wherever the point sits in whichever tile, which is what makes random choices
/// tile-invariant. splitmix64 chained over the coordinates' bit patterns.
inline std::uint64_t point_hash(std::uint64_t seed, const Vec3& p) {
  std::uint64_t h = seed ^ 0x243F6A8885A308D3ULL;
  for (int d = 0; d < 3; ++d) {
    std::uint64_t bits;
    const double c = p[d] == 0.0 ? 0.0 : p[d];  // −0 and +0 are the same coordinate
    std::memcpy(&bits, &c, sizeof bits);
    std::uint64_t x = h + bits;
    h = Rng::splitmix(x);
  }
  return h;
}
/// point_hash as a uniform number in [0, 1).
inline double point_uniform(std::uint64_t seed, const Vec3& p) {
  return static_cast<double>(point_hash(seed, p) >> 11) * 0x1.0p-53;
}

}  // namespace pcsd
