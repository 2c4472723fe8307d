#pragma once
// Seeded random streams: one generator per (seed, stream id), so adding a sensor or changing a
// rate never shifts another stream. The normal deviate is our own (Box-Muller) because
// std::normal_distribution is not specified bit-exactly across standard libraries.

#include <cmath>
#include <cstdint>
#include <random>

namespace tacsim {

/// SplitMix64 finaliser, used to derive independent stream seeds.
inline uint64_t SplitMix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// Stable stream ids; append new ones, never renumber.
enum class StreamId : uint64_t {
  kInitialPerturbation = 1,
  kTrackball = 2,
  kTrackballSecond = 3,
  kRotaryEncoder = 4,
  kPotentiometer = 5,
  kEeImu = 6,
  kBodyImu = 7,
  kMocapBody = 8,
  kMocapWall = 9,
  kFaultBase = 1000,  ///< fault i uses kFaultBase + i
};

class RandomStream {
 public:
  RandomStream() : RandomStream(0, 0) {}
  RandomStream(uint64_t seed, uint64_t stream_id)
      : engine_(SplitMix64(SplitMix64(seed) ^ SplitMix64(stream_id + 0x632be59bd9b4e019ULL))) {}
  RandomStream(uint64_t seed, StreamId id) : RandomStream(seed, static_cast<uint64_t>(id)) {}

  /// Uniform in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0); }
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Standard normal deviate (Box-Muller, both outputs used).
  double Normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = Uniform();
    while (u1 <= 0.0) u1 = Uniform();
    const double u2 = Uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * 3.14159265358979323846 * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * 3.14159265358979323846 * u2);
  }
  double Normal(double sigma) { return sigma * Normal(); }
  bool Bernoulli(double p) { return Uniform() < p; }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace tacsim
