// findEquilibriaNd (analysis/equilibria_nd.hpp) against closed forms in R^3: a linear saddle
// field with a non-normal Jacobian (its stable subspace and the complement across it, not the
// eigenvectors of J + J^T), a field with two stable nodes and a saddle between them, a focus,
// and a field with a kink through its zero, which is reported as nonsmooth, never classified.
#include "analysis/equilibria_nd.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "tests/test_support.hpp"

namespace hb {
namespace {

using hb::testing::v3;

EquilibriumOptionsNd box(double r) {
  EquilibriumOptionsNd o;
  o.lo = v3(-r, -r, -r);
  o.hi = v3(r, r, r);
  return o;
}

// A = [[2, 1, 0], [0, -1, 1], [0, 0, -3]] about c: unstable e1; stable subspace span{(1, -3, 0),
// (1, -4, 5)} (the eigenvectors of -1 and -3), which is not orthogonal to e1.
TEST(EquilibriaNd, ALinearSaddleHasItsStableSubspaceAndTheComplementAcrossIt) {
  Eigen::Matrix3d a;
  a << 2, 1, 0, 0, -1, 1, 0, 0, -3;
  const Vec c = v3(0.3, -0.2, 0.1);
  const FieldNd u = [&](const Vec& y, Vec& out) {
    out = Vec(a * Eigen::Vector3d(y - c));
    return true;
  };
  const auto found = findEquilibriaNd(u, {}, box(1.0));
  ASSERT_EQ(found.size(), 1u);
  const EquilibriumNd& e = found.front();
  EXPECT_EQ(e.kind, EquilibriumKind::kSaddle);
  EXPECT_LT((e.position - c).norm(), 1e-9);
  EXPECT_NEAR(e.eigenvalues[0].real(), -3, 1e-6);
  EXPECT_NEAR(e.eigenvalues[1].real(), -1, 1e-6);
  EXPECT_NEAR(e.eigenvalues[2].real(), 2, 1e-6);
  ASSERT_EQ(e.stableBasis.cols(), 2);
  ASSERT_EQ(e.unstableCount(), 1);
  for (const Eigen::Vector3d& s : {Eigen::Vector3d(1, -3, 0), Eigen::Vector3d(1, -4, 5)}) {
    const Eigen::Vector3d in = e.stableBasis * (e.stableBasis.transpose() * s);
    EXPECT_LT((in - s).norm(), 1e-6 * s.norm());                        // in the stable subspace
    EXPECT_LT(std::abs(e.acrossBasis.col(0).dot(s)), 1e-6 * s.norm());  // normal to it
  }
  // The complement is the left eigenvector of the unstable eigenvalue: w^T A = 2 w^T.
  const Eigen::Vector3d w = e.acrossBasis.col(0);
  EXPECT_LT((a.transpose() * w - 2 * w).norm(), 1e-6);
}

// u = -grad of (x^2 - 1)^2 / 4 + y^2 / 2 + z^2 / 2: stable nodes at x = +-1, a saddle at 0.
TEST(EquilibriaNd, TwoNodesAndTheSaddleBetweenThem) {
  const FieldNd u = [](const Vec& y, Vec& out) {
    out = v3(-(y[0] * y[0] - 1) * y[0], -y[1], -y[2]);
    return true;
  };
  const auto found = findEquilibriaNd(u, {}, box(2.0));
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].kind, EquilibriumKind::kStableNode);
  EXPECT_EQ(found[1].kind, EquilibriumKind::kStableNode);
  EXPECT_EQ(found[2].kind, EquilibriumKind::kSaddle);
  EXPECT_NEAR(found[0].position[0], -1, 1e-9);
  EXPECT_NEAR(found[1].position[0], 1, 1e-9);
  EXPECT_LT(found[2].position.norm(), 1e-9);
  EXPECT_NEAR(std::abs(found[2].acrossBasis(0, 0)), 1, 1e-9);
  EXPECT_EQ(found[0].unstableCount(), 0);
}

TEST(EquilibriaNd, AFocusAndADomainThatExcludesIt) {
  const FieldNd u = [](const Vec& y, Vec& out) {
    out = v3(-y[0] + 2 * y[1], -2 * y[0] - y[1], -0.5 * y[2]);
    return true;
  };
  const auto found = findEquilibriaNd(u, {}, box(1.0));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].kind, EquilibriumKind::kStableFocus);
  EXPECT_EQ(found[0].stableBasis.cols(), 3);
  const DomainNd away = [](const Vec& y) { return y.norm() > 0.1; };
  EXPECT_TRUE(findEquilibriaNd(u, away, box(1.0)).empty());
}

// u = (-|x| - x / 2 ... ): a kink through the zero, u1 = -x - |x| / 2 + ..., so the one-sided
// Jacobians differ at the origin (-1.5 and -0.5 along x).
TEST(EquilibriaNd, AKinkThroughTheZeroIsNonsmooth) {
  const FieldNd u = [](const Vec& y, Vec& out) {
    out = v3(-y[0] - 0.5 * std::abs(y[0]), y[1], -y[2]);
    return true;
  };
  const auto found = findEquilibriaNd(u, {}, box(1.0));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].kind, EquilibriumKind::kNonsmooth);
  EXPECT_EQ(found[0].stableBasis.cols(), 0);
  EXPECT_GT(found[0].kinkRatio, 1e-3);
}

TEST(EquilibriaNd, RefusesABadBox) {
  const FieldNd u = [](const Vec& y, Vec& out) {
    out = y;
    return true;
  };
  EquilibriumOptionsNd o = box(1.0);
  o.hi[1] = -2;
  EXPECT_THROW(findEquilibriaNd(u, {}, o), std::invalid_argument);
  o = box(1.0);
  o.jacobianStep = 0;
  EXPECT_THROW(findEquilibriaNd(u, {}, o), std::invalid_argument);
}

}  // namespace
}  // namespace hb
