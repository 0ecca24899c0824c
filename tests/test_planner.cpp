// OMPL planning on the shipped maps: validity of the planned paths (re-checked with FCL at a
// resolution 10x finer than the planner's), determinism per seed (sequential and concurrent),
// bad input and plans that do not exist (outcome no_plan). In R^3 (section "3-D maps", on a
// closed-form sphere field): a valid path from behind the ball to the target (every tracked
// point and the densely sampled segments clear by the margin, inside the bounds, ends at start
// and goal), the same seed giving the same path bit for bit for RRTConnect, RRTstar and
// InformedRRTstar under an iteration budget, and invalid starts named.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/trial.hpp"
#include "planners/ompl_planner.hpp"
#include "planners/start_repair.hpp"
#include "tests/sphere_world3d.hpp"
#include "tests/test_support.hpp"
#include "tests/test_systems.hpp"

namespace fs = std::filesystem;
using namespace hb;

namespace {

struct Map {
  EnvironmentSpec env;
  MapFields fields;
  PlanningContext ctx;
};

Map loadMap(const std::string& file) {
  Map m;
  m.env = loadEnvironment(file);
  m.fields = buildMapFields(m.env);
  m.ctx = makePlanningContext(m.env, m.fields.obstacles);
  return m;
}

std::string mapPath(const std::string& name) {
  return hb::testing::sourcePath("environments/maps/") + name + ".yaml";
}

std::vector<std::string> shippedMaps() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(hb::testing::sourcePath("environments/maps")))
    if (e.path().extension() == ".yaml" && loadEnvironment(e.path().string()).dimension() == 2)
      out.push_back(e.path().string());  // 3-D maps: their own tests
  std::sort(out.begin(), out.end());
  return out;
}

PlannerSpec specFor(const std::string& name, long iterations = 3000) {
  PlannerSpec s;
  s.name = name;
  s.iterationBudget = iterations;
  s.timeBudget = 30.0;  // a cap far above what the iteration budgets need
  return s;
}

// The least FCL clearance along the path, sampled every `step` metres (the test's own sampling).
double recheck(const DistanceField& f, const std::vector<Vec>& path, double step) {
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec a = path[i], b = path[i + 1];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int k = 0; k <= n; ++k)
      best = std::min(best, f.clearance(a + (b - a) * (double(k) / n)).distance);
  }
  return best;
}

void expectValidPlan(const Map& m, const PlannerSpec& spec, const PlanResult& r, const Vec& start,
                     const std::string& what) {
  ASSERT_EQ(r.status, PlanStatus::kExact) << what << ": " << r.failure;
  ASSERT_GE(r.path.size(), 2u) << what;
  EXPECT_EQ(r.path.front(), start) << what;
  EXPECT_LT((r.path.back() - m.env.target).norm(), 1e-6) << what;
  const double step = 0.1 * spec.resolution * m.ctx.extent();
  const double c = recheck(*m.ctx.obstacles, r.path, step);
  EXPECT_GT(c, 0.0) << what << ": the path enters an obstacle";
  EXPECT_NEAR(r.minClearance, c, 1e-9) << what;
  for (const Vec& p : r.path) {
    EXPECT_TRUE((p.array() >= m.ctx.lo.array()).all() && (p.array() <= m.ctx.hi.array()).all())
        << what;
  }
  EXPECT_NEAR(r.pathLength, polylineLength(r.path), 1e-12);
  EXPECT_GE(r.pathLength, (m.env.target - start).norm() - 1e-9);
}

}  // namespace

