// ContenderType: one kind of contender a suite can name (`controller: cbf-qp`) - what it is,
// which parameters it takes, where it applies, and how it builds its controller (or planner and
// tracker) for one environment and vehicle. One subclass per contender, in its own file in this
// folder, registered once in builtin_contenders.cpp (or by a test or plug-in at run time through
// ContenderRegistry::add); see contenders/README.md.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "construction/map_fields.hpp"
#include "contenders/contender_errors.hpp"
#include "core/closed_loop.hpp"
#include "core/noise_model.hpp"
#include "core/parameters.hpp"
#include "environments/environment_spec.hpp"
#include "planners/ompl_planner.hpp"
#include "planners/planner_spec.hpp"
#include "plants/vehicle_spec.hpp"

namespace hb {

// Where a contender runs: an obstacle map of either dimension (map and fields set; a contender
// without a construction in the map's dimension says so in applies()) or a paper example without
// a map (example = "5.1", with its decision boundary), and the vehicle of the cell.
struct ContenderContext {
  const EnvironmentSpec* map = nullptr;
  const MapFields* fields = nullptr;
  std::string example;                               // "5.1" when map is null
  std::shared_ptr<const DecisionBoundary> boundary;  // the example's M
  std::vector<Vec> targets;                          // the example's targets
  VehicleSpec vehicle;

  // The workspace dimension: the map's, else the examples' (the plane).
  int dimension() const { return map ? map->dimension() : 2; }
};

// What a build gives the problem: a feedback controller, or for plan-and-track contenders the
// planning context and planner spec besides a template tracker (see Problem::planning).
struct ContenderBuild {
  std::shared_ptr<const Controller> controller;
  // Plan-and-track contenders: the map as the planner sees it, in the map's dimension (then
  // `controller` is a template PathTracker; experiment/trial.cpp runs the trial).
  std::shared_ptr<const PlanningContext> planning;
  PlannerSpec plannerSpec;
  // A pure feedback whose flow is normalised (|u| constant away from the target) has no
  // equilibrium where its field is continuous: this is the field whose integral curves it
  // follows (the navigation function's -grad phi), whose saddles are then its decision
  // boundaries. Null: `controller` itself.
  std::shared_ptr<const Controller> boundaryField;
  // The parameters as used, defaults and map values resolved (written to summary.json).
  std::vector<std::pair<std::string, std::string>> resolved;
};

class ContenderType {
 public:
  virtual ~ContenderType() = default;
  virtual std::string name() const = 0;  // the suite's `controller:` value
  // The `family` column of the result files: "ompl" for every plan-and-track contender (they
  // are repeated like random noise: planners draw from their seed), else the contender's name.
  virtual std::string family() const { return name(); }
  virtual std::string summary() const = 0;  // one line
  virtual std::string source() const = 0;   // the primary source it is built from
  virtual const std::vector<ParameterSpec>& parameters() const = 0;
  // Why the contender does not apply to the context, or nullopt when it does.
  virtual std::optional<std::string> applies(const ContenderContext& c) const = 0;
  // Checks that do not depend on the environment (combinations of parameters); throws
  // ParameterError. Default: none beyond each parameter's range.
  virtual void validate(const Parameters& /*p*/) const {}
  // Builds the contender for a context where applies() holds; throws ParameterError.
  virtual ContenderBuild build(const ContenderContext& c, const Parameters& p) const = 0;
  // Grid and random starts keep at least this clearance (m) from obstacles for this contender
  // (a planner's validity margin), so that every contender can start from a shared point.
  virtual double startClearance(const Parameters& /*p*/) const { return 0.0; }
  // Why a suite may not use it (its results would depend on the machine), or "".
  virtual std::string irreproducible() const { return ""; }
};

// The contender's own speed limit `max_speed` (m/s; 0 = none) against the vehicle's bound: the
// limit a contender drives at (the vehicle's where it sets none, 0 when both are unbounded).
// Throws ParameterError("max_speed") where the limit exceeds a bounded vehicle's.
double ownSpeedLimit(const Parameters& p, const VehicleSpec& vehicle);

// The shared declaration of `max_speed` for contenders with a speed limit of their own.
ParameterSpec maxSpeedParameter(const std::string& doc);

}  // namespace hb
