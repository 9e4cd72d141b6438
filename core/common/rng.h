// Seeded random numbers that give the same sequence on every machine and standard library.
//
// std::uniform_*_distribution and std::normal_distribution are implementation-defined, so the
// project maps the raw 64-bit output of xoshiro256** to numbers itself. Every random choice in
// busboy (scene generation, policies, outcome noise) goes through this class.
#pragma once

#include <cstdint>
#include <string_view>

namespace busboy {

// SplitMix64 step, used to expand one seed into a generator state and to derive child seeds.
std::uint64_t splitMix64(std::uint64_t& state);

// A seed for a sub-stream: mixSeed(seed, "noise") and mixSeed(seed, 3) differ from the seed
// and from each other, and do not depend on the order in which streams are created.
std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t salt);
std::uint64_t mixSeed(std::uint64_t seed, std::string_view salt);

class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  Rng(const Rng&) = default;
  Rng& operator=(const Rng&) = default;
  Rng(Rng&&) = default;
  Rng& operator=(Rng&&) = default;
  ~Rng() = default;

  std::uint64_t next();
  // Uniform in [0, 1), 53 bits of the raw output.
  double uniform01();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi);
  // Uniform integer in [0, n); n > 0. Unbiased (rejection of the short tail).
  std::uint64_t below(std::uint64_t n);
  // True with probability p (p outside [0, 1] is clamped).
  bool bernoulli(double p);
  // Standard normal by Box-Muller. Used only for noise, never for scene generation, since libm
  // may round log/cos differently in the last bit between machines.
  double normal();
  double normal(double mean, double sigma);

 private:
  std::uint64_t s_[4];
  bool has_spare_normal_ = false;
  double spare_normal_ = 0.0;
};

}  // namespace busboy
