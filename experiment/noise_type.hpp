// NoiseType: one kind of measurement noise a suite or the command line can name (`noise: [{kind:
// NAME}]`, `--noise NAME`) - what the planner needs to know about it (does it draw from the
// trial's seed, does it hold a value for tau seconds, does it need a decision boundary or a jump
// set to attack) and how it builds the NoiseModel of one trial (core/noise_model.hpp). One file
// registers the built-in ones (builtin_noise_types.cpp); experiment/README.md says how to add one.
#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "core/noise_model.hpp"
#include "experiment/noise_spec.hpp"

namespace hb {

// What a trial's noise may aim at, in the workspace (the decision point's coordinates, m).
struct NoiseContext {
  std::shared_ptr<const DecisionBoundary> boundary;  // the decision boundary M attacked, or null
  Vec at;  // where binary noise reads M's normal (a decision point)
  // The attacked saddle and an orthonormal basis of its unstable subspace (columns), when the
  // problem gives one (3-D maps); empty otherwise.
  Vec saddle;
  Eigen::MatrixXd unstable;
};

class NoiseType {
 public:
  virtual ~NoiseType() = default;
  virtual std::string name() const = 0;
  virtual std::string summary() const = 0;
  // Draws from the trial's seed: a suite runs `trials` seeds of each cell and scores the cell at
  // its random-noise threshold. The others are deterministic: one trial a start.
  virtual bool random() const { return false; }
  // Changes its value every tau seconds (the spec's tau is its hold time).
  virtual bool held() const { return false; }
  // Aims at a decision boundary (the one nearest the state, experiment/trial.hpp): a problem
  // without one (a planner, a map without a saddle) cannot meet it. `spec` matters where a given
  // direction replaces the boundary.
  virtual bool needsBoundary(const NoiseSpec& /*spec*/) const { return false; }
  // Aims at the controller's jump set: a controller with one mode would meet zero noise.
  virtual bool needsJumpSet() const { return false; }
  // Holds a trial started next to a saddle until the horizon (the shard planner's cost model).
  virtual bool holdsAtSaddle() const { return false; }
  // Reads, as the state moves, which side of the attacked saddle's stable manifold it lies on
  // (the Theorem 2.6 adversary): on a plant whose realiser lags the contender it is given the
  // realiser's side point (plants/realiser.hpp) in place of the decision point.
  virtual bool readsManifoldSide() const { return false; }
  // An upper bound on the changes of e in `horizon` seconds (a trial's arc budget): horizon / tau
  // for a held model, 0 otherwise.
  virtual double switchBound(const NoiseSpec& spec, double horizon) const {
    return held() ? horizon / spec.tau : 0.0;
  }
  // A fresh model for one trial, spec.eps > 0 (eps = 0 is zero noise whatever the type). Throws
  // UsageError when `ctx` lacks what the model aims at.
  virtual std::unique_ptr<NoiseModel> make(const NoiseSpec& spec,
                                           const NoiseContext& ctx) const = 0;
};

}  // namespace hb
