// findCriticalPointsNd against closed forms in R^3: a product double well (x^2-1)^2 + (y^2-1)^2
// + z^2 has 4 minima, 4 saddles of index 1 and one of index 2 (no maxima in z); a function that
// is +inf on part of the box never reports a point there; results are deterministic.
#include "analysis/critical_points_nd.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hb {
namespace {

class ProductWell final : public LyapunovFunction {
 public:
  explicit ProductWell(double infAbove = std::numeric_limits<double>::infinity())
      : infAbove_(infAbove) {}
  double value(const Vec& x) const override {
    if (x[0] > infAbove_) return std::numeric_limits<double>::infinity();
    return std::pow(x[0] * x[0] - 1, 2) + std::pow(x[1] * x[1] - 1, 2) + x[2] * x[2];
  }
  void gradient(const Vec& x, Vec& g) const override {
    g.resize(3);
    g << 4 * x[0] * (x[0] * x[0] - 1), 4 * x[1] * (x[1] * x[1] - 1), 2 * x[2];
  }

 private:
  double infAbove_;
};

CriticalPointOptionsNd box() {
  CriticalPointOptionsNd o;
  o.lo = Vec::Constant(3, -2.0);
  o.hi = Vec::Constant(3, 2.0);
  o.gridPerAxis = 8;
  return o;
}

int countIndex(const std::vector<CriticalPointNd>& p, CriticalKind k, int index) {
  return static_cast<int>(std::count_if(p.begin(), p.end(), [&](const CriticalPointNd& c) {
    return c.kind == k && c.morseIndex() == index;
  }));
}

TEST(CriticalPointsNd, ProductWellAllNine) {
  const ProductWell v;
  const auto pts = findCriticalPointsNd(v, {}, box());
  ASSERT_EQ(pts.size(), 9u);
  EXPECT_EQ(countIndex(pts, CriticalKind::kMinimum, 0), 4);
  EXPECT_EQ(countIndex(pts, CriticalKind::kSaddle, 1), 4);
  EXPECT_EQ(countIndex(pts, CriticalKind::kSaddle, 2), 1);
  for (const auto& p : pts) {
    EXPECT_LT(p.gradientNorm, 1e-9);
    for (int i = 0; i < 2; ++i) {
      const double a = std::abs(p.position[i]);
      EXPECT_TRUE(std::abs(a) < 1e-9 || std::abs(a - 1) < 1e-9) << p.position.transpose();
    }
    EXPECT_LT(std::abs(p.position[2]), 1e-9);
    // The bases split R^3 and are orthonormal.
    const Eigen::MatrixXd u = p.unstableBasis(), s = p.stableBasis();
    EXPECT_EQ(u.cols() + s.cols(), 3);
    if (u.cols() > 0 && s.cols() > 0) {
      EXPECT_LT((u.transpose() * s).norm(), 1e-9);
    }
  }
  // The index-2 saddle at the origin: unstable plane = the x-y plane.
  const auto origin = std::find_if(pts.begin(), pts.end(),
                                   [](const CriticalPointNd& p) { return p.morseIndex() == 2; });
  ASSERT_NE(origin, pts.end());
  EXPECT_NEAR(std::abs(origin->stableBasis()(2, 0)), 1.0, 1e-9);
}

TEST(CriticalPointsNd, NeverWhereVIsInfiniteOrOutsideTheDomain) {
  const ProductWell v(0.5);
  const auto pts = findCriticalPointsNd(
      v, [](const Vec& x) { return x[1] < 0.5; }, box());
  // Only x in {-1, 0}, y in {-1, 0}.
  EXPECT_EQ(pts.size(), 4u);
  for (const auto& p : pts) {
    EXPECT_LE(p.position[0], 0.5);
    EXPECT_LT(p.position[1], 0.5);
  }
}

TEST(CriticalPointsNd, Deterministic) {
  const ProductWell v;
  const auto a = findCriticalPointsNd(v, {}, box());
  const auto b = findCriticalPointsNd(v, {}, box());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].position, b[i].position);
}

TEST(CriticalPointsNd, RejectsBadBoxes) {
  const ProductWell v;
  CriticalPointOptionsNd o = box();
  o.hi[1] = -3;
  EXPECT_THROW(findCriticalPointsNd(v, {}, o), std::invalid_argument);
  o = box();
  o.lo = Vec();
  o.hi = Vec();
  EXPECT_THROW(findCriticalPointsNd(v, {}, o), std::invalid_argument);
  o = box();
  o.gridPerAxis = 1000;
  EXPECT_THROW(findCriticalPointsNd(v, {}, o), std::invalid_argument);
}

}  // namespace
}  // namespace hb
