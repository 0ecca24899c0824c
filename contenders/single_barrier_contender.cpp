// The single-barrier gradient flow of Sanfelice et al., eq. (11) / Example 5.2: u = -grad V(y)
// with V = 1/2 |x - x_t|^2 + B(d(x)), B the barrier of the map's width over the FCL clearance
// (per-obstacle widths where obstacles are close). A pure state feedback: Theorem 2.6's subject.
#include <Eigen/Core>

#include "contenders/builtin_contenders.hpp"
#include "controllers/barrier_lyapunov.hpp"
#include "controllers/gradient_controller.hpp"

namespace hb {
namespace {

class SingleBarrierContender final : public ContenderType {
 public:
  std::string name() const override { return "single-barrier"; }
  std::string summary() const override {
    return "gradient flow of one barrier Lyapunov function V = 1/2|x - x_t|^2 + B(d(x))";
  }
  std::string source() const override {
    return "Sanfelice, Messina, Tuna, Teel, eq. (11) and Example 5.2";
  }
  const std::vector<ParameterSpec>& parameters() const override {
    static const std::vector<ParameterSpec> p = {
        maxSpeedParameter("its own saturation |u| <= max_speed, at most the vehicle's bound")};
    return p;
  }
  std::optional<std::string> applies(const ContenderContext& c) const override {
    if (!c.map)
      return "Example " + c.example + " has no obstacle map (only hybrid and switching apply)";
    return std::nullopt;
  }
  // V over the map's barrier clearance (per-obstacle widths in the plane, one width in R^3).
  ContenderBuild build(const ContenderContext& c, const Parameters& p) const override {
    const MapFields& f = *c.fields;
    auto v = std::make_shared<BarrierLyapunov>(c.map->target, f.barrierClearance, f.barrier);
    auto obstacles = f.obstacles;
    const int n = c.dimension();
    // Where y lies inside an obstacle V is infinite: drive straight out (see GradientController).
    auto escape = [obstacles, n](const Vec& y, Vec& d) {
      d = obstacles->clearance(y.head(n)).gradient;
    };
    ContenderBuild b;
    b.controller = std::make_shared<GradientController>("single-barrier", v,
                                                        ownSpeedLimit(p, c.vehicle), escape);
    return b;
  }
};

}  // namespace

std::shared_ptr<const ContenderType> singleBarrierContender() {
  return std::make_shared<SingleBarrierContender>();
}

}  // namespace hb
