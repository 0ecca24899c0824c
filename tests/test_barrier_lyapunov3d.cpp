// The 3-D single barrier V = 1/2|x - x_t|^2 + B(d(x)) of a ball: its critical points found by
// findCriticalPointsNd against an independent computation. By symmetry the saddle lies on the
// target-centre axis behind the ball, where grad V = 0 reduces to the scalar equation
// |c - x_t| + t + B'(t - R) = 0 in the distance t from the centre (solved here by bisection);
// its Hessian has two negative eigenvalues (the plane normal to the axis: the unstable plane)
// and one positive (the axis: the stable curve's tangent). The minimum is the target.
#include "controllers/barrier_lyapunov.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "analysis/critical_points_nd.hpp"
#include "tests/sphere_field3d.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

const Eigen::Vector3d kTarget(0.2, -0.1, 0.3);
const test::Ball kBall{Eigen::Vector3d(2.5, 0.7, -0.4), 0.6};

std::shared_ptr<const BarrierLyapunov> ballBarrier(double width) {
  return std::make_shared<BarrierLyapunov>(
      kTarget, std::make_shared<test::SphereField3d>(std::vector<test::Ball>{kBall}),
      Barrier(width));
}

// The saddle's distance t from the ball's centre along the axis, by bisection.
double axisSaddle(double width) {
  const Barrier b(width);
  const double l = (kBall.center - kTarget).norm();
  auto f = [&](double t) { return l + t + b.derivative(t - kBall.radius); };
  double lo = kBall.radius + 1e-12, hi = kBall.radius + width;
  EXPECT_LT(f(lo), 0.0);
  EXPECT_GT(f(hi), 0.0);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

CriticalPointOptionsNd box() {
  CriticalPointOptionsNd o;
  o.lo = Vec::Constant(3, -2.0);
  o.hi = Vec::Constant(3, 5.0);
  return o;
}

using hb::testing::toVec;

class BallSaddle : public ::testing::TestWithParam<double> {};

TEST_P(BallSaddle, MatchesTheAxisEquation) {
  const double width = GetParam();
  const auto v = ballBarrier(width);
  const auto pts = findCriticalPointsNd(*v, {}, box());
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[0].kind, CriticalKind::kMinimum);
  EXPECT_LT((pts[0].position - toVec(kTarget)).norm(), 1e-8);
  EXPECT_EQ(pts[0].morseIndex(), 0);

  const CriticalPointNd& s = pts[1];
  ASSERT_EQ(s.kind, CriticalKind::kSaddle);
  const Eigen::Vector3d axis = (kBall.center - kTarget).normalized();
  const Eigen::Vector3d expected = kBall.center + axisSaddle(width) * axis;
  EXPECT_LT((s.position - toVec(expected)).norm(), 1e-6);
  ASSERT_EQ(s.morseIndex(), 2);
  const Eigen::MatrixXd u = s.unstableBasis();
  const Eigen::MatrixXd st = s.stableBasis();
  ASSERT_EQ(u.cols(), 2);
  ASSERT_EQ(st.cols(), 1);
  // The unstable plane is the plane normal to the axis; the stable direction is the axis.
  EXPECT_LT((u.transpose() * axis).norm(), 1e-6);
  EXPECT_GT(std::abs(st.col(0).dot(axis)), 1 - 1e-9);
  EXPECT_NEAR(u.col(0).dot(u.col(1)), 0.0, 1e-9);
  // Closed-form eigenvalues: 1 + B'(d)/t twice (the sphere's curvature), 1 + B''(d) once.
  const double t = axisSaddle(width);
  const Barrier b(width);
  const double lambdaPerp = 1.0 + b.derivative(t - kBall.radius) / t;
  EXPECT_NEAR(s.eigenvalues[0], lambdaPerp, 1e-5 * std::abs(lambdaPerp) + 1e-6);
  EXPECT_NEAR(s.eigenvalues[1], lambdaPerp, 1e-5 * std::abs(lambdaPerp) + 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Widths, BallSaddle, ::testing::Values(0.5, 1.0, 1.5));

TEST(BarrierLyapunov, GradientMatchesFiniteDifferences) {
  const auto v = ballBarrier(1.0);
  Vec x(3);
  x << 3.4, 0.9, -0.2;
  Vec g(3);
  v->gradient(x, g);
  for (int i = 0; i < 3; ++i) {
    Vec p = x, m = x;
    p[i] += 1e-6;
    m[i] -= 1e-6;
    EXPECT_NEAR(g[i], (v->value(p) - v->value(m)) / 2e-6, 1e-6);
  }
  EXPECT_TRUE(std::isinf(v->value(toVec(kBall.center))));
  EXPECT_NEAR(v->domainClearance(x),
              (Eigen::Vector3d(3.4, 0.9, -0.2) - kBall.center).norm() - kBall.radius, 1e-12);
}

TEST(BarrierLyapunov, NeedsAField) {
  EXPECT_THROW(BarrierLyapunov(kTarget, nullptr, Barrier(1.0)), std::invalid_argument);
}

}  // namespace
}  // namespace hb
