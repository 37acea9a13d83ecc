#pragma once
/// \file
/// \brief A 64-bit fingerprint of a study's definition, so that processes that must run the same
/// study can check that they do.

#include <bit>
#include <cstdint>
#include <string>

#include "post/core/counter_random.hpp"

namespace post {

/// \brief A running hash: each value is mixed in with SplitMix64 (`core/counter_random.hpp`);
/// doubles by their bits, so two definitions that differ in any bit differ here (but for
/// collisions, about one in 2^64).
class Fingerprint {
 public:
  Fingerprint& add(std::uint64_t value) {
    hash_ = splitmix64(hash_ ^ splitmix64(value));
    return *this;
  }
  Fingerprint& add(double value) { return add(std::bit_cast<std::uint64_t>(value)); }
  Fingerprint& add(const std::string& text) {
    add(static_cast<std::uint64_t>(text.size()));
    for (const char c : text)
      add(static_cast<std::uint64_t>(static_cast<unsigned char>(c)));
    return *this;
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0x2545f4914f6cdd1dULL;
};

}  // namespace post