TEST(PlannerSpec, UnknownPlannerListsTheKnownOnes) {
  PlannerSpec s;
  s.name = "RRTsharp";
  try {
    validate(s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    for (const char* n :
         {"RRTConnect", "RRTstar", "PRMstar", "BITstar", "InformedRRTstar", "FMT", "LazyPRMstar"})
      EXPECT_NE(m.find(n), std::string::npos) << m;
    EXPECT_NE(m.find("RRTsharp"), std::string::npos);
  }
}

TEST(PlannerSpec, RejectsNonPositiveTimeAndBadValues) {
  for (double t : {0.0, -1.0, std::nan("")}) {
    PlannerSpec s;
    s.timeBudget = t;
    EXPECT_THROW(validate(s), std::invalid_argument) << t;
  }
  PlannerSpec s;
  s.objective = "speed";
  EXPECT_THROW(validate(s), std::invalid_argument);
  s = PlannerSpec();
  s.resolution = 0;
  EXPECT_THROW(validate(s), std::invalid_argument);
  s = PlannerSpec();
  s.iterationBudget = -1;
  EXPECT_THROW(validate(s), std::invalid_argument);
}

// RRTConnect from every named start of every shipped map: exact, collision-free at a 10x finer
// resolution than the planner's, and minClearance is what that re-check finds.
TEST(PlannerPaths, RRTConnectPathsAreCollisionFreeOnEveryMap) {
  for (const std::string& file : shippedMaps()) {
    const Map m = loadMap(file);
    const PlannerSpec spec = specFor("RRTConnect");
    int planned = 0;
    for (const NamedStart& s : m.env.starts) {
      if (!isValidPoint(m.ctx, spec, s.position)) continue;
      const PlanResult r = plan(m.ctx, spec, s.position, 11);
      expectValidPlan(m, spec, r, s.position, file + " " + s.name);
      ++planned;
    }
    EXPECT_GT(planned, 0) << file;
  }
}

TEST(PlannerPaths, EveryPlannerGivesValidPathsOnPaperAndForest) {
  for (const char* map : {"paper_ex52", "forest20"}) {
    const Map m = loadMap(mapPath(map));
    const Point2 start = m.env.starts.front().position;
    for (const std::string& name : plannerNames()) {
      for (bool simplify : {true, false}) {
        PlannerSpec spec = specFor(name);
        spec.simplify = simplify;
        const PlanResult r = plan(m.ctx, spec, start, 5);
        expectValidPlan(m, spec, r, start, std::string(map) + " " + name);
        if (!simplify) {
          EXPECT_EQ(r.simplificationTime, 0.0);
        }
        EXPECT_GT(r.numStates, 1);
      }
    }
  }
}

TEST(PlannerPaths, ClearanceObjectiveGivesValidPaths) {
  const Map m = loadMap(mapPath("paper_ex52"));
  PlannerSpec spec = specFor("RRTstar", 1000);
  spec.objective = "clearance";
  const PlanResult r = plan(m.ctx, spec, Point2(0, 0.01), 3);
  expectValidPlan(m, spec, r, Point2(0, 0.01), "clearance objective");
}

namespace {

// The planners whose plans depend only on the seed under an iteration budget. PRM and PRMstar
// are printed but not asserted: OMPL's PRM::solve runs a solution-checking thread that also
// evaluates the termination condition (stealing iterations at times set by a 1 ms sleep) and
// alternates roadmap growth and expansion on a timer. BIT* neither: its ImplicitGraph draws from
// a private RNG seeded by OMPL's process-wide seed sequence, so concurrent plans can swap seeds
// (seen in CI under load; see planners/README.md).
const std::vector<std::string> kReproducible = {"RRTConnect",      "RRT", "RRTstar",
                                                "InformedRRTstar", "FMT", "LazyPRMstar"};

}  // namespace

TEST(PlannerDeterminism, SameSeedSamePathSequentialAndConcurrent) {
  const Map m = loadMap(mapPath("forest20"));
  const Point2 start = m.env.starts[1].position;
  for (const std::string& name : plannerNames()) {
    const PlannerSpec spec = specFor(name, 4000);
    const PlanResult a = plan(m.ctx, spec, start, 42);
    EXPECT_EQ(a.status, PlanStatus::kExact) << name;
    const PlanResult b = plan(m.ctx, spec, start, 42);
    std::array<PlanResult, 3> c;
    {
      std::vector<std::thread> threads;
      for (auto& r : c) threads.emplace_back([&] { r = plan(m.ctx, spec, start, 42); });
      for (auto& t : threads) t.join();
    }
    const bool same =
        a.path == b.path && a.path == c[0].path && a.path == c[1].path && a.path == c[2].path;
    const bool expected =
        std::find(kReproducible.begin(), kReproducible.end(), name) != kReproducible.end();
    std::printf("%-16s reproducible=%d (time cap hit %d) length %.6f\n", name.c_str(), same,
                a.timeCapHit, a.pathLength);
    if (expected) {
      EXPECT_TRUE(same) << name;
      EXPECT_FALSE(a.timeCapHit) << name;
    }
    // A different seed gives another path (sampling planners).
    if (expected && name != "FMT") {
      const PlanResult d = plan(m.ctx, spec, start, 43);
      EXPECT_NE(a.path, d.path) << name;
    }
  }
}

TEST(PlannerDeterminism, TimeCapIsRecorded) {
  const Map m = loadMap(mapPath("forest20"));
  PlannerSpec spec;
  spec.name = "RRTstar";
  spec.iterationBudget = 0;  // time only: an anytime planner runs into its cap
  spec.timeBudget = 0.05;
  const PlanResult r = plan(m.ctx, spec, m.env.starts.front().position, 1);
  EXPECT_TRUE(r.timeCapHit);
  EXPECT_GE(r.planningTime, 0.05);
}

TEST(PlannerNoPlan, InvalidStartOrGoalGiveNoPlanNotACrash) {
  const Map m = loadMap(mapPath("paper_ex52"));
  PlannerSpec spec = specFor("RRTConnect");
  const PlanResult out = plan(m.ctx, spec, Point2(10.0, 0.0), 1);  // 6 m outside the bounds
  EXPECT_EQ(out.status, PlanStatus::kNone);
  EXPECT_EQ(out.failure, "start_invalid");
  spec.startRepair = 0.0;                                        // refuse every invalid start
  const PlanResult r = plan(m.ctx, spec, Point2(1.0, 0.07), 1);  // 0.035 m from the disk
  EXPECT_EQ(r.status, PlanStatus::kNone);
  EXPECT_EQ(r.failure, "start_invalid");
}

// Paper map: the disk of radius 1/(20 sqrt 2) at (1, 0), margin 0.05, extent 5 m (reach 0.1 m).
TEST(PlannerStartRepair, AnInvalidStartMovesAlongTheClearanceGradientToTheMargin) {
  const Map m = loadMap(mapPath("paper_ex52"));
  const PlannerSpec spec = specFor("RRTConnect");
  const double r = 0.035355339059327376, level = spec.clearanceMargin + 1e-6 * m.ctx.extent();
  // Inside the margin, inside the disk, and on the far side of it: each to the margin's level
  // on its own ray from the centre.
  for (const Point2& p : {Point2(1 - r - 0.02, 0), Point2(1.01, 0.01), Point2(1, r + 0.001)}) {
    const std::optional<Vec> q = repairedStart(m.ctx, spec, p);
    ASSERT_TRUE(q) << p.transpose();
    const Point2 dir = (p - Point2(1, 0)).normalized();
    EXPECT_LT((*q - (Point2(1, 0) + (r + level) * dir)).norm(), 1e-9) << p.transpose();
    EXPECT_TRUE(isValidPoint(m.ctx, spec, *q));
  }
  const Point2 valid(0, 0.2), outside(-1.03, 0.5);
  EXPECT_EQ(*repairedStart(m.ctx, spec, valid), Vec(valid));
  EXPECT_EQ(*repairedStart(m.ctx, spec, outside), Vec(Point2(-1, 0.5)));  // onto the bound
  PlannerSpec near = spec;
  near.startRepair = 0.01;  // 0.05 m: not enough from 0.02 m inside the disk (0.105 m to go)
  EXPECT_FALSE(repairedStart(m.ctx, near, Point2(1 - r + 0.02, 0)));
  EXPECT_TRUE(repairedStart(m.ctx, near, Point2(1 - r - 0.02, 0)));  // 0.03 m to go
  EXPECT_FALSE(repairedStart(m.ctx, spec, Point2(1 - r + 0.02, NAN)));
}

TEST(PlannerStartRepair, ThePlanStartsAtTheRepairedPointAndThePathAtTheMeasuredOne) {
  const Map m = loadMap(mapPath("paper_ex52"));
  const PlannerSpec spec = specFor("RRTConnect");
  const Point2 measured(1 - 0.035355339059327376 - 0.02, 0.0);  // 0.03 m inside the margin
  const PlanResult r = plan(m.ctx, spec, measured, 1);
  ASSERT_EQ(r.status, PlanStatus::kExact) << r.failure;
  EXPECT_NEAR(r.startRepair, 0.03 + 1e-6 * m.ctx.extent(), 1e-9);
  EXPECT_EQ(r.path.front(), Vec(measured));
  const Vec repaired = *repairedStart(m.ctx, spec, measured);
  EXPECT_TRUE(std::any_of(r.path.begin(), r.path.end(),
                          [&](const Vec& p) { return (p - repaired).norm() < 1e-12; }));
  EXPECT_NEAR(r.minClearance, 0.02, 1e-9);  // the measured start: the path's least clearance
  EXPECT_LT((r.path.back() - m.env.target).norm(), 1e-6);
}

// Closed loop: a start 0.1 mm outside the margin, under uniform noise of 2 cm. The measured y(0)
// lies inside the margin for some seeds: refused, those trials end at t = 0 as no_plan; repaired,
// every trial reaches the target.
TEST(PlannerStartRepair, NoiseThatMovesTheMeasuredStartIntoTheMarginNoLongerEndsTheTrial) {
  const Map m = loadMap(mapPath("paper_ex52"));
  auto outcomes = [&](double repair, std::vector<double>* moved) {
    ControllerSpec cs;
    cs.kind = "ompl:RRTConnect";
    cs.params.set("plan_iterations", 3000);
    cs.params.set("start_repair", repair);
    const Problem p = makeMapProblem(m.env, m.fields, cs);
    std::vector<Outcome> out;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      TrialSpec t;
      t.start = Point2(1 - 0.035355339059327376 - 0.0501, 0.0);
      t.noise.kind = "uniform";
      t.noise.eps = 0.02;
      t.seed = seed;
      t.simulation.recordArc = false;
      validate(p, t);
      const TrialResult tr = runTrial(p, t);
      out.push_back(tr.sim.outcome);
      if (moved) moved->push_back(tr.plan->startRepair);
    }
    return out;
  };
  std::vector<double> moved;
  const std::vector<Outcome> repaired = outcomes(0.02, &moved), refused = outcomes(0.0, nullptr);
  int inside = 0;
  for (std::size_t k = 0; k < moved.size(); ++k) {
    EXPECT_EQ(repaired[k], Outcome::kReached) << "seed " << k + 1;
    EXPECT_LE(moved[k], 0.02 + 1e-4);
    EXPECT_EQ(refused[k] == Outcome::kNoPlan, moved[k] > 0) << "seed " << k + 1;
    inside += moved[k] > 0;
  }
  EXPECT_GE(inside, 1);  // some measured starts were inside the margin
}

