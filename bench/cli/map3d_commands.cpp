#include "bench/cli/map3d_commands.hpp"

#include <cstdio>
#include <iostream>
#include <utility>
#include <vector>

#include "bench/cli/commands.hpp"
#include "bench/cli/map_summary_text.hpp"
#include "construction/hybrid_construction3d.hpp"
#include "contenders/contender_applicability.hpp"
#include "experiment/env_report3d.hpp"

namespace hb {
namespace {

struct Loaded3d {
  const EnvironmentSpec& env;
  const MapFields& fields;
};

void printCritical3d(const char* label, const std::vector<CriticalPointNd>& points) {
  std::printf("%s: %zu critical point(s)\n", label, points.size());
  for (const CriticalPointNd& c : points) {
    std::printf("  %-10s (%.6f, %.6f, %.6f)  V=%.6g  eig=(%.4g, %.4g, %.4g)", toString(c.kind),
                c.position[0], c.position[1], c.position[2], c.value, c.eigenvalues[0],
                c.eigenvalues[1], c.eigenvalues[2]);
    const Eigen::MatrixXd u = c.unstableBasis();
    if (c.kind == CriticalKind::kSaddle && u.cols() > 0) {
      std::printf("  unstable span");
      for (Eigen::Index k = 0; k < u.cols(); ++k)
        std::printf(" (%.3f, %.3f, %.3f)", u(0, k), u(1, k), u(2, k));
    }
    std::printf("\n");
  }
}

void printReport3d(const Loaded3d& l) {
  printMapSummary(l.env, l.fields);
  printCritical3d("  single-barrier V", l.fields.singleBarrierCriticalNd);
  std::printf("  regions: %zu blocking wall pair(s), one per saddle of V\n",
              l.fields.walls[0].size());
}

}  // namespace

int checkEnv3d(const EnvironmentSpec& env, const MapFields& fields, bool json) {
  const Loaded3d l{env, fields};
  const HybridValidity3d h = checkHybridConstruction3d(l.env, l.fields);
  const auto applies = contenderApplicability(env, fields, h.valid ? "" : h.reasons.front());
  if (json) {
    nlohmann::json j = envJson3d(l.env, l.fields, mapHysteresis(l.env, HysteresisParameters{}));
    j["hybrid"] = {{"valid", h.valid}, {"reasons", h.reasons}};
    for (int q = 0; q < 2; ++q) {
      nlohmann::json m = nlohmann::json::array();
      for (const CriticalPointNd& c : h.critical[static_cast<std::size_t>(q)])
        m.push_back(criticalJson3d(c));
      j["critical_points"]["V_" + std::to_string(q + 1)] = m;
    }
    for (const auto& [name, reason] : applies)
      j["contenders"][name] = reason.empty() ? "applies" : reason;
    std::cout << j.dump(2) << "\n";
  } else {
    printReport3d(l);
    printCritical3d("  V_1", h.critical[0]);
    printCritical3d("  V_2", h.critical[1]);
    std::printf("  hybrid two-region construction (3-D walls): %s\n",
                h.valid ? "valid" : "REFUSED");
    for (const std::string& r : h.reasons) std::printf("    - %s\n", r.c_str());
    std::printf("  contenders:\n");
    for (const auto& [name, reason] : applies)
      std::printf("    %-20s %s\n", name.c_str(),
                  reason.empty() ? "applies" : ("does not apply: " + reason).c_str());
  }
  return h.valid ? 0 : 3;
}

int saddles3d(const MapFields& fields, bool json) {
  if (json) {
    nlohmann::json out = nlohmann::json::array();
    for (const CriticalPointNd& c : fields.singleBarrierCriticalNd)
      out.push_back(criticalJson3d(c));
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  printCritical3d("single-barrier V", fields.singleBarrierCriticalNd);
  return 0;
}

}  // namespace hb
