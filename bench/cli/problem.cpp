#include "bench/cli/problem.hpp"

#include <stdexcept>

#include "bench/cli/errors.hpp"
#include "controllers/switching_controller.hpp"

namespace hb {

const std::vector<std::string>& controllerKinds() {
  static const std::vector<std::string> kinds = {"hybrid", "switching"};
  return kinds;
}

bool isPlannerKind(const std::string& kind, std::string* name) {
  if (kind.rfind("ompl:", 0) != 0) return false;
  if (name) *name = kind.substr(5);
  return true;
}

Problem makeExample51(const ControllerSpec& spec) {
  Problem p;
  p.environment = example51();
  const Vec origin = Vec::Zero(2);
  Vec e1 = Vec::Zero(2);
  e1[0] = 1.0;
  p.boundary = std::make_shared<HyperplaneBoundary>(origin, e1);
  std::vector<std::shared_ptr<const LyapunovFunction>> v;
  for (const Vec& a : p.environment.targets) v.push_back(std::make_shared<QuadraticLyapunov>(a));
  if (spec.kind == "hybrid") {
    try {
      p.controller = std::make_shared<HybridLyapunovController>(v, spec.hysteresis);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--") + e.what());
    }
  } else if (spec.kind == "switching") {
    p.controller = std::make_shared<SwitchingController>(v[0], v[1], p.boundary);
  } else {
    throw UsageError("--controller: unknown controller '" + spec.kind +
                     "' for example 5.1 (known: hybrid, switching)");
  }
  p.system = std::make_shared<ClosedLoop>(std::make_shared<SingleIntegrator>(2), p.controller);
  return p;
}

std::shared_ptr<const DecisionBoundary> Problem::boundaryFor(const Vec& start) const {
  if (saddles.empty()) return boundary;
  const SaddleBoundary* best = &saddles.front();
  for (const SaddleBoundary& s : saddles)
    if ((s.saddle - start).norm() < (best->saddle - start).norm()) best = &s;
  return best->boundary;
}

Problem makeExample(const std::string& example, const ControllerSpec& spec) {
  if (example == "5.1") return makeExample51(spec);
  throw UsageError("--example: unknown example '" + example + "' (known: 5.1)");
}

}  // namespace hb
