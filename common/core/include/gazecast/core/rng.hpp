// A random source whose streams are the same on every platform and standard library: std::mt19937_64 is
// specified exactly, the std distributions are not, so the draws are made here.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace gazecast {

class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}

  // An independent stream for (seed, a, b), e.g. one per subject and trial.
  static Rng Stream(uint64_t seed, uint64_t a, uint64_t b = 0) {
    return Rng(Mix(Mix(Mix(seed) ^ (a + 0x9e3779b97f4a7c15ULL)) ^ (b + 0x632be59bd9b4e019ULL)));
  }

  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  int Int(int lo, int hi_inclusive) {
    return lo + static_cast<int>(Uniform() * static_cast<double>(hi_inclusive - lo + 1));
  }
  bool Chance(double p) { return Uniform() < p; }
  double Normal(double mean = 0.0, double sd = 1.0) {
    const double u1 = 1.0 - Uniform();  // (0, 1]
    const double u2 = Uniform();
    return mean + sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  static uint64_t Mix(uint64_t z) {  // SplitMix64's finaliser
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::mt19937_64 engine_;
};

}  // namespace gazecast
