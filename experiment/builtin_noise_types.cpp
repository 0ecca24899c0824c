// The noise types shipped with hybridbench, one class each, registered in the order the command
// line and the docs list them. The models themselves are in core/ (noise_model.hpp,
// stable_manifold_adversary.hpp); these say when each applies and how it is built.
#include <memory>

#include "core/errors.hpp"
#include "core/stable_manifold_adversary.hpp"
#include "experiment/noise_registry.hpp"

namespace hb {

namespace {

class ZeroNoiseType final : public NoiseType {
 public:
  std::string name() const override { return "zero"; }
  std::string summary() const override { return "e = 0 (the nominal closed loop)"; }
  std::unique_ptr<NoiseModel> make(const NoiseSpec&, const NoiseContext&) const override {
    return std::make_unique<ZeroNoise>();
  }
};

class UniformNoiseType final : public NoiseType {
 public:
  std::string name() const override { return "uniform"; }
  std::string summary() const override { return "uniform in the eps-ball, held for tau"; }
  bool random() const override { return true; }
  bool held() const override { return true; }
  std::unique_ptr<NoiseModel> make(const NoiseSpec& s, const NoiseContext&) const override {
    return std::make_unique<UniformBallNoise>(s.eps, s.tau);
  }
};

class GaussianNoiseType final : public NoiseType {
 public:
  std::string name() const override { return "gaussian"; }
  std::string summary() const override {
    return "N(0, sigma^2 I) clipped to the eps-ball, held for tau";
  }
  bool random() const override { return true; }
  bool held() const override { return true; }
  std::unique_ptr<NoiseModel> make(const NoiseSpec& s, const NoiseContext&) const override {
    return std::make_unique<ClippedGaussianNoise>(s.eps, s.tau, s.sigma);
  }
};

// +-eps along a direction, alternating every tau: the given one, else the normal of the start's
// decision boundary at the start.
class BinaryNoiseType final : public NoiseType {
 public:
  std::string name() const override { return "binary"; }
  std::string summary() const override {
    return "+-eps along a direction (default: across the decision boundary), alternating every tau";
  }
  bool held() const override { return true; }
  bool needsBoundary(const NoiseSpec& s) const override { return s.direction.size() == 0; }
  std::unique_ptr<NoiseModel> make(const NoiseSpec& s, const NoiseContext& ctx) const override {
    if (needsBoundary(s) && !ctx.boundary)
      throw UsageError("--noise binary: this problem has no decision boundary");
    const Vec d = needsBoundary(s) ? ctx.boundary->normal(ctx.at) : s.direction;
    if (d.size() != ctx.at.size()) throw UsageError("--direction: wrong dimension");
    return std::make_unique<BinaryNoise>(s.eps, s.tau, d);
  }
};

// Theorem 2.6's adversary: across the given decision boundary, with hysteresis eps / 2. Where
// the saddle's unstable subspace is given (3-D: a plane), across the stable curve within it, so
// that no unstable direction is left free.
class SeparatrixNoiseType final : public NoiseType {
 public:
  std::string name() const override { return "separatrix"; }
  std::string summary() const override {
    return "Theorem 2.6's adversary: the measurement pushed across the decision boundary";
  }
  bool needsBoundary(const NoiseSpec&) const override { return true; }
  bool holdsAtSaddle() const override { return true; }
  bool readsManifoldSide() const override { return true; }
  // Measured on Example 5.1: sliding along M it switches every eps / 2 s (4000 in 2 s at 1e-3).
  double switchBound(const NoiseSpec& s, double horizon) const override {
    return s.eps > 0 ? 2 * horizon / s.eps : 0.0;
  }
  std::unique_ptr<NoiseModel> make(const NoiseSpec& s, const NoiseContext& ctx) const override {
    if (ctx.unstable.cols() > 0)
      return std::make_unique<StableManifoldAdversary>(s.eps, ctx.saddle, ctx.unstable);
    if (!ctx.boundary)
      throw UsageError("--noise separatrix: this problem has no decision boundary");
    return std::make_unique<SeparatrixAdversary>(s.eps, ctx.boundary);
  }
};

class ModeAwareNoiseType final : public NoiseType {
 public:
  std::string name() const override { return "mode-aware"; }
  std::string summary() const override {
    return "eps towards the current mode's jump set, re-aimed every tau and at jumps";
  }
  bool held() const override { return true; }
  bool needsJumpSet() const override { return true; }
  std::unique_ptr<NoiseModel> make(const NoiseSpec& s, const NoiseContext&) const override {
    return std::make_unique<ModeAwareAdversary>(s.eps, s.tau);
  }
};

}  // namespace

void registerBuiltinNoiseTypes(NoiseRegistry& r) {
  r.add(std::make_shared<ZeroNoiseType>());
  r.add(std::make_shared<UniformNoiseType>());
  r.add(std::make_shared<GaussianNoiseType>());
  r.add(std::make_shared<BinaryNoiseType>());
  r.add(std::make_shared<SeparatrixNoiseType>());
  r.add(std::make_shared<ModeAwareNoiseType>());
}

}  // namespace hb
