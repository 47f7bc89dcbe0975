#pragma once
// One random engine type for the whole project, so that a seed given on the
// command line reproduces a run on every machine (mt19937_64 is specified
// bit-exactly by the standard; the distributions are not, so code that must
// reproduce across standard libraries draws through these helpers).

#include <cstdint>
#include <random>

namespace satlayout {

using Rng = std::mt19937_64;

// Uniform in [0, 1) from the top 53 bits: identical on every platform.
inline double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
inline double uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }
// Uniform integer in [0, n) (n > 0), by rejection so that it has no bias.
inline std::uint64_t uniform_index(Rng& rng, std::uint64_t n) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t v;
  do v = rng();
  while (v >= limit);
  return v % n;
}

}  // namespace satlayout
