#include "bench/cli/map_summary_text.hpp"

#include <cstdio>
#include <string>

#include "experiment/map_json.hpp"  // kindName

namespace hb {
namespace {

// "x, y" or "x, y, z" as %g.
std::string coordinates(const Vec& p) {
  std::string out;
  char buf[32];
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%g", i ? ", " : "", p[i]);
    out += buf;
  }
  return out;
}

// "[lo0, hi0] x [lo1, hi1] ..." as %g.
std::string box(const Vec& lo, const Vec& hi) {
  std::string out;
  char buf[80];
  for (Eigen::Index i = 0; i < lo.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s[%g, %g]", i ? " x " : "", lo[i], hi[i]);
    out += buf;
  }
  return out;
}

}  // namespace

void printMapSummary(const EnvironmentSpec& env, const MapFields& f) {
  std::printf("%s (%s)%s\n", env.name.c_str(), env.file.c_str(),
              env.dimension() == 3 ? ", 3-D" : "");
  std::printf("  workspace %s, target (%s), vehicle radius %g, barrier width %g\n",
              box(env.boundsLo, env.boundsHi).c_str(), coordinates(env.target).c_str(),
              env.vehicleRadius, f.barrier.width());
  std::printf("  obstacles: %zu\n", env.obstacleCount());
  for (const ObstacleSpec& o : env.obstacles)
    std::printf("    %-12s %-8s line %d\n", o.name.c_str(), kindName(o.kind), o.line);
  for (const SolidSpec& o : env.solids)
    std::printf("    %-12s %-8s line %d\n", o.name.c_str(), kindName(o.kind), o.line);
  if (!f.widths.uniform()) {  // close obstacles (environments/README.md, "Close obstacles")
    std::printf("  per-obstacle barrier widths, min(width, gap / 2):");
    for (std::size_t i = 0; i < env.obstacles.size(); ++i)
      std::printf(" %s %.4g", env.obstacles[i].name.c_str(), f.widths.obstacles[i]);
    std::printf("\n");
  }
  std::printf("  free space: target clearance %.4g\n", f.obstacles->clearance(env.target).distance);
  for (const NamedStart& s : env.starts)
    std::printf("    start %-10s (%s) clearance %.4g\n", s.name.c_str(),
                coordinates(s.position).c_str(), f.obstacles->clearance(s.position).distance);
}

void printCritical(const char* label, const std::vector<CriticalPoint>& points) {
  std::printf("%s: %zu critical point(s)\n", label, points.size());
  for (const CriticalPoint& c : points)
    std::printf(
        "  %-10s (%.8f, %.8f)  V=%.6g  eig=(%.5g, %.5g)  stable=(%.4f, %.4f)  "
        "unstable=(%.4f, %.4f)\n",
        toString(c.kind), c.position.x(), c.position.y(), c.value, c.eigenvalues.x(),
        c.eigenvalues.y(), c.stableDirection.x(), c.stableDirection.y(), c.unstableDirection.x(),
        c.unstableDirection.y());
}

}  // namespace hb
