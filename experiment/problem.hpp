// Problem: one closed loop ready to simulate - the environment, the controller by name, the
// closed-loop HybridSystem, its goal set and the decision boundary that the Theorem 2.6
// adversary attacks. Built from the command line (`--example 5.1`) or, later, from files.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "controllers/hybrid_lyapunov_controller.hpp"
#include "core/closed_loop.hpp"
#include "core/noise_model.hpp"
#include "core/parameter_values.hpp"
#include "core/terminal_set.hpp"
#include "environments/environment_spec.hpp"
#include "environments/multi_target_environment.hpp"
#include "planners/ompl_planner.hpp"
#include "planners/planner_spec.hpp"
#include "plants/realiser.hpp"
#include "plants/vehicle_spec.hpp"

namespace hb {

// A contender by name (a ContenderRegistry entry: "hybrid", "single-barrier", "ompl:RRTConnect",
// ...) and the parameters the user set; the rest take the registry's defaults (and, for the
// hybrid's mu, lambda, gamma, the map's `controller:` block).
struct ControllerSpec {
  std::string kind = "hybrid";
  ParameterValues params;
};

struct Problem {
  MultiTargetEnvironment environment;
  VehicleSpec vehicle;                 // what `plant` and `realiser` were built from
  std::shared_ptr<const Plant> plant;  // the vehicle every contender drives
  // How the contender's reference velocity becomes the plant's input; the identity on the
  // single integrator, where `controller` is the contender itself.
  std::shared_ptr<const Realiser> realiser;
  std::shared_ptr<const Controller> controller;  // on the plant's state (RealisedController)
  std::shared_ptr<const HybridSystem> system;    // the closed loop on the plant's state
  // The contender as built, on the plane, and as a planar system (its C_c, D_c: what the
  // mode-aware adversary aims at, in the decision point's coordinates).
  std::shared_ptr<const Controller> workspaceController;
  std::shared_ptr<const HybridSystem> workspaceSystem;
  // The map (either dimension) as the contender sees it: obstacles inflated by the realiser's
  // look-ahead distance (the map itself when that is 0). Null for the paper's examples.
  std::shared_ptr<const EnvironmentSpec> contenderMap;
  std::shared_ptr<const DecisionBoundary> boundary;
  // Further terminal sets besides the goal (collision, left_workspace); hazards[0], if present,
  // is the collision set whose minimum along the arc is the trial's minimum clearance.
  std::vector<std::shared_ptr<const TerminalSet>> hazards;
  // Obstacle maps: one decision boundary per saddle of the single-barrier V (the tangent of its
  // stable manifold, normal = the unstable direction); a trial attacks the one nearest its state.
  struct SaddleBoundary {
    Vec saddle;
    std::shared_ptr<const DecisionBoundary> boundary;
    // 3-D maps: an orthonormal basis (columns) of the saddle's unstable subspace (a plane for a
    // ball's saddle in R^3), which the Theorem 2.6 adversary attacks across the stable curve;
    // `boundary` is then the hyperplane normal to the first column. Empty on 2-D maps.
    Eigen::MatrixXd unstable;
    Vec stable;  // 3-D maps: the stable curve's unit tangent at the saddle; empty on 2-D maps
    // Where a saddle start set is placed: empty for the saddle itself; for a saddle on (or next
    // to) an obstacle's boundary, where no vehicle can start, the point of its stable manifold
    // nearest to it that is clear of it (experiment/own_saddles.hpp).
    Vec startAt;
    // The unstable and the (least) stable eigenvalue (1/s) of the contender's own flow z' = w(z)
    // at the saddle, for a plant whose realiser lags w (plants/realiser.hpp: sidePoint); 0 where
    // they are not computed (the map's V saddles).
    double unstableRate = 0.0, stableRate = 0.0;
  };
  std::vector<SaddleBoundary> saddles;
  // The decision boundaries the Theorem 2.6 adversary and binary noise attack, each at a saddle
  // of the contender's own closed loop (experiment/own_saddles.hpp): a pure feedback's own
  // saddles (the equilibria of its field, on maps of either dimension), a hybrid's the map's V
  // saddles above (its blades and walls pass through them; the mode-aware adversary attacks its
  // jump sets), none for a planner (it has no decision boundary: it meets random noise only).
  // `saddles` stays the map's, the points saddle start sets are named after.
  std::vector<SaddleBoundary> attackSaddles;
  // Plan-and-track contenders (kind "ompl:<Planner>"): the map as the planner sees it, in the
  // map's dimension (planners/planning_context.hpp), and the planner spec. `controller` and
  // `system` are then a template (a tracker of the one-point path at the target) for
  // validation; runTrial builds a fresh tracker, closed loop and plan.
  std::shared_ptr<const PlanningContext> planning;
  bool plansPaths() const { return static_cast<bool>(planning); }
  PlannerSpec plannerSpec;
  std::string family;  // the contender's (ContenderType::family)
  // The contender's parameters as used, defaults and map values resolved.
  std::vector<std::pair<std::string, std::string>> parameters;

  // The attacked saddle nearest the decision point of `start`, or null when there is none.
  const SaddleBoundary* saddleFor(const Vec& start) const;
  // z = Z(x): the workspace point the contender decides from (m).
  Vec decisionPoint(const Vec& x) const;
  // The plant state at rest whose decision point is z0 (m), facing the vehicle's
  // initial_heading, else the target nearest z0.
  Vec startState(const Vec& z0) const;
};

// Builds the plant and realiser of `vehicle` into `p` and wraps p.controller (the contender as
// built) through the realiser. Throws UsageError naming the vehicle field as a command-line flag
// (--max-speed, --max-turn-rate, ...) for a vehicle the plant registry refuses.
// `dimension` is the workspace's (2, or 3 on a 3-D map: a plant without a 3-D workspace is
// refused).
void attachPlant(Problem& p, const VehicleSpec& vehicle, int dimension = 2);

// The flag that sets a `vehicle:` key on the command line: max_turn_rate -> --max-turn-rate.
std::string vehicleFlag(const std::string& key);

// The vehicle's plant (plants/plant_registry.hpp). Throws UsageError (naming the flag, e.g.
// --max-speed) for a vehicle the registry refuses or a speed bound out of range.
// A plant without a workspace of `dimension` is refused naming --plant.
std::shared_ptr<const Plant> makeVehicle(const VehicleSpec& vehicle, int dimension = 2);

// Example 5.1: x' = u in R^2, A_1 = (-1, 0), A_2 = (1, 0), V_i = |x - A_i|^2, M = {x_1 = 0}.
// Throws ParameterError for an unknown contender or impossible parameters, NotApplicable for a
// contender that needs a map.
Problem makeExample51(const ControllerSpec& spec, const VehicleSpec& vehicle = {});

// Builds the problem named by --example (only "5.1" for now).
Problem makeExample(const std::string& example, const ControllerSpec& spec,
                    const VehicleSpec& vehicle = {});

}  // namespace hb
