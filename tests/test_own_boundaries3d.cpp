// Each pure feedback attacked at its own decision boundaries on 3-D maps
// (experiment/own_saddles.hpp, analysis/equilibria_nd.hpp): Theorem 2.6 in R^3. From its own
// saddle the separatrix adversary (within the plane across the saddle's stable curve) at
// eps = 1e-3 makes the contender fail for the whole horizon, while a start 1 cm across reaches
// the target without noise. The single barrier's own saddle is its V's, with the same plane.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <string>
#include <vector>

#include "construction/map_fields.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/own_saddles.hpp"
#include "experiment/saddle_starts.hpp"
#include "experiment/trial.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

struct Case3d {
  const char* map;
  const char* contender;
  std::vector<std::pair<const char*, double>> params;
};

Problem problemOf(const Case3d& c) {
  return hb::testing::shippedMapProblem(c.map, c.contender, c.params,
                                        VehicleSpec::singleIntegrator(2.0));
}

TrialResult attack(const Problem& p, const Vec& z0, const char* noise, double eps, double horizon) {
  return hb::testing::trialFrom(p, z0, noise, eps, horizon);
}

const std::vector<Case3d>& cases() {
  static const std::vector<Case3d> all = {
      {"ball_ex52_3d", "single-barrier", {}},
      {"ball_ex52_3d", "cbf-qp", {{"alpha", 1}, {"k", 1}}},
      {"ball_ex52_3d", "potential-field", {}},
      {"sphere_forest_3d", "navigation-function", {}},
      {"sphere_forest_3d", "potential-field", {}},
  };
  return all;
}

TEST(OwnBoundaries3d, EveryPureFeedbackIsHeldAtItsOwnSaddleByNoiseOf1e3) {
  for (const Case3d& c : cases()) {
    SCOPED_TRACE(std::string(c.contender) + " on " + c.map);
    const Problem p = problemOf(c);
    ASSERT_FALSE(p.attackSaddles.empty());
    const Problem::SaddleBoundary& s = p.attackSaddles.front();
    ASSERT_EQ(s.unstable.cols(), 2);  // a ball's saddle: the plane across its stable curve
    // The saddle (or its start point) and 1 cm along its stable curve (_s1, _s-1), which the
    // adversary holds; 1 cm across it (_u1), which leaves without noise.
    for (const NamedPoint& z : saddleStarts({s}, 0.01, 1)) {
      if (z.name.find("_u1") != std::string::npos) {
        EXPECT_EQ(attack(p, z.x, "zero", 0, 20).sim.outcome, Outcome::kReached) << z.name;
        continue;
      }
      if (z.name.find("_u") != std::string::npos || z.name.find("_v") != std::string::npos)
        continue;
      const TrialResult r = attack(p, z.x, "separatrix", 1e-3, 10);
      if (r.sim.outcome == Outcome::kCollision) continue;  // pushed into the obstacle
      EXPECT_EQ(r.sim.outcome, Outcome::kTimeout) << z.name;
      EXPECT_GE(r.sim.t, 10 - 1e-9) << z.name;
    }
  }
}

TEST(OwnBoundaries3d, TheSingleBarriersOwnSaddleIsItsVsWithTheSamePlane) {
  const Problem p = problemOf(cases()[0]);
  ASSERT_EQ(p.attackSaddles.size(), p.saddles.size());
  for (std::size_t i = 0; i < p.saddles.size(); ++i) {
    const auto& own = p.attackSaddles[i];
    const auto& v = p.saddles[i];
    EXPECT_LT((own.saddle - v.saddle).norm(), 1e-6);
    // The planes agree: projecting V's basis onto the own one loses nothing.
    const Eigen::MatrixXd proj = own.unstable * own.unstable.transpose() * v.unstable;
    EXPECT_LT((proj - v.unstable).norm(), 1e-5);
  }
}

// The own-saddle seeding (an 8^3 grid, 50 random seeds and a cloud at each V saddle) finds every
// saddle a fine search (a 16^3 grid and 200 random seeds, the V search's, without hints) finds.
TEST(OwnBoundaries3d, TheSeededSearchFindsTheFineSearchsSaddles) {
  for (const char* map : {"ball_ex52_3d", "sphere_forest_3d"})
    for (const Case3d& c : {Case3d{map, "single-barrier", {}}, Case3d{map, "potential-field", {}},
                            Case3d{map, "cbf-qp", {{"alpha", 1}, {"k", 1}}}}) {
      SCOPED_TRACE(std::string(c.contender) + " on " + c.map);
      const Problem p = problemOf(c);
      const MapFields fields = buildMapFields(*p.contenderMap);
      const auto fine =
          ownSaddles(*p.workspaceController, *p.contenderMap, *fields.obstacles, {}, 16, 200);
      EXPECT_GE(p.attackSaddles.size(), fine.size());
      for (const auto& f : fine) {
        double nearest = 1e9;
        for (const auto& s : p.attackSaddles)
          nearest = std::min(nearest, (s.saddle - f.saddle).norm());
        EXPECT_LT(nearest, 1e-6) << f.saddle.transpose();
      }
    }
}

}  // namespace
}  // namespace hb
