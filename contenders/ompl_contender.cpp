// Plan-and-track contenders, one per OMPL geometric planner ("ompl:RRTConnect", ...): the planner
// plans a path on the map's FCL validity checker once per trial (or every replan_period s), and
// a pure-pursuit tracker drives the vehicle along it (planners/). Sucan, Moll, Kavraki, "The Open
// Motion Planning Library", IEEE RAM 2012, and each planner's own paper (planners/README.md).
// Also the parameters and build every plan-and-track contender shares (builtin_contenders.hpp).
#include "contenders/builtin_contenders.hpp"
#include "core/limits.hpp"
#include "planners/path_tracker.hpp"

namespace hb {
namespace {

class OmplContender final : public ContenderType {
 public:
  explicit OmplContender(std::string planner) : planner_(std::move(planner)) {}
  std::string name() const override { return "ompl:" + planner_; }
  std::string family() const override { return "ompl"; }
  std::string summary() const override {
    return "OMPL " + planner_ + " path on the FCL validity checker, tracked by pure pursuit";
  }
  std::string source() const override {
    return "Sucan, Moll, Kavraki, The Open Motion Planning Library, IEEE RAM 2012";
  }
  const std::vector<ParameterSpec>& parameters() const override {
    static const std::vector<ParameterSpec> p = planAndTrackParameters(true);
    return p;
  }
  std::optional<std::string> applies(const ContenderContext& c) const override {
    if (!c.map)
      return "Example " + c.example + " has no obstacle map (only hybrid and switching apply)";
    return std::nullopt;
  }
  std::string irreproducible() const override {
    if (planner_ == "PRM" || planner_ == "PRMstar" || planner_ == "BITstar")
      return "planner " + planner_ +
             " is not reproducible under a seed (see planners/README.md); suites need "
             "reproducible trials";
    return "";
  }
  double startClearance(const Parameters& p) const override { return p.number("clearance_margin"); }
  ContenderBuild build(const ContenderContext& c, const Parameters& p) const override {
    PlannerSpec ps = planAndTrackSpec(p, true);
    ps.name = planner_;
    return buildPlanAndTrack(c, p, std::move(ps));
  }

 private:
  std::string planner_;
};

}  // namespace

std::vector<ParameterSpec> planAndTrackParameters(bool geometric) {
  const PlannerSpec d;
  ParameterSpec iterations =
      atMost(atLeast(integerParameter("plan_iterations", static_cast<double>(d.iterationBudget),
                                      "planner iterations per plan; 0 = time only"),
                     0),
             limits::kMaxPlanIterations);
  iterations.requiredInSuites =
      "required for planner contenders (a plan stopped by its wall-clock budget depends on the "
      "machine's load)";
  std::vector<ParameterSpec> p = {
      atMost(above(realParameter("plan_time", "s", d.timeBudget, "wall-clock cap of one plan"), 0),
             limits::kMaxPlanTime),
      iterations,
      atLeast(realParameter("clearance_margin", "m", d.clearanceMargin,
                            "added to the vehicle radius for the validity check"),
              0),
      below(atLeast(realParameter("start_repair", "", d.startRepair,
                                  "largest move of an invalid measured start to a valid point, "
                                  "fraction of the space's extent; 0 = refuse it"),
                    0),
            1),
      below(atLeast(realParameter("resolution", "", d.resolution,
                                  "motion-check resolution, fraction of the space's extent"),
                    limits::kMinPlanResolution),
            1),
      atLeast(realParameter("path_spacing", "m", d.pathSpacing,
                            "largest gap between tracked states; 0 = 1 % of the extent"),
              0),
      atLeast(realParameter("replan_period", "s", d.replanPeriod, "replan every T s; 0 = once"), 0),
      above(realParameter("lookahead", "m", d.tracker.lookahead, "tracker carrot distance"), 0),
      above(realParameter("tracker_gain", "1/s", d.tracker.gain, "tracker gain"), 0),
      maxSpeedParameter("the tracker's own speed limit, at most the vehicle's bound"),
      above(realParameter("track_speed", "m/s", d.tracker.maxSpeed,
                          "tracker speed where the vehicle is unbounded and max_speed is 0"),
            0),
  };
  if (geometric)
    p.insert(p.begin() + 2, {choiceParameter("objective", {"length", "clearance"}, d.objective,
                                             "optimisation objective"),
                             boolParameter("simplify", d.simplify, "simplify the planned path")});
  return p;
}

PlannerSpec planAndTrackSpec(const Parameters& p, bool geometric) {
  PlannerSpec s;
  s.timeBudget = p.number("plan_time");
  s.iterationBudget = static_cast<long>(p.number("plan_iterations"));
  if (geometric) {
    s.objective = p.choice("objective");
    s.simplify = p.flag("simplify");
  }
  s.clearanceMargin = p.number("clearance_margin");
  s.startRepair = p.number("start_repair");
  s.resolution = p.number("resolution");
  s.pathSpacing = p.number("path_spacing");
  s.replanPeriod = p.number("replan_period");
  s.tracker.lookahead = p.number("lookahead");
  s.tracker.gain = p.number("tracker_gain");
  s.tracker.maxSpeed = p.number("track_speed");
  return s;
}

namespace {

// The planning context of the contender's map: its obstacle field (FCL through c.fields) in
// RealVectorStateSpace(n), n the map's dimension.
std::shared_ptr<const PlanningContext> planningContext(const ContenderContext& c,
                                                       const PlannerSpec& ps) {
  if (c.dimension() != 2 && ps.family != PlannerFamily::kGeometric)
    throw NotApplicable("ompl-control", "control planners have no 3-D construction");
  return std::make_shared<const PlanningContext>(makePlanningContext(*c.map, c.fields->obstacles));
}

// The map's file, else its name (for messages).
std::string mapLabel(const ContenderContext& c) {
  return c.map->file.empty() ? c.map->name : c.map->file;
}

}  // namespace

ContenderBuild buildPlanAndTrack(const ContenderContext& c, const Parameters& p, PlannerSpec ps) {
  // The tracker drives at the contender's own limit, else at the vehicle's bound; track_speed
  // only where the vehicle is unbounded.
  if (const double own = ownSpeedLimit(p, c.vehicle); own > 0) ps.tracker.maxSpeed = own;
  const std::shared_ptr<const PlanningContext> ctx = planningContext(c, ps);
  const double extent = ctx->extent();
  if (extent > 0 && ps.pathSpacing > 0 && extent / ps.pathSpacing > limits::kMaxPathStatesPerExtent)
    throw ParameterError("path_spacing",
                         "extent / spacing = " + formatNumber(extent / ps.pathSpacing) +
                             " tracked states per extent, more than the limit " +
                             limits::text(limits::kMaxPathStatesPerExtent));
  const double d = ctx->obstacles->clearance(ctx->goal).distance;
  if (d <= ps.clearanceMargin)
    throw ParameterError("clearance_margin", "the target of " + mapLabel(c) +
                                                 " is in collision for the planner (clearance " +
                                                 formatNumber(d) + " <= margin " +
                                                 formatNumber(ps.clearanceMargin) + ")");
  ContenderBuild b;
  b.planning = ctx;
  b.plannerSpec = ps;
  b.controller = std::make_shared<PathTracker>(ps.tracker, TrackedPath({ctx->goal}));
  return b;
}

void registerOmplContenders(ContenderRegistry& r) {
  for (const std::string& planner : plannerNames()) r.add(std::make_shared<OmplContender>(planner));
}

}  // namespace hb