TEST(PlannerNoPlan, EnclosedGoalGivesNoPlan) {
  const fs::path file = hb::testing::tempPath("planner", "enclosed.yaml");
  std::ofstream(file) << "name: enclosed\n"
                         "bounds: {lo: [-1, -1.5], hi: [4, 1.5]}\n"
                         "target: [3, 0]\n"
                         "obstacles:\n"
                         "  - {name: top, type: box, center: [3, 0.5], size: [1.2, 0.1]}\n"
                         "  - {name: bottom, type: box, center: [3, -0.5], size: [1.2, 0.1]}\n"
                         "  - {name: left, type: box, center: [2.5, 0], size: [0.1, 1.2]}\n"
                         "  - {name: right, type: box, center: [3.5, 0], size: [0.1, 1.2]}\n"
                         "starts:\n"
                         "  - {name: s, position: [0, 0]}\n";
  const EnvironmentSpec env = loadEnvironment(file.string());
  const MapFields fields = buildMapFields(env);
  for (const char* name : {"RRTConnect", "RRTstar", "BITstar", "FMT", "LazyPRMstar"}) {
    PlannerSpec spec = specFor(name, 300);
    spec.timeBudget = 2.0;
    const PlanResult r = plan(makePlanningContext(env, fields.obstacles), spec, Point2(0, 0), 1);
    EXPECT_NE(r.status, PlanStatus::kExact) << name;
    ControllerSpec cs;
    cs.kind = std::string("ompl:") + name;
    cs.params.set("plan_iterations", static_cast<double>(spec.iterationBudget));
    cs.params.set("plan_time", spec.timeBudget);
    const Problem p = makeMapProblem(env, fields, cs);
    TrialSpec t;
    t.start = Vec(2);
    t.start << 0, 0;
    t.simulation.recordArc = false;
    validate(p, t);
    const TrialResult tr = runTrial(p, t);
    EXPECT_EQ(tr.sim.outcome, Outcome::kNoPlan) << name;
    ASSERT_TRUE(tr.plan) << name;
    EXPECT_NE(tr.plan->status, "exact") << name;
    EXPECT_EQ(tr.sim.t, 0.0);
  }
}

