#pragma once
/// \file
/// \brief Counter-based random numbers: a draw is a pure function of (seed, counter), so a noise
/// sample is the same whichever evaluation asks for it, in whatever order, on whatever thread.

#include <cmath>
#include <cstdint>
#include <numbers>

namespace post {

/// \brief SplitMix64's finalizer (Steele, Lea and Flood, "Fast splittable pseudorandom number
/// generators", OOPSLA 2014): a bijective mix of the 64 bits of `z`.
constexpr std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// \brief A uniform draw in (0, 1) for `seed` and `counter`: the top 53 bits of the mixed pair,
/// offset by half a unit so that neither end is reached.
constexpr double counter_uniform(std::uint64_t seed, std::uint64_t counter) {
  const std::uint64_t bits = splitmix64(splitmix64(seed) ^ counter);
  return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53;
}

/// \brief A standard normal draw for `seed` and `counter` (the Box-Muller transform of two
/// uniform draws at counters `2 counter` and `2 counter + 1`).
inline double counter_normal(std::uint64_t seed, std::uint64_t counter) {
  const double u1 = counter_uniform(seed, 2 * counter), u2 = counter_uniform(seed, 2 * counter + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace post
