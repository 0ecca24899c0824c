// The navigation function of Rimon and Koditschek on sphere worlds (controllers/
// navigation_function.hpp): phi = gamma / (gamma^kappa + beta)^(1/kappa), the workspace disk as
// obstacle 0; Koditschek and Rimon, Adv. Appl. Math. 11 (1990); Rimon and Koditschek, IEEE T-RA
// 8 (1992).
#include <stdexcept>

#include "contenders/builtin_contenders.hpp"
#include "controllers/navigation_function.hpp"

namespace hb {
namespace {

class NavigationFunctionContender final : public ContenderType {
 public:
  std::string name() const override { return "navigation-function"; }
  std::string summary() const override {
    return "gradient flow of the Rimon-Koditschek navigation function (sphere worlds)";
  }
  std::string source() const override {
    return "Rimon and Koditschek, Exact robot navigation using artificial potential functions, "
           "IEEE T-RA 1992";
  }
  const std::vector<ParameterSpec>& parameters() const override {
    static const std::vector<ParameterSpec> p = [] {
      const NavigationFunctionParameters d;
      ParameterSpec kappa = atMost(above(realParameter("kappa", "", d.kappa,
                                                       "the exponent; a navigation function "
                                                       "above a map-dependent threshold"),
                                         0),
                                   1e4);
      kappa.grid = true;
      ParameterSpec speed = atMost(
          atLeast(realParameter("speed", "m/s", d.speed,
                                "normalised flow |u| = speed (0: the plain flow u = -grad phi)"),
                  0),
          1e3);
      return std::vector<ParameterSpec>{kappa, speed};
    }();
    return p;
  }
  std::optional<std::string> applies(const ContenderContext& c) const override {
    if (!c.map) return "Example " + c.example + " is not a sphere world";
    return navigationFunctionApplies(*c.map);
  }
  ContenderBuild build(const ContenderContext& c, const Parameters& p) const override {
    NavigationFunctionParameters q;
    q.kappa = p.number("kappa");
    q.speed = p.number("speed");
    ContenderBuild b;
    try {
      q.validate();
      b.controller = makeNavigationFunction(*c.map, q);  // a disk or ball sphere world
      if (q.speed > 0) {  // the normalised flow follows the integral curves of -grad phi
        NavigationFunctionParameters plain = q;
        plain.speed = 0;
        b.boundaryField = makeNavigationFunction(*c.map, plain);
      }
    } catch (const std::invalid_argument& e) {
      throw fieldError(e);
    }
    return b;
  }
};

}  // namespace

std::shared_ptr<const ContenderType> navigationFunctionContender() {
  return std::make_shared<NavigationFunctionContender>();
}

}  // namespace hb