TEST(PlannerNoPlan, ImpossibleBudgetOnTheForestGivesNoPlan) {
  const Map m = loadMap(mapPath("forest20"));
  for (const char* name : {"RRTstar", "InformedRRTstar", "BITstar", "RRTConnect"}) {
    ControllerSpec cs;
    cs.kind = std::string("ompl:") + name;
    cs.params.set("plan_iterations", 1);
    cs.params.set("plan_time", 30);
    const Problem p = makeMapProblem(m.env, m.fields, cs);
    TrialSpec t;
    t.start = Vec(2);
    t.start << 0, 0;
    t.seed = 3;
    const TrialResult tr = runTrial(p, t);
    EXPECT_EQ(tr.sim.outcome, Outcome::kNoPlan) << name;
    EXPECT_NE(tr.plan->status, "exact") << name;
  }
}

TEST(PlannerBadInput, UnknownPlannerStartAndGoalInCollision) {
  const Map m = loadMap(mapPath("paper_ex52"));
  ControllerSpec cs;
  cs.kind = "ompl:Nope";
  try {
    makeMapProblem(m.env, m.fields, cs);
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("RRTConnect"), std::string::npos);
  }
  cs.kind = "ompl:RRTConnect";
  cs.params.set("plan_time", 0);
  EXPECT_THROW(makeMapProblem(m.env, m.fields, cs), UsageError);
  cs.params.set("plan_time", 1);
  cs.params.set("clearance_margin", 2.5);  // the target is 1.96 m from the disk
  EXPECT_THROW(makeMapProblem(m.env, m.fields, cs), UsageError);
  cs.params.set("clearance_margin", 0.05);
  const Problem p = makeMapProblem(m.env, m.fields, cs);
  TrialSpec t;
  t.start = Vec(2);
  t.start << 1.0, 0.07;  // 0.035 from the disk: inside the margin
  EXPECT_THROW(validate(p, t), UsageError);
  t.start << 1.0, 0.2;
  EXPECT_NO_THROW(validate(p, t));
}

