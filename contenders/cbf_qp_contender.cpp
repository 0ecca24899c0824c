// The CBF-QP safety filter (controllers/cbf_qp_controller.hpp): Ames, Coogan, Egerstedt,
// Notomista, Sreenath, Tabuada, "Control barrier functions: theory and applications", ECC 2019,
// with the nominal u = -K (y - x_goal); its boundary equilibria are those of Reis, Aguiar,
// Tabuada, IEEE L-CSS 2021.
#include <stdexcept>

#include "contenders/builtin_contenders.hpp"
#include "contenders/obstacle_pieces.hpp"
#include "controllers/cbf_qp_controller.hpp"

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
          gainEntry("kxx",
                    "full K: entry xx (all three, in 3-D all six, or none; K positive "
                    "definite)"),
          gainEntry("kxy", "full K: entry xy"),
          gainEntry("kyy", "full K: entry yy"),
          escape,
          gainEntry("kxz", "full K on 3-D maps: entry xz"),
          gainEntry("kyz", "full K on 3-D maps: entry yz"),
          gainEntry("kzz", "full K on 3-D maps: entry zz")};
    }();
    return p;
  }
  std::optional<std::string> applies(const ContenderContext& c) const override {
    if (!c.map) return "Example " + c.example + " has no obstacle map";
    return std::nullopt;
  }
  void validate(const Parameters& p) const override { check(parameters(p, VehicleSpec{}), 0); }
  ContenderBuild build(const ContenderContext& c, const Parameters& p) const override {
    CbfQpParameters q = parameters(p, c.vehicle);
    const int n = c.dimension();
    check(q, n);
    // The fallback's speed: the cell's vehicle bound (parameters()), else the map's, else 1 m/s.
    const VehicleSpec& mapVehicle = c.map->vehicle;
    if (q.escapeSpeed == 0 && mapVehicle.bounded()) q.escapeSpeed = mapVehicle.maxSpeed;
    ContenderBuild b;
    // Every shape of either dimension: one FCL field per obstacle, and the map's field for the
    // nearest-obstacle cut-off.
    b.controller = std::make_shared<CbfQpController>(c.map->target, fclObstaclePieces(*c.map),
                                                     fclObstacleField(*c.map), q);
    b.resolved = {{"alpha", formatNumber(q.alpha)}};
    const GainMatrix K = gainMatrix(q, n);
    if (n == 3 && !q.kxx) {  // K = k I
      b.resolved.push_back({"k", formatNumber(K(0, 0))});
      return b;
    }
    const char* names[3] = {"x", "y", "z"};
    for (int i = 0; i < n; ++i)
      for (int j = i; j < n; ++j)
        b.resolved.push_back({std::string("k") + names[i] + names[j], formatNumber(K(i, j))});
    return b;
  }

 private:
  static CbfQpParameters parameters(const Parameters& p, const VehicleSpec& vehicle) {
    CbfQpParameters q;
    q.alpha = p.number("alpha");
    if (p.given("k")) q.k = p.number("k");
    if (p.given("kxx")) q.kxx = p.number("kxx");
    if (p.given("kxy")) q.kxy = p.number("kxy");
    if (p.given("kyy")) q.kyy = p.number("kyy");
    if (p.given("kxz")) q.kxz = p.number("kxz");
    if (p.given("kyz")) q.kyz = p.number("kyz");
    if (p.given("kzz")) q.kzz = p.number("kzz");
    // The fallback drives at the cell's vehicle bound, not the map's own.
    q.escapeSpeed = p.given("escape_speed") ? p.number("escape_speed")
                    : vehicle.bounded()     ? vehicle.maxSpeed
                                            : 0.0;
    return q;
  }
  static void check(const CbfQpParameters& q, int dimension) {
    try {
      hb::validate(q, dimension);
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
