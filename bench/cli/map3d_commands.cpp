#include "bench/cli/map3d_commands.hpp"

#include <cstdio>
#include <iostream>
#include <utility>
#include <vector>

#include "bench/cli/commands.hpp"
#include "contenders/contender_registry.hpp"
#include "contenders/hybrid_construction3d.hpp"
#include "core/errors.hpp"
#include "environments/environment_loader3d.hpp"
#include "experiment/env_report3d.hpp"

namespace hb {
namespace {

struct Loaded3d {
  EnvironmentSpec3d env;
  MapFields3d fields;
};

Loaded3d load3d(const std::string& file) {
  try {
    Loaded3d l;
    l.env = loadEnvironment3d(file);
    l.fields = buildMapFields3d(l.env);
    return l;
  } catch (const FileError& e) {
    throw UsageError(e.what());
  }
}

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

// Whether each registered contender applies to the map ("" = it does, else the reason).
std::vector<std::pair<std::string, std::string>> applicability3d(const Loaded3d& l) {
  ContenderContext ctx;
  ctx.map3d = &l.env;
  ctx.fields3d = &l.fields;
  ctx.vehicle = l.env.vehicle;
  ctx.targets = {Vec(l.env.target)};
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& t : ContenderRegistry::global().all())
    out.push_back({t->name(), t->applies(ctx).value_or("")});
  return out;
}

void printReport3d(const Loaded3d& l) {
  const EnvironmentSpec3d& e = l.env;
  std::printf("%s (%s), 3-D\n", e.name.c_str(), e.file.c_str());
  std::printf(
      "  workspace [%g, %g] x [%g, %g] x [%g, %g], target (%g, %g, %g), vehicle radius %g, "
      "barrier width %g\n",
      e.boundsLo.x(), e.boundsHi.x(), e.boundsLo.y(), e.boundsHi.y(), e.boundsLo.z(),
      e.boundsHi.z(), e.target.x(), e.target.y(), e.target.z(), e.vehicleRadius,
      l.fields.barrier.width());
  std::printf("  obstacles: %zu\n", e.obstacles.size());
  for (const ObstacleSpec3d& o : e.obstacles)
    std::printf("    %-12s %-8s line %d\n", o.name.c_str(), kindName(o.kind), o.line);
  std::printf("  free space: target clearance %.4g\n",
              l.fields.obstacles->clearance(e.target).distance);
  for (const NamedStart3d& s : e.starts)
    std::printf("    start %-10s (%g, %g, %g) clearance %.4g\n", s.name.c_str(), s.position.x(),
                s.position.y(), s.position.z(), l.fields.obstacles->clearance(s.position).distance);
  printCritical3d("  single-barrier V", l.fields.singleBarrierCritical);
  std::printf("  regions: %zu blocking wall pair(s), one per saddle of V\n",
              l.fields.walls[0].size());
}

}  // namespace

int checkEnv3d(const std::string& file, bool json) {
  const Loaded3d l = load3d(file);
  inputsValidated();
  const HybridValidity3d h = checkHybridConstruction3d(l.env, l.fields);
  const auto applies = applicability3d(l);
  if (json) {
    nlohmann::json j = envJson3d(l.env, l.fields, mapHysteresis3d(l.env, HysteresisParameters{}));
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

int saddles3d(const std::string& file, bool json) {
  const Loaded3d l = load3d(file);
  inputsValidated();
  if (json) {
    nlohmann::json out = nlohmann::json::array();
    for (const CriticalPointNd& c : l.fields.singleBarrierCritical)
      out.push_back(criticalJson3d(c));
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  printCritical3d("single-barrier V", l.fields.singleBarrierCritical);
  return 0;
}

}  // namespace hb
