// Robustness margins against closed forms: Apollonius circles for Example 5.1 (and other mu,
// lambda, gamma), elementary geometry for distanceBetweenZeroSets.
#include "analysis/robustness_margins.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "controllers/hybrid_lyapunov_controller.hpp"
#include "controllers/lyapunov_function.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {
using hb::testing::v2;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Box box(double lo, double hi) {
  return Box{v2(lo, lo), v2(hi, hi)};
}

MarginOptions options(const Box& region, double resolution = 2e-3) {
  MarginOptions o;
  o.region = region;
  o.resolution = resolution;
  return o;
}

// Fields whose zero set is a circle: one in distance units, one in squared units (so that the
// refinement cannot rely on a unit gradient).
ScalarField circle(const Vec& c, double r) {
  return [c, r](const Vec& x) { return (x - c).norm() - r; };
}
ScalarField squaredCircle(const Vec& c, double r) {
  return [c, r](const Vec& x) { return (x - c).squaredNorm() - r * r; };
}
// n . x - c with |n| = 1.
ScalarField line(const Vec& n, double c) {
  return [n, c](const Vec& x) { return n.dot(x) - c; };
}

// ---------------------------------------------------------------------------------------------
// Example 5.1: V_q = |x - A_q|^2, A_1 = (-1, 0), A_2 = (1, 0) (modes 0 and 1 here).

std::shared_ptr<HybridLyapunovController> example51Controller(double mu, double lambda,
                                                              double gamma = 0.5) {
  const MultiTargetEnvironment env = example51();
  std::vector<std::shared_ptr<const LyapunovFunction>> v;
  for (const Vec& a : env.targets) v.push_back(std::make_shared<QuadraticLyapunov>(a));
  return std::make_shared<HybridLyapunovController>(v, HysteresisParameters{mu, lambda, gamma});
}

// {x : |x - A_1|^2 = c |x - A_2|^2}, c > 1: a circle on the A_2 side of the x_2 axis.
struct Apollonius {
  double centre, radius;
  double nearEnd() const { return centre - radius; }  // its point closest to the x_2 axis
};
Apollonius apollonius(double c) {
  return {(c + 1) / (c - 1), 2 * std::sqrt(c) / (c - 1)};
}

struct Expected {
  Apollonius flow, jump;  // the boundaries of C_c^1 (c = mu) and D_c^1 (c = mu - lambda)
  double existence, jump12;
};

Expected closedForm(double mu, double lambda, double gamma) {
  Expected e{apollonius(mu), apollonius(mu - lambda), 0, 0};
  // The formulas hold for nested circles and a gamma-disk around A_1 inside C_c^1.
  EXPECT_GT(e.jump.radius, e.flow.radius + std::abs(e.jump.centre - e.flow.centre));
  EXPECT_LT(-1 + std::sqrt(gamma), e.flow.nearEnd());
  e.existence = e.jump.radius - e.flow.radius - std::abs(e.jump.centre - e.flow.centre);
  e.jump12 = 2 * e.jump.nearEnd();  // the mode-2 circle is the mirror image
  return e;
}

void expectOnBoundaries(const BoundaryDistance& d, const ScalarField& fa, const ScalarField& fb) {
  ASSERT_EQ(d.a.size(), 2);
  ASSERT_EQ(d.b.size(), 2);
  EXPECT_LT(std::abs(fa(d.a)), 1e-8);
  EXPECT_LT(std::abs(fb(d.b)), 1e-8);
  EXPECT_NEAR((d.a - d.b).norm(), d.distance, 1e-12);
}

struct Hysteresis {
  double mu, lambda;
};

class Example51Margins : public ::testing::TestWithParam<Hysteresis> {};

