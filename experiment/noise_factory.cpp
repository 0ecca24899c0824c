#include "experiment/noise_factory.hpp"

#include <algorithm>

#include "core/errors.hpp"

namespace hb {

const std::vector<std::string>& noiseKinds() {
  static const std::vector<std::string> kinds = {"zero",   "uniform",    "gaussian",
                                                 "binary", "separatrix", "mode-aware"};
  return kinds;
}

void validate(const NoiseSpec& spec) {
  const auto& k = noiseKinds();
  if (std::find(k.begin(), k.end(), spec.kind) == k.end())
    throw UsageError("--noise: unknown model '" + spec.kind +
                     "' (known: zero, uniform, gaussian, binary, separatrix, mode-aware)");
  requireNonNegative("--eps", spec.eps);
  requirePositive("--tau", spec.tau);
  requireFinite("--sigma", spec.sigma);
  // |e| of a draw is computed as a norm: beyond about 1e154 it overflows to inf and e to NaN.
  if (spec.sigma > kMaxSigma)
    throw UsageError("--sigma: must be <= " + formatNumber(kMaxSigma) + " (got " +
                     formatNumber(spec.sigma) + ")");
  for (const auto& [name, eps] : spec.channels) requireNonNegative("--" + name + "-eps", eps);
  if (spec.direction.size() > 0) {
    for (int i = 0; i < spec.direction.size(); ++i) requireFinite("--direction", spec.direction[i]);
    if (spec.direction.norm() == 0) throw UsageError("--direction: must be a non-zero vector");
  }
}

std::unique_ptr<NoiseModel> makeNoise(const NoiseSpec& spec,
                                      const std::shared_ptr<const DecisionBoundary>& boundary,
                                      const Vec& at) {
  const std::string& k = spec.kind;
  if (k == "zero" || spec.eps == 0.0) return std::make_unique<ZeroNoise>();
  if (k == "uniform") return std::make_unique<UniformBallNoise>(spec.eps, spec.tau);
  if (k == "gaussian")
    return std::make_unique<ClippedGaussianNoise>(spec.eps, spec.tau, spec.sigma);
  if (k == "mode-aware") return std::make_unique<ModeAwareAdversary>(spec.eps, spec.tau);
  const bool given = k == "binary" && spec.direction.size() > 0;
  if (!boundary && !given)
    throw UsageError("--noise " + k + ": this problem has no decision boundary");
  if (k == "binary") {
    const Vec d = given ? spec.direction : boundary->normal(at);
    if (d.size() != at.size()) throw UsageError("--direction: wrong dimension");
    return std::make_unique<BinaryNoise>(spec.eps, spec.tau, d);
  }
  if (k == "separatrix") return std::make_unique<SeparatrixAdversary>(spec.eps, boundary);
  throw UsageError("--noise: unknown model '" + k + "'");
}

}  // namespace hb
