// The CBF-QP safety filter (controllers/cbf_qp_controller.hpp): Ames, Coogan, Egerstedt,
// Notomista, Sreenath, Tabuada, "Control barrier functions: theory and applications", ECC 2019,
// with the nominal u = -K (y - x_goal); its boundary equilibria are those of Reis, Aguiar,
// Tabuada, IEEE L-CSS 2021.
#include <stdexcept>

#include "contenders/builtin_contenders.hpp"
#include "contenders/fcl_pieces3d.hpp"
#include "controllers/cbf_qp_controller.hpp"
#include "controllers/cbf_qp_controller3d.hpp"

namespace hb {
namespace {

ParameterSpec gainEntry(const char* name, const char* doc) {
  ParameterSpec p = atMost(atLeast(realParameter(name, "1/s", 0.0, doc), -1e3), 1e3);
  p.defaultNote = "none (K = k I)";
  p.grid = true;
  return p;
}

class CbfQpContender final : public ContenderType {
 public:
  std::string name() const override { return "cbf-qp"; }
  std::string summary() const override {
    return "CBF-QP safety filter of u = -K(y - x_goal), one barrier constraint per obstacle";
  }
  std::string source() const override {
    return "Ames et al., Control barrier functions: theory and applications, ECC 2019";
  }
  const std::vector<ParameterSpec>& parameters() const override {
    static const std::vector<ParameterSpec> p = [] {
      ParameterSpec alpha =
          atMost(above(realParameter("alpha", "1/s", 1.0, "class-K gain: h' >= -alpha h"), 0), 1e3);
      alpha.grid = true;
      ParameterSpec k =
          atMost(above(realParameter("k", "1/s", 1.0, "isotropic gain K = k I"), 0), 1e3);
      k.grid = true;
      ParameterSpec escape = atMost(atLeast(realParameter("escape_speed", "m/s", 0.0,
                                                          "speed of the fallback out of an "
                                                          "obstacle or an infeasible QP"),
                                            0),
                                    1e3);
      escape.defaultNote = "0 (the vehicle's bound, 1 m/s if unbounded)";
      return std::vector<ParameterSpec>{
          alpha,
          k,
          gainEntry("kxx", "full K: entry xx (all three or none; K positive definite)"),
          gainEntry("kxy", "full K: entry xy"),
          gainEntry("kyy", "full K: entry yy"),
          escape};
    }();
    return p;
  }
  std::optional<std::string> applies(const ContenderContext& c) const override {
    if (c.map3d) return std::nullopt;  // every 3-D shape: one FCL field per obstacle
    if (!c.map) return "Example " + c.example + " has no obstacle map";
    return std::nullopt;
  }
  void validate(const Parameters& p) const override { check(parameters(p, VehicleSpec{})); }
  ContenderBuild build(const ContenderContext& c, const Parameters& p) const override {
    const CbfQpParameters q = parameters(p, c.vehicle);
    check(q);
    if (c.map3d) return build3d(c, q);
    ContenderBuild b;
    b.controller = makeCbfQp(*c.map, q);
    b.resolved = {{"alpha", formatNumber(q.alpha)}};
    const Eigen::Matrix2d K = gainMatrix(q);
    b.resolved.push_back({"kxx", formatNumber(K(0, 0))});
    b.resolved.push_back({"kxy", formatNumber(K(0, 1))});
    b.resolved.push_back({"kyy", formatNumber(K(1, 1))});
    return b;
  }

 private:
  // R^3: K = k I (the anisotropic kxx, kxy, kyy are planar), one constraint per obstacle.
  static ContenderBuild build3d(const ContenderContext& c, const CbfQpParameters& q) {
    if (q.kxx || q.kxy || q.kyy)
      throw ParameterError("kxx", "the full gain K is planar; on a 3-D map give k (K = k I)");
    CbfQp3dParameters q3;
    q3.alpha = q.alpha;
    q3.k = q.k.value_or(1.0);
    q3.escapeSpeed = q.escapeSpeed;
    try {
      hb::validate(q3);
    } catch (const std::invalid_argument& e) {
      throw fieldError(e);
    }
    ContenderBuild b;
    b.controller =
        std::make_shared<CbfQpController3d>(c.map3d->target, fclObstaclePieces3d(*c.map3d), q3);
    b.resolved = {{"alpha", formatNumber(q3.alpha)}, {"k", formatNumber(q3.k)}};
    return b;
  }
  static CbfQpParameters parameters(const Parameters& p, const VehicleSpec& vehicle) {
    CbfQpParameters q;
    q.alpha = p.number("alpha");
    if (p.given("k")) q.k = p.number("k");
    if (p.given("kxx")) q.kxx = p.number("kxx");
    if (p.given("kxy")) q.kxy = p.number("kxy");
    if (p.given("kyy")) q.kyy = p.number("kyy");
    // The fallback drives at the cell's vehicle bound, not the map's own.
    q.escapeSpeed = p.given("escape_speed") ? p.number("escape_speed")
                    : vehicle.bounded()     ? vehicle.maxSpeed
                                            : 0.0;
    return q;
  }
  static void check(const CbfQpParameters& q) {
    try {
      hb::validate(q);
    } catch (const std::invalid_argument& e) {
      throw fieldError(e);
    }
  }
};

}  // namespace

std::shared_ptr<const ContenderType> cbfQpContender() {
  return std::make_shared<CbfQpContender>();
}

}  // namespace hb