TEST_P(Example51Margins, MatchApolloniusCircles) {
  const auto [mu, lambda] = GetParam();
  const auto c = example51Controller(mu, lambda);
  const Expected e = closedForm(mu, lambda, 0.5);
  // Off-centre so that no grid line runs along the x_1 axis, where the closest points are: the
  // traced crossings alone would then be exact.
  const Box region{v2(-2.9871, -3.0123), v2(3.0217, 2.9734)};
  const RobustnessMargins m = computeMargins(*c, options(region));

  EXPECT_NEAR(m.existence.distance, e.existence, 1e-7);
  EXPECT_NEAR(m.jump.distance, e.jump12, 1e-7);
  ASSERT_EQ(m.existencePerMode.size(), 2u);
  ASSERT_EQ(m.jumpPerPair.size(), 1u);
  for (int q = 0; q < 2; ++q) {
    const BoundaryDistance& d = m.existencePerMode[q];
    EXPECT_EQ(d.modeA, q);
    EXPECT_EQ(d.modeB, q);
    EXPECT_NEAR(d.distance, e.existence, 1e-7);  // the two modes are mirror images
    auto hc = [&](const Vec& y) { return c->flowSetValue(y, q); };
    auto hd = [&](const Vec& y) { return c->jumpSetValue(y, q); };
    expectOnBoundaries(d, hc, hd);
    // Nested circles are closest on their common axis, on the side towards the x_2 axis.
    const double side = q == 0 ? 1.0 : -1.0;
    EXPECT_NEAR((d.a - v2(side * e.flow.nearEnd(), 0)).norm(), 0, 1e-4);
    EXPECT_NEAR((d.b - v2(side * e.jump.nearEnd(), 0)).norm(), 0, 1e-4);
  }
  const BoundaryDistance& j = m.jumpPerPair[0];
  EXPECT_EQ(j.modeA, 0);
  EXPECT_EQ(j.modeB, 1);
  EXPECT_EQ(m.jump.distance, j.distance);
  expectOnBoundaries(
      j, [&](const Vec& y) { return c->jumpSetValue(y, 0); },
      [&](const Vec& y) { return c->jumpSetValue(y, 1); });
  EXPECT_NEAR((j.a - v2(e.jump.nearEnd(), 0)).norm(), 0, 1e-4);
  EXPECT_NEAR((j.b - v2(-e.jump.nearEnd(), 0)).norm(), 0, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(MuLambda, Example51Margins,
                         ::testing::Values(Hysteresis{2.0, 0.7}, Hysteresis{1.5, 0.2},
                                           Hysteresis{3.0, 1.0}, Hysteresis{1.2, 0.1}));

TEST(Example51, PaperParametersGiveTheClosedFormValues) {
  // Spelled out once: mu = 2 gives R_C = sqrt(8), centre 3; mu - lambda = 1.3 gives the D circle.
  const Expected e = closedForm(2.0, 0.7, 0.5);
  EXPECT_NEAR(e.existence, 0.1060757, 1e-7);
  EXPECT_NEAR(e.jump12, 0.1309943, 1e-7);
  const RobustnessMargins m =
      computeMargins(*example51Controller(2.0, 0.7), options(example51().region));
  EXPECT_NEAR(m.existence.distance, e.existence, 1e-8);
  EXPECT_NEAR(m.jump.distance, e.jump12, 1e-8);
}

TEST(Example51, LargeGammaMovesTheExistenceMarginToTheKinkOfTheFlowSet) {
  // With sqrt(gamma) = 1.2 the gamma-disk around A_1 swallows the point of the C circle closest
  // to the D circle, so the boundary of C_c^1 = {V_1 <= 2 V_2} u {V_1 <= gamma} has a corner where
  // the two circles meet, and the margin is attained there: R_D - |corner - centre_D|.
  const double mu = 2.0, lambda = 0.7, r = 1.2;
  const Apollonius cc = apollonius(mu), cd = apollonius(mu - lambda);
  ASSERT_GT(-1 + r, cc.nearEnd());
  const double sep = cc.centre + 1;  // from A_1 to the C circle's centre
  const double along = (sep * sep + r * r - cc.radius * cc.radius) / (2 * sep);
  const Vec corner = v2(-1 + along, std::sqrt(r * r - along * along));
  const double expected = cd.radius - std::hypot(cd.centre - corner(0), corner(1));

  const auto c = example51Controller(mu, lambda, r * r);
  const RobustnessMargins m = computeMargins(*c, options(example51().region));
  EXPECT_GT(expected, closedForm(mu, lambda, 0.5).existence);
  EXPECT_NEAR(m.existence.distance, expected, 1e-7);
  const BoundaryDistance& d = m.existence;
  expectOnBoundaries(
      d, [&](const Vec& y) { return c->flowSetValue(y, d.modeA); },
      [&](const Vec& y) { return c->jumpSetValue(y, d.modeA); });
  const double side = d.modeA == 0 ? 1.0 : -1.0;  // mirror for mode 2
  EXPECT_NEAR(side * d.a(0), corner(0), 1e-5);
  EXPECT_NEAR(std::abs(d.a(1)), corner(1), 1e-5);
  // gamma does not enter D_c.
  EXPECT_NEAR(m.jump.distance, closedForm(mu, lambda, 0.5).jump12, 1e-7);
}

TEST(ComputeMargins, ThreeModesReportEveryModeAndPair) {
  std::vector<std::shared_ptr<const LyapunovFunction>> v;
  for (const Vec& a : {v2(-1, 0), v2(1, 0), v2(0, 1.5)})
    v.push_back(std::make_shared<QuadraticLyapunov>(a));
  const HybridLyapunovController c(v, HysteresisParameters{2.0, 0.7, 0.3});
  const MarginOptions o = options(box(-3, 3), 4e-3);
  const RobustnessMargins m = computeMargins(c, o);
  ASSERT_EQ(m.existencePerMode.size(), 3u);
  ASSERT_EQ(m.jumpPerPair.size(), 3u);
  const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  double least = kInf;
  for (int k = 0; k < 3; ++k) {
    const BoundaryDistance& d = m.jumpPerPair[k];
    EXPECT_EQ(d.modeA, pairs[k][0]);
    EXPECT_EQ(d.modeB, pairs[k][1]);
    ASSERT_TRUE(std::isfinite(d.distance));
    // The same number as the generic routine on the same two fields.
    const BoundaryDistance g =
        distanceBetweenZeroSets([&](const Vec& y) { return c.jumpSetValue(y, pairs[k][0]); },
                                [&](const Vec& y) { return c.jumpSetValue(y, pairs[k][1]); }, o);
    EXPECT_NEAR(d.distance, g.distance, 1e-9);
    least = std::min(least, d.distance);
  }
  EXPECT_EQ(m.jump.distance, least);
  least = kInf;
  for (int q = 0; q < 3; ++q) {
    EXPECT_EQ(m.existencePerMode[q].modeA, q);
    least = std::min(least, m.existencePerMode[q].distance);
  }
  EXPECT_EQ(m.existence.distance, least);
}

TEST(ComputeMargins, RejectsOneModeAndNonPlanarRegions) {
  std::vector<std::shared_ptr<const LyapunovFunction>> one{
      std::make_shared<QuadraticLyapunov>(v2(0, 0))};
  const HybridLyapunovController single(one, HysteresisParameters{});
  EXPECT_THROW(computeMargins(single, options(box(-1, 1))), std::invalid_argument);

  const auto c = example51Controller(2.0, 0.7);
  Vec lo(3), hi(3);
  lo << -1, -1, -1;
  hi << 1, 1, 1;
  EXPECT_THROW(computeMargins(*c, options(Box{lo, hi})), std::invalid_argument);
  EXPECT_THROW(computeMargins(*c, options(box(1, -1))), std::invalid_argument);
  EXPECT_THROW(computeMargins(*c, options(box(-1, 1), 0.0)), std::invalid_argument);
  EXPECT_THROW(computeMargins(*c, options(box(-1, 1), kNaN)), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// distanceBetweenZeroSets on elementary geometry.

TEST(DistanceBetweenZeroSets, DisjointCircles) {
  const Vec c1 = v2(-1.1, 0.3), c2 = v2(0.9, -0.45);
  const double r1 = 0.7, r2 = 0.8;
  const auto f = squaredCircle(c1, r1), g = circle(c2, r2);
  const BoundaryDistance d = distanceBetweenZeroSets(f, g, options(box(-2.5, 2.5)));
  const Vec u = (c2 - c1).normalized();
  EXPECT_NEAR(d.distance, (c2 - c1).norm() - r1 - r2, 1e-8);
  expectOnBoundaries(d, f, g);
  EXPECT_NEAR((d.a - (c1 + r1 * u)).norm(), 0, 1e-5);
  EXPECT_NEAR((d.b - (c2 - r2 * u)).norm(), 0, 1e-5);
}

TEST(DistanceBetweenZeroSets, NestedCircles) {
  const Vec c1 = v2(0.2, 0.1), c2 = v2(0.35, -0.05);
  const double r1 = 1.5, r2 = 0.6;
  const auto f = circle(c1, r1), g = squaredCircle(c2, r2);
  const BoundaryDistance d = distanceBetweenZeroSets(f, g, options(box(-2, 2)));
  EXPECT_NEAR(d.distance, r1 - r2 - (c2 - c1).norm(), 1e-8);
  expectOnBoundaries(d, f, g);
}

TEST(DistanceBetweenZeroSets, LineAndCircleEitherOrder) {
  const Vec n = v2(0.6, 0.8), centre = v2(-0.4, -0.3);
  const double offset = 1.9, r = 0.9;
  const auto f = line(n, offset), g = circle(centre, r);
  const double expected = offset - n.dot(centre) - r;
  const MarginOptions o = options(box(-2.5, 2.5));
  const BoundaryDistance d = distanceBetweenZeroSets(f, g, o);
  EXPECT_NEAR(d.distance, expected, 1e-8);
  expectOnBoundaries(d, f, g);
  EXPECT_NEAR((d.b - (centre + r * n)).norm(), 0, 1e-5);
  EXPECT_NEAR(distanceBetweenZeroSets(g, f, o).distance, expected, 1e-8);
}

TEST(DistanceBetweenZeroSets, CrossingSetsAreAtDistanceZero) {
  const auto f = line(v2(0.6, -0.8), 0.1), g = circle(v2(0.05, 0.02), 1.1);
  const BoundaryDistance d = distanceBetweenZeroSets(f, g, options(box(-2, 2)));
  EXPECT_LT(d.distance, 1e-7);
  expectOnBoundaries(d, f, g);
}

TEST(DistanceBetweenZeroSets, CornerOfALens) {
  // The intersection of two unit disks centred at o +- (0.5, 0) has corners at o + (0,
  // +-sqrt(3)/2), kinks of max(f_1, f_2): the line y = o_2 + 1.3 is closest to the upper one. (The
  // offset o keeps the corner off the grid lines.)
  const Vec o = v2(0.01234, 0.00567);
  const auto f1 = circle(o + v2(-0.5, 0), 1.0), f2 = circle(o + v2(0.5, 0), 1.0);
  const ScalarField lens = [&](const Vec& x) { return std::max(f1(x), f2(x)); };
  const auto g = line(v2(0, 1), o(1) + 1.3);
  const BoundaryDistance d = distanceBetweenZeroSets(lens, g, options(box(-2, 2)));
  EXPECT_NEAR(d.distance, 1.3 - std::sqrt(0.75), 1e-7);
  expectOnBoundaries(d, lens, g);
  EXPECT_NEAR(d.a(0), o(0), 1e-6);
}

TEST(DistanceBetweenZeroSets, OnlyThePartInsideTheRegionCounts) {
  // Unclipped, the circle touches the line y = 1 at (3.5, 1); inside [-3, 3]^2 only the arc with
  // x <= 3 remains, whose highest point is (3, sqrt(3)/2).
  const auto f = line(v2(0, 1), 1.0), g = circle(v2(3.5, 0), 1.0);
  const BoundaryDistance d = distanceBetweenZeroSets(f, g, options(box(-3, 3)));
  EXPECT_NEAR(d.distance, 1.0 - std::sqrt(0.75), 1e-7);
  expectOnBoundaries(d, f, g);
  EXPECT_NEAR((d.b - v2(3.0, std::sqrt(0.75))).norm(), 0, 1e-6);
}

TEST(DistanceBetweenZeroSets, AZeroSetMissingTheRegionIsInfinitelyFar) {
  const MarginOptions o = options(box(-1, 1));
  const auto g = circle(v2(0, 0), 0.5);
  const ScalarField positive = [](const Vec& x) { return x.squaredNorm() + 1.0; };
  const auto outside = circle(v2(3, 3), 1.0);
  for (const ScalarField& f : {positive, outside}) {
    const BoundaryDistance d = distanceBetweenZeroSets(f, g, o);
    EXPECT_EQ(d.distance, kInf);
    EXPECT_EQ(d.a.size(), 0);
    EXPECT_EQ(d.b.size(), 0);
    EXPECT_EQ(distanceBetweenZeroSets(g, f, o).distance, kInf);
  }
}

TEST(DistanceBetweenZeroSets, NonFiniteValuesAreNotBoundaries) {
  // The circle centred (0.5, 0) of radius 1, defined only for x_1 >= 0. A jump to +-inf or NaN
  // across x_1 = 0 is not a zero: the small circle around (-0.5, 0) is 0.3 from that line but
  // 1 - 0.2 from the arc's ends (0, +-sqrt(3)/2).
  const auto arc = circle(v2(0.5, 0), 1.0);
  const auto g = circle(v2(-0.5, 0), 0.2);
  for (const double outside : {kInf, -kInf, kNaN}) {
    const ScalarField f = [&](const Vec& x) { return x(0) < 0 ? outside : arc(x); };
    const BoundaryDistance d = distanceBetweenZeroSets(f, g, options(box(-2, 2)));
    EXPECT_NEAR(d.distance, 0.8, 1e-5) << "value " << outside;
    expectOnBoundaries(d, f, g);
  }
}

TEST(DistanceBetweenZeroSets, SaddleCellsKeepBothBranches) {
  // (x - a)(y - b) = 0 is two crossing lines; the coarse grid puts the crossing inside a cell.
  // The last two circles are 0.3 and 0.3001 from the two branches (either way round): the
  // rival candidate must be polished too.
  const double a = 0.1234, b = -0.0567;
  const ScalarField cross = [=](const Vec& x) { return (x(0) - a) * (x(1) - b); };
  const MarginOptions o = options(box(-2, 2), 0.05);
  struct Case {
    Vec centre;
    double r;
  };
  for (const Case& c : {Case{v2(1.5, 1.2), 0.4}, Case{v2(0.6, 1.5), 0.4},
                        Case{v2(a + 0.3, b + 0.3001), 0.2}, Case{v2(a + 0.3001, b + 0.3), 0.2}}) {
    const auto g = circle(c.centre, c.r);
    const BoundaryDistance d = distanceBetweenZeroSets(cross, g, o);
    const double expected = std::min(std::abs(c.centre(0) - a), std::abs(c.centre(1) - b)) - c.r;
    EXPECT_NEAR(d.distance, expected, 1e-8) << c.centre.transpose();
    expectOnBoundaries(d, cross, g);
  }
}

TEST(DistanceBetweenZeroSets, RejectsBadOptions) {
  const auto f = circle(v2(0, 0), 0.5), g = circle(v2(0, 0), 0.2);
  Vec lo(1), hi(1);
  lo << -1;
  hi << 1;
  EXPECT_THROW(distanceBetweenZeroSets(f, g, options(Box{lo, hi})), std::invalid_argument);
  EXPECT_THROW(distanceBetweenZeroSets(f, g, options(box(-1, 1), -1e-3)), std::invalid_argument);
  MarginOptions o = options(box(-1, 1));
  o.tolerance = 0.0;
  EXPECT_THROW(distanceBetweenZeroSets(f, g, o), std::invalid_argument);
}

}  // namespace
}  // namespace hb
