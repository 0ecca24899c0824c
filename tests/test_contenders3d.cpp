// The 3-D branches of the baseline contenders (contenders/*_contender.cpp) on a 3-D ball map
// given as ContenderContext::map / fields (the obstacle field a closed-form sphere field
// here): navigation-function, avoidance-hybrid and ompl:<planner> apply and build 3-D
// controllers (or a 3-D planning context whose plan-and-track trial reaches the target); the
// contenders without a 3-D construction refuse with a reason; non-sphere 3-D maps are refused by
// the sphere-world ones.
#include <gtest/gtest.h>

#include "contenders/contender_registry.hpp"
#include "controllers/cbf_qp_controller.hpp"
#include "controllers/potential_field.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/trial.hpp"
#include "tests/sphere_world3d.hpp"

namespace hb {
namespace {

using namespace hb::test3d;

struct Context3d {
  EnvironmentSpec map = ballMap();
  MapFields fields;
  ContenderContext c;
  Context3d() {
    fields.obstacles = field(map);
    c.map = &map;
    c.fields = &fields;
  }
};

TEST(Contenders3d, SphereWorldContendersBuildControllersThatReachTheTarget) {
  Context3d k;
  for (const std::string name :
       {"navigation-function", "avoidance-hybrid", "cbf-qp", "potential-field"}) {
    const ContenderType& t = ContenderRegistry::global().get(name);
    EXPECT_FALSE(t.applies(k.c)) << name;
    const ContenderBuild b = buildContender(name, ParameterValues{}, k.c);
    ASSERT_TRUE(b.controller) << name;
    const SimulationResult r = run(k.map, b.controller, v3(-3, 0.4, -0.3), 1.0, 60.0);
    EXPECT_EQ(r.outcome, Outcome::kReached) << name;
    EXPECT_GT(r.minTerminalValue[1], 0.0) << name;
  }
}

TEST(Contenders3d, FclPiecesGiveTheClosedFormController) {
  // cbf-qp and potential-field query one FCL ObstacleField per obstacle: on spheres their u
  // equals the controllers' on the closed-form sphere fields.
  Context3d k;
  k.map = ballMap(true);
  const auto cbf = buildContender("cbf-qp", ParameterValues{}, k.c).controller;
  const auto ref =
      std::make_shared<CbfQpController>(k.map.target, pieces(k.map), nullptr, CbfQpParameters{});
  const auto pf = buildContender("potential-field", ParameterValues{}, k.c).controller;
  const auto pfRef =
      makePotentialField(k.map.target, pieces(k.map), field(k.map), PotentialFieldParameters{});
  int n = 0;
  for (double x = -3.5; x <= 3.5; x += 0.5)
    for (double y = -3.5; y <= 3.5; y += 0.7)
      for (double z = -3.5; z <= 3.5; z += 0.9) {
        const Vec q = v3(x, y, z);
        if (field(k.map)->clearance(Eigen::Vector3d(x, y, z)).distance < 0.02) continue;
        Vec a(3), b(3);
        cbf->control(q, 0, a);
        ref->control(q, 0, b);
        EXPECT_LT((a - b).norm(), 1e-8 * (1 + b.norm())) << q.transpose();
        pf->control(q, 0, a);
        pfRef->control(q, 0, b);
        EXPECT_LT((a - b).norm(), 1e-8 * (1 + b.norm())) << q.transpose();
        ++n;
      }
  EXPECT_GT(n, 1000);
}

TEST(Contenders3d, OmplContenderBuildsA3dPlanningContext) {
  Context3d k;
  ParameterValues v;
  v.set("plan_iterations", 2000);
  const ContenderBuild b = buildContender("ompl:RRTConnect", v, k.c);
  ASSERT_TRUE(b.planning);
  EXPECT_EQ(b.planning->dimension(), 3);
  EXPECT_EQ(b.planning->goal, k.map.target);
  EXPECT_FALSE(b.planning->homotopy);
  ControllerSpec cs;
  cs.kind = "ompl:RRTConnect";
  cs.params = v;
  const Problem p = makeMapProblem(k.map, k.fields, cs, VehicleSpec::singleIntegrator(1.0));
  TrialSpec t;
  t.start = v3(-3, 0.1, 0);
  t.noise.kind = "zero";
  t.seed = 5;
  t.simulation.horizon = 60;
  const TrialResult r = runTrial(p, t);
  EXPECT_EQ(r.sim.outcome, Outcome::kReached);
  ASSERT_TRUE(r.plan);
  EXPECT_EQ(r.plan->status, "exact");
}

TEST(Contenders3d, ContendersWithoutA3dConstructionRefuseWithAReason) {
  Context3d k;
  const auto why = ContenderRegistry::global().get("ompl-control:RRT").applies(k.c);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("3-D"), std::string::npos);
  SolidSpec box = sphere("crate", Eigen::Vector3d(-2.5, 2.5, 0), 0.3);
  box.kind = SolidKind::kBox;
  box.halfExtents = Eigen::Vector3d::Constant(0.3);
  k.map.solids.push_back(box);
  for (const std::string name : {"navigation-function", "avoidance-hybrid"}) {
    const auto r = ContenderRegistry::global().get(name).applies(k.c);
    ASSERT_TRUE(r) << name;
    EXPECT_NE(r->find("'crate' is not a sphere"), std::string::npos) << *r;
  }
}

}  // namespace
}  // namespace hb
