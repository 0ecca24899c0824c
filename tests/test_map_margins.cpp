// Margins of the hybrid controller on a map (analysis/map_margins.hpp, check-env) against an
// independent brute force on paper_ex52: C_c / D_c membership on a fine grid, the boundary as
// the midpoints of grid edges whose ends differ in membership (each within h/2 of the true
// boundary), and the least distance between two such point sets, which must agree with the
// traced-and-polished margin to within the grid spacing h.
#include "analysis/map_margins.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "construction/trap_search.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/env_report.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

using Field = std::function<double(const Point2&)>;

// Midpoints of the grid edges (spacing h over [lo, hi]) where f changes sign between finite,
// non-excluded values.
std::vector<Point2> boundaryPoints(const Field& f, const Point2& lo, const Point2& hi, double h,
                                   const std::function<bool(const Point2&)>& excluded) {
  const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / h));
  const int ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / h));
  std::vector<double> v((nx + 1) * (ny + 1));
  auto node = [&](int i, int j) { return Point2(lo.x() + i * h, lo.y() + j * h); };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const Point2 p = node(i, j);
      v[j * (nx + 1) + i] = excluded(p) ? std::numeric_limits<double>::quiet_NaN() : f(p);
    }
  std::vector<Point2> out;
  auto edge = [&](int i0, int j0, int i1, int j1) {
    const double a = v[j0 * (nx + 1) + i0], b = v[j1 * (nx + 1) + i1];
    if (std::isfinite(a) && std::isfinite(b) && (a <= 0) != (b <= 0))
      out.push_back(0.5 * (node(i0, j0) + node(i1, j1)));
  };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      if (i < nx) edge(i, j, i + 1, j);
      if (j < ny) edge(i, j, i, j + 1);
    }
  return out;
}

struct GridPair {
  double d = std::numeric_limits<double>::infinity();
  Point2 a = Point2::Zero(), b = Point2::Zero();
};

GridPair closest(const std::vector<Point2>& as, const std::vector<Point2>& bs) {
  GridPair best;
  for (const Point2& a : as)
    for (const Point2& b : bs)
      if ((a - b).norm() < best.d) best = {(a - b).norm(), a, b};
  return best;
}

// The least grid distance between the zero sets of f and g in the site, at spacing h, then
// again at h / 10 over the bounding box (grown by 4 h) of every coarse point within 2 h of the
// coarse minimum (ties: two boundaries that run side by side give many). Independent of the
// margin code. Returns the fine distance and writes its spacing.
double bruteForce(const Field& f, const Field& g, const Point2& lo, const Point2& hi, double h,
                  const std::function<bool(const Point2&)>& excluded, double* fineSpacing) {
  const std::vector<Point2> as = boundaryPoints(f, lo, hi, h, excluded);
  const std::vector<Point2> bs = boundaryPoints(g, lo, hi, h, excluded);
  const double best = closest(as, bs).d;
  Point2 blo = hi, bhi = lo;
  for (const Point2& a : as) {
    const GridPair p = closest({a}, bs);
    if (p.d > best + 2 * h) continue;
    blo = blo.cwiseMin(p.a).cwiseMin(p.b);
    bhi = bhi.cwiseMax(p.a).cwiseMax(p.b);
  }
  const Point2 grow(4 * h, 4 * h);
  *fineSpacing = h / 10;
  return closest(boundaryPoints(f, (blo - grow).cwiseMax(lo), (bhi + grow).cwiseMin(hi),
                                *fineSpacing, excluded),
                 boundaryPoints(g, (blo - grow).cwiseMax(lo), (bhi + grow).cwiseMin(hi),
                                *fineSpacing, excluded))
      .d;
}

using hb::testing::toVec;

TEST(MapMargins, PaperEx52AgreesWithAFineGrid) {
  const EnvironmentSpec env = hb::testing::shippedMap("paper_ex52");
  const MapFields fields = buildMapFields(env);
  MapMarginOptions options;
  options.whole = true;
  const std::vector<SiteMargins> margins = mapMargins(env, fields, options);
  ASSERT_EQ(margins.size(), 1u);
  const SiteMargins& m = margins[0];
  ASSERT_EQ(m.modes.size(), 2u);
  ASSERT_GT(m.band, 0.0);
  const BladeHybridController c = mapHybridController(env, fields);
  const Point2 lo(m.site.region.lo[0], m.site.region.lo[1]);
  const Point2 hi(m.site.region.hi[0], m.site.region.hi[1]);
  auto away = [&](const Point2& p) { return fields.obstacles->clearance(p).distance < m.band; };
  const Field d0 = [&](const Point2& p) { return c.jumpSetValue(toVec(p), 0); };
  const Field d1 = [&](const Point2& p) { return c.jumpSetValue(toVec(p), 1); };
  const Field c0 = [&](const Point2& p) { return c.flowSetValue(toVec(p), 0); };
  const double h = 0.01;
  double fine = 0.0;

  // Jump margin outside the band, between D_c^0 and D_c^1.
  ASSERT_TRUE(std::isfinite(m.jumpAway.distance));
  const double jump = bruteForce(d0, d1, lo, hi, h, away, &fine);
  EXPECT_NEAR(jump, m.jumpAway.distance, fine) << "traced " << m.jumpAway.distance;
  EXPECT_GT(m.jumpAway.distance, 0.0);

  // Existence margin outside the band in mode 0, between C_c^0 and D_c^0.
  ASSERT_TRUE(std::isfinite(m.existenceAway.distance));
  const double existence = bruteForce(c0, d0, lo, hi, h, away, &fine);
  // The reported value is the least over both modes, so mode 0's grid value is at least it.
  EXPECT_GE(existence, m.existenceAway.distance - fine);
  if (m.existenceAway.modeA == 0) {
    EXPECT_NEAR(existence, m.existenceAway.distance, fine);
  }

  // Over the whole site the boundaries of D_c^0 and D_c^1 meet at the blades' apex: the traced
  // margin and the grid's are both about 0 (within the grid spacing).
  auto none = [](const Point2&) { return false; };
  const double whole = bruteForce(d0, d1, lo, hi, h, none, &fine);
  EXPECT_NEAR(whole, m.jump.distance, fine);
}

// The rule: one site per saddle, centred on it, with the saddle's own pair first.
TEST(MapMargins, OneSitePerSaddleOnSphereWorld) {
  const EnvironmentSpec env = hb::testing::shippedMap("sphere_world");
  const MapFields fields = buildMapFields(env);
  MapMarginOptions o;
  o.cellsPerSide = 60;  // coarse: this test is about the sites, not the digits
  const std::vector<SiteMargins> margins = mapMargins(env, fields, o);
  ASSERT_EQ(margins.size(), fields.wedges[0].size());
  for (std::size_t k = 0; k < margins.size(); ++k) {
    const SiteMargins& m = margins[k];
    EXPECT_EQ(m.site.pair, static_cast<int>(k));
    EXPECT_EQ(m.modes.size(), std::size_t{1} << (1 + m.site.context.size()));
    EXPECT_LE(m.site.region.lo[0], m.site.saddle.x());
    EXPECT_GE(m.site.region.hi[0], m.site.saddle.x());
    for (const BoundaryDistance& d : m.margins.jumpPerPair) {
      const int flip = d.modeA ^ d.modeB;
      EXPECT_EQ(flip & (flip - 1), 0) << "pairs differ in one bit";
    }
  }
}

}  // namespace
}  // namespace hb
