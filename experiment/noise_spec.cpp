#include "experiment/noise_spec.hpp"

#include "core/errors.hpp"
#include "experiment/noise_registry.hpp"

namespace hb {

void validate(const NoiseSpec& spec) {
  const NoiseRegistry& r = NoiseRegistry::global();
  if (!r.find(spec.kind))
    throw UsageError("--noise: unknown model '" + spec.kind + "' (known: " + r.nameList() + ")");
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

}  // namespace hb
