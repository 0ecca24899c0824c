// NoiseSpec: a noise model by name with its parameters, as given on the command line or in a
// suite file. The names are those of the noise registry (experiment/noise_registry.hpp), which
// builds a fresh NoiseModel for one trial from a spec.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/vec.hpp"

namespace hb {

struct NoiseSpec {
  std::string kind = "zero";  // a registered noise type: zero|uniform|gaussian|binary|...
  double eps = 0.0;           // bound on |e| (state units)
  double tau = 0.01;          // hold time (s) of the models that hold a value (NoiseType::held)
  Vec direction;              // binary: unit direction; empty = the decision boundary's normal
  double sigma = -1.0;        // gaussian: standard deviation before clipping; <= 0 = eps / 2
  // Bounds on the plant's further noise channels by name ("heading" in rad, "velocity" in m/s;
  // plants/plant_type.hpp), uniform and held for tau like the random models; eps bounds the
  // position part only.
  std::vector<std::pair<std::string, double>> channels;
  bool hasChannels() const {
    for (const auto& c : channels)
      if (c.second > 0) return true;
    return false;
  }
};

inline constexpr double kMaxSigma = 1e100;

// Throws UsageError naming the option on a kind the registry does not know, eps < 0, tau <= 0,
// sigma > kMaxSigma, non-finite values.
void validate(const NoiseSpec& spec);

}  // namespace hb
