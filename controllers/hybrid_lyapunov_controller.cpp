#include "controllers/hybrid_lyapunov_controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace hb {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

void validate(const HysteresisParameters& p) {
  auto bad = [](const char* name, double v, const char* why) {
    char got[48];
    std::snprintf(got, sizeof got, " (got %.10g)", v);
    throw std::invalid_argument(std::string(name) + ": " + why + got);
  };
  if (!std::isfinite(p.mu)) bad("mu", p.mu, "must be a finite number");
  if (!std::isfinite(p.lambda)) bad("lambda", p.lambda, "must be a finite number");
  if (!std::isfinite(p.gamma)) bad("gamma", p.gamma, "must be a finite number");
  if (p.mu <= 1) bad("mu", p.mu, "must be > 1");
  if (p.lambda <= 0) bad("lambda", p.lambda, "must be > 0");
  if (p.mu - p.lambda <= 1)
    bad("lambda", p.mu - p.lambda,
        "mu - lambda must be > 1, or a jump can land in the jump set again; mu - lambda");
  if (p.gamma <= 0) bad("gamma", p.gamma, "must be > 0");
}

HybridLyapunovController::HybridLyapunovController(
    std::vector<std::shared_ptr<const LyapunovFunction>> v, HysteresisParameters p)
    : v_(std::move(v)), p_(p) {
  validate(p_);
  if (v_.empty() || static_cast<int>(v_.size()) > kMaxJumpCandidates)
    throw std::invalid_argument("hybrid controller: need 1.." + std::to_string(kMaxJumpCandidates) +
                                " modes");
}

void HybridLyapunovController::control(const Vec& y, int q, Vec& u) const {
  v_[q]->gradient(y, u);
  u = -u;
}

double HybridLyapunovController::flowSetValue(const Vec& y, int q) const {
  const double vq = v_[q]->value(y);
  double vmin = vq;
  for (int k = 0; k < numModes(); ++k)
    if (k != q) vmin = std::min(vmin, v_[k]->value(y));
  if (vq == kInf) return kInf;  // outside O_q
  return std::min(vq - p_.mu * vmin, vq - p_.gamma);
}

double HybridLyapunovController::jumpSetValue(const Vec& y, int q) const {
  const double vq = v_[q]->value(y);
  double others = kInf;
  for (int k = 0; k < numModes(); ++k)
    if (k != q) others = std::min(others, v_[k]->value(y));
  if (others == kInf) return kInf;  // no mode to jump to
  if (vq == kInf) return -kInf;     // outside O_q but inside another region
  return (p_.mu - p_.lambda) * others - vq;
}

void HybridLyapunovController::jumpModes(const Vec& y, int q, ModeCandidates& out) const {
  out.clear();
  const double vq = v_[q]->value(y);
  const Vec none = Vec::Zero(y.size());
  for (int k = 0; k < numModes(); ++k) {
    if (k == q) continue;
    const double vk = v_[k]->value(y);
    if (vk < kInf && vq >= (p_.mu - p_.lambda) * vk) out.add(none, k, vk);
  }
}

int HybridLyapunovController::initialMode(const Vec& y0) const {
  int best = 0;
  for (int k = 1; k < numModes(); ++k)
    if (v_[k]->value(y0) < v_[best]->value(y0)) best = k;
  return best;
}

}  // namespace hb
