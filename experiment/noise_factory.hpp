// NoiseSpec: a noise model by name with its parameters, as given on the command line or in a
// suite file, and the factory that builds a fresh NoiseModel for one trial.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/noise_model.hpp"

namespace hb {

struct NoiseSpec {
  std::string kind = "zero";  // zero|uniform|gaussian|binary|separatrix|mode-aware
  double eps = 0.0;           // bound on |e| (state units)
  double tau = 0.01;          // hold time (s) of uniform, gaussian, binary, mode-aware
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

const std::vector<std::string>& noiseKinds();

inline constexpr double kMaxSigma = 1e100;

// Throws UsageError naming the option on an unknown kind, eps < 0, tau <= 0, sigma > kMaxSigma,
// non-finite values.
void validate(const NoiseSpec& spec);

// `boundary` is the decision boundary M of the separatrix adversary (and binary's default
// direction); `at` is the point where its normal is read for binary noise.
std::unique_ptr<NoiseModel> makeNoise(const NoiseSpec& spec,
                                      const std::shared_ptr<const DecisionBoundary>& boundary,
                                      const Vec& at);

}  // namespace hb