namespace {

using hb::testing::CliRun;
using hb::testing::readFile;
using hb::testing::run;

long lines(const std::string& s) {
  return std::count(s.begin(), s.end(), '\n');
}

}  // namespace

TEST(PlannerCli, BadInputIsOneLineAndExitCode2) {
  const fs::path d = hb::testing::tempPath("planner", "cli_bad");
  const std::string base = "simulate --env " + mapPath("paper_ex52") + " --out " + d.string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {" --controller ompl:Nope --start x0_0", "RRTConnect"},
      {" --controller ompl:RRTConnect --plan-time 0 --start x0_0", "--plan-time"},
      {" --controller ompl:RRTConnect --plan-time -1 --start x0_0", "--plan-time"},
      {" --controller ompl:RRTConnect --start 1,0.06", "--start"},
      {" --controller ompl:RRTConnect --start x0_0 --clearance-margin 3", "--clearance-margin"},
      {" --controller ompl:RRTConnect --start x0_0 --objective speed", "--objective"}};
  for (const auto& [args, needle] : cases) {
    const CliRun r = run(base + args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.out;
    EXPECT_EQ(lines(r.out), 1) << args << ": " << r.out;
    EXPECT_NE(r.out.find(needle), std::string::npos) << args << ": " << r.out;
  }
  EXPECT_FALSE(fs::exists(d / "summary.json"));
  // Planner contenders are for maps only.
  const CliRun ex = run("simulate --example 5.1 --controller ompl:RRTConnect --out " + d.string());
  EXPECT_EQ(ex.code, 2) << ex.out;
}

