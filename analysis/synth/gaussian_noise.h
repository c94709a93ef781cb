// Standard normal samples from a seeded std::mt19937_64 by Box-Muller on the raw engine output.
// std::normal_distribution is avoided on purpose: its algorithm is unspecified, so libstdc++ and
// libc++ give different takes for the same seed; the engine's output sequence is fixed by the
// standard.
#pragma once

#include <cstdint>
#include <random>

namespace holostep::synth {

class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed) : engine_(seed) {}
  double next();  // mean 0, standard deviation 1

 private:
  double uniform_open0();  // (0, 1]: safe for log
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace holostep::synth
