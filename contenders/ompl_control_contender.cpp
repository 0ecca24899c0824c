// Plan-and-track contenders for the unicycle, one per OMPL control planner ("ompl-control:RRT",
// "ompl-control:KPIECE1", "ompl-control:SST"): the planner plans the unicycle's controls under
// its real dynamics and input bounds from the measured state (x, y, theta) to the goal region
// (planners/ompl_control_planner.hpp), once per trial or every replan_period s, and the
// pure-pursuit tracker follows the planned positions (realised on the unicycle like every
// workspace contender). Sucan, Moll, Kavraki, "The Open Motion Planning Library", IEEE RAM 2012;
// LaValle, Kuffner, "Randomized kinodynamic planning", IJRR 2001 (RRT); Sucan, Kavraki, "A
// sampling-based tree planner for systems with complex dynamics", IEEE T-RO 2012 (KPIECE1); Li,
// Littlefield, Bekris, "Asymptotically optimal sampling-based kinodynamic planning", IJRR 2016
// (SST).
#include <cmath>

#include "contenders/builtin_contenders.hpp"
#include "plants/plant_registry.hpp"

namespace hb {
namespace {

std::vector<ParameterSpec> controlParameters() {
  const PlannerSpec d;
  std::vector<ParameterSpec> p = planAndTrackParameters(false);
  p.push_back(atLeast(realParameter("goal_tolerance", "m", d.goalTolerance,
                                    "radius of the planner's goal region; 0 = 2 % of the extent"),
                      0));
  p.push_back(above(realParameter("plan_turn_rate", "rad/s", d.unicycle.maxTurnRate,
                                  "turn-rate bound planned with where the vehicle's is unbounded"),
                    0));
  return p;
}

class OmplControlContender final : public ContenderType {
 public:
  explicit OmplControlContender(std::string planner) : planner_(std::move(planner)) {}
  std::string name() const override { return "ompl-control:" + planner_; }
  std::string family() const override { return "ompl-control"; }
  std::string summary() const override {
    return "OMPL control " + planner_ +
           " plan of the unicycle's controls under its dynamics, tracked by pure pursuit";
  }
  std::string source() const override {
    return "Sucan, Moll, Kavraki, The Open Motion Planning Library, IEEE RAM 2012";
  }
  const std::vector<ParameterSpec>& parameters() const override {
    static const std::vector<ParameterSpec> p = controlParameters();
    return p;
  }
  std::optional<std::string> applies(const ContenderContext& c) const override {
    if (c.dimension() == 3)
      return std::string(
          "the OMPL control planners plan the planar unicycle's controls; a 3-D "
          "map has no control-planner construction (use an ompl: planner)");
    if (!c.map)
      return "Example " + c.example + " has no obstacle map (only hybrid and switching apply)";
    if (c.vehicle.plant != "unicycle")
      return "the OMPL control planners plan for the unicycle's dynamics; the vehicle is a " +
             c.vehicle.plant + " (set vehicle: {plant: unicycle})";
    return std::nullopt;
  }
  // Measured (tests/test_ompl_control.cpp): every control planner is single-threaded with all
  // of its RNGs seeded, so each is reproducible under a seed with an iteration budget.
  std::string irreproducible() const override { return ""; }
  double startClearance(const Parameters& p) const override { return p.number("clearance_margin"); }
  ContenderBuild build(const ContenderContext& c, const Parameters& p) const override {
    PlannerSpec ps = planAndTrackSpec(p, false);
    ps.family = PlannerFamily::kControl;
    ps.name = planner_;
    ps.goalTolerance = p.number("goal_tolerance");
    ContenderBuild b = buildPlanAndTrack(c, p, std::move(ps));
    // Plan at the speed the tracker drives at (the vehicle's bound, the contender's own limit,
    // or track_speed on an unbounded vehicle), and with the vehicle's turn-rate bound, else
    // plan_turn_rate: the planner needs finite control bounds.
    UnicycleBounds& u = b.plannerSpec.unicycle;
    u.maxSpeed = b.plannerSpec.tracker.maxSpeed;
    const PlantType& unicycle = plantType(c.vehicle);  // applies() admits the unicycle only
    u.minSpeed = vehicleNumber(unicycle, c.vehicle, "reverse") != 0 ? -u.maxSpeed : 0.0;
    const double w = vehicleNumber(unicycle, c.vehicle, "max_turn_rate");
    u.maxTurnRate = w > 0 && std::isfinite(w) ? w : p.number("plan_turn_rate");
    return b;
  }

 private:
  std::string planner_;
};

}  // namespace

void registerOmplControlContenders(ContenderRegistry& r) {
  for (const std::string& planner : plannerNames(PlannerFamily::kControl))
    r.add(std::make_shared<OmplControlContender>(planner));
}

}  // namespace hb