TEST(PlannerCli, SimulateWritesPlanFields) {
  const fs::path d = hb::testing::tempPath("planner", "cli_sim");
  const CliRun r = run("simulate --env " + mapPath("paper_ex52") +
                       " --controller ompl:RRTstar --plan-iterations 500 --start saddle0 "
                       "--noise uniform --eps 1e-3 --seed 9 --no-simplify --out " +
                       d.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto s = nlohmann::json::parse(readFile(d / "summary.json"));
  EXPECT_EQ(s["outcome"], "reached");
  EXPECT_EQ(s["controller"], "ompl:RRTstar");
  const auto& p = s["plan"];
  EXPECT_EQ(p["status"], "exact");
  for (const char* k : {"planning_time", "simplification_time", "path_length", "min_clearance",
                        "num_states", "replans", "homotopy_switches", "time_cap_hit", "seed"})
    EXPECT_TRUE(p.contains(k)) << k;
  EXPECT_EQ(p["simplification_time"], 0.0);
  EXPECT_GT(p["min_clearance"].get<double>(), 0.0);
  EXPECT_GT(s["path_length"].get<double>(), 2.0);
  const std::string arc = readFile(d / "arc.csv");
  EXPECT_EQ(arc.substr(0, arc.find('\n')), "t,j,x1,x2,q,y1,y2,e1,e2");
  // The plan starts from the measured y(0), which the uniform noise moved off x0.
  const auto& first = p["plans"][0]["start"];
  const auto& x0 = s["start"];
  const double dx = first[0].get<double>() - x0[0].get<double>();
  const double dy = first[1].get<double>() - x0[1].get<double>();
  EXPECT_GT(std::hypot(dx, dy), 0.0);
  EXPECT_LE(std::hypot(dx, dy), 1e-3 + 1e-12);
}

TEST(PlannerCli, PlanBenchWritesOmplLogsWithNRunsPerPlanner) {
  const fs::path d = hb::testing::tempPath("planner", "plan_bench");
  const CliRun r =
      run("plan-bench --env " + mapPath("paper_ex52") + "," + mapPath("forest20") +
          " --planners RRTConnect,ompl:RRTstar,BITstar --runs 3 --time 0.05 --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* map : {"paper_ex52", "forest20"}) {
    const fs::path log = d / (std::string(map) + ".log");
    const fs::path db = d / (std::string(map) + ".db");
    ASSERT_TRUE(fs::exists(log)) << log;
    const std::string stats = "/usr/bin/python3 /usr/bin/ompl_benchmark_statistics " +
                              log.string() + " -d " + db.string() + " > /dev/null 2>&1";
    ASSERT_EQ(std::system(stats.c_str()), 0) << stats;
    const fs::path csv = d / (std::string(map) + ".counts");
    const std::string query =
        "/usr/bin/python3 -c \"import sqlite3,sys; c=sqlite3.connect(sys.argv[1]); "
        "print('\\n'.join('%s %d' % r for r in c.execute('select plannerConfigs.name, count(*) "
        "from runs join plannerConfigs on runs.plannerid = plannerConfigs.id group by "
        "plannerConfigs.name order by plannerConfigs.name')))\" " +
        db.string() + " > " + csv.string();
    ASSERT_EQ(std::system(query.c_str()), 0) << query;
    const std::string counts = readFile(csv);
    EXPECT_EQ(lines(counts), 3) << counts;
    std::istringstream in(counts);
    std::string name;
    int n = 0;
    while (in >> name >> n) EXPECT_EQ(n, 3) << name;
  }
  const CliRun bad =
      run("plan-bench --env " + mapPath("paper_ex52") + " --planners Nope --out " + d.string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(lines(bad.out), 1) << bad.out;
}

// 3-D maps: the same planner in RealVectorStateSpace(3).
namespace {

using namespace hb::test3d;

PlannerSpec spec3d(const std::string& name) {
  PlannerSpec s;
  s.name = name;
  s.iterationBudget = 3000;
  s.timeBudget = 30.0;
  s.clearanceMargin = 0.05;
  return s;
}

}  // namespace

TEST(PlannerPaths, ValidPathsAroundA3dBallSameSeedSamePath) {
  const EnvironmentSpec e = ballMap(true);
  const PlanningContext ctx = makePlanningContext(e, field(e));
  ASSERT_EQ(ctx.dimension(), 3);
  EXPECT_FALSE(ctx.homotopy);
  const Vec start = v3(-3, 0.05, -0.02);
  for (const std::string name : {"RRTConnect", "RRTstar", "InformedRRTstar"}) {
    const PlanResult a = plan(ctx, spec3d(name), start, 42);
    ASSERT_EQ(a.status, PlanStatus::kExact) << name << " " << a.failure;
    ASSERT_GE(a.path.size(), 2u);
    EXPECT_EQ(a.path.front(), start);
    EXPECT_LT((a.path.back() - e.target).norm(), 1e-6);
    for (const Vec& p : a.path) {
      EXPECT_EQ(p.size(), 3) << name;
      EXPECT_TRUE(isValidPoint(ctx, spec3d(name), p)) << name;
    }
    EXPECT_GT(pathClearance(*ctx.obstacles, a.path, 1e-3), 0.05 - 1e-9) << name;
    EXPECT_GT(a.minClearance, 0.05 - 1e-9);
    EXPECT_GT(a.pathLength, 6.0);  // longer than the blocked straight line
    const PlanResult b = plan(ctx, spec3d(name), start, 42);
    ASSERT_EQ(a.path.size(), b.path.size()) << name;
    for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path[i], b.path[i]) << name;
  }
}

TEST(PlannerNoPlan, InvalidStartAndGoalIn3dAreNamed) {
  const EnvironmentSpec e = ballMap();
  const PlanningContext ctx = makePlanningContext(e, field(e));
  EXPECT_EQ(plan(ctx, spec3d("RRTConnect"), v3(0, 0, 0.5), 1).failure, "start_invalid");
  // 0.02 m from the ball (radius 1 + vehicle 0.1): repaired along the radius to the margin.
  const PlanResult near = plan(ctx, spec3d("RRTConnect"), v3(0, 0.6, 0.8) * 1.12, 1);
  ASSERT_EQ(near.status, PlanStatus::kExact) << near.failure;
  EXPECT_NEAR(near.startRepair, 0.03 + 1e-6 * ctx.extent(), 1e-9);
  EXPECT_EQ(near.path.front(), Vec(v3(0, 0.6, 0.8) * 1.12));
  EXPECT_EQ(plan(ctx, spec3d("RRTConnect"), v3(5, 0, 0), 1).failure, "start_invalid");
  EXPECT_EQ(plan(ctx, spec3d("RRTConnect"), hb::testing::v2(-3, 0), 1).failure, "start_invalid");
  PlanningContext bad = ctx;
  bad.goal = v3(0.5, 0, 0);
  EXPECT_EQ(plan(bad, spec3d("RRTConnect"), v3(-3, 0, 0), 1).failure, "goal_invalid");
  EXPECT_THROW(plan(ctx, spec3d("NoSuchPlanner"), v3(-3, 0, 0), 1), std::invalid_argument);
}
