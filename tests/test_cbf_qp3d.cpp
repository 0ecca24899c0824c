// The 3-D CBF-QP safety filter (controllers/cbf_qp_controller3d.hpp) against a closed-form
// sphere field: every constraint satisfied by the QP's answer, the answer equal to the closed
// form with one active constraint and to the unpruned QP everywhere, the ball map's target
// reached from generic starts with positive clearance and within the speed bound, validation.
#include "controllers/cbf_qp_controller3d.hpp"

#include <gtest/gtest.h>

#include <random>

#include "tests/sphere_world3d.hpp"

namespace hb {
namespace {

using namespace hb::test3d;

std::shared_ptr<const CbfQpController3d> make(const EnvironmentSpec3d& e, double alpha = 1.0,
                                              double k = 1.0) {
  CbfQp3dParameters p;
  p.alpha = alpha;
  p.k = k;
  return std::make_shared<CbfQpController3d>(e.target, pieces(e), p);
}

TEST(CbfQp3d, AnswerSatisfiesEveryConstraintAndEqualsTheUnprunedQp) {
  const EnvironmentSpec3d e = ballMap(true);
  const auto f = pieces(e);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-4, 4);
  int checked = 0, active = 0;
  for (const double alpha : {0.5, 1.0, 4.0}) {
    const auto c = make(e, alpha, 1.5);
    for (int n = 0; n < 400; ++n) {
      const Eigen::Vector3d y(u(rng), u(rng), u(rng));
      if (field(e)->clearance(y).distance <= 0) continue;
      const CbfQp3dStep s = c->step(y);
      ASSERT_EQ(s.outcome, CbfQpOutcome::kFiltered);
      for (const ObstaclePiece3d& p : f) {
        const Clearance h = p.field->clearance(y);
        EXPECT_GE(h.gradient.dot(s.u), -alpha * h.distance - 1e-9) << y.transpose();
      }
      const CbfQp3dStep full = c->stepUnpruned(y);
      EXPECT_LT((full.u - s.u).norm(), 1e-9) << y.transpose();
      EXPECT_LE(s.queried, full.queried);
      active += s.activeCount > 0;
      ++checked;
    }
  }
  EXPECT_GT(checked, 800);
  EXPECT_GT(active, 20);  // the constraints did bind somewhere
}

TEST(CbfQp3d, OneActiveConstraintIsTheProjectionOntoItsHalfSpace) {
  const EnvironmentSpec3d e = ballMap();
  const auto c = make(e, 2.0, 1.0);
  const Eigen::Vector3d y(-1.5, 0.4, 0.3);  // behind the ball: u_nom points into it
  const Eigen::Vector3d n = y.normalized();
  const double h = y.norm() - 1.1;
  const Eigen::Vector3d un = -(y - e.target);
  ASSERT_LT(n.dot(un), -2.0 * h);  // violated by u_nom
  const Eigen::Vector3d expected = un + (-2.0 * h - n.dot(un)) * n;
  const CbfQp3dStep s = c->step(y);
  EXPECT_EQ(s.activeCount, 1);
  EXPECT_LT((s.u - expected).norm(), 1e-12);
}

TEST(CbfQp3d, ReachesTheTargetFromGenericStartsSafelyWithinTheSpeedBound) {
  for (const bool forest : {false, true}) {
    const EnvironmentSpec3d e = ballMap(forest);
    const auto c = make(e);
    for (const Vec& x0 : genericStarts()) {
      if (field(e)->clearance(Eigen::Vector3d(x0[0], x0[1], x0[2])).distance <= 0.05) continue;
      const SimulationResult r = run(e, c, x0, 0.8, 120.0);
      EXPECT_EQ(r.outcome, Outcome::kReached) << x0.transpose() << " forest " << forest;
      EXPECT_GT(r.minTerminalValue[1], 0.0);  // least clearance along the arc
      EXPECT_LE(maxArcSpeed(r), 0.8 * (1 + 1e-6));
    }
  }
}

TEST(CbfQp3d, InsideAnObstacleItDrivesOut) {
  const EnvironmentSpec3d e = ballMap();
  const auto c = make(e, 1.0);
  const Eigen::Vector3d y(0, 0.9, 0);  // 0.2 m deep in the grown ball
  const CbfQp3dStep s = c->step(y);
  EXPECT_EQ(s.outcome, CbfQpOutcome::kFiltered);
  EXPECT_GE(s.u.y(), 0.2 - 1e-12);  // outward speed >= alpha * depth
}

TEST(CbfQp3d, ValidationNamesTheField) {
  CbfQp3dParameters p;
  p.alpha = -1;
  EXPECT_THROW(validate(p), std::invalid_argument);
  try {
    validate(p);
  } catch (const std::invalid_argument& ex) {
    EXPECT_EQ(std::string(ex.what()).rfind("alpha: ", 0), 0u);
  }
  p = {};
  p.k = 0;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = {};
  p.escapeSpeed = -1;
  EXPECT_THROW(validate(p), std::invalid_argument);
}

}  // namespace
}  // namespace hb
