// TerminalSet: a set of true states x whose entry ends a trial with a given Outcome (the goal
// ball, later obstacles and the outside of the workspace). value(x) <= 0 exactly inside; the
// simulator locates the entry by root finding and records the least value met along the arc
// (for an obstacle set, the minimum clearance).
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

#include "core/outcome.hpp"
#include "core/vec.hpp"

namespace hb {

class TerminalSet {
 public:
  virtual ~TerminalSet() = default;
  virtual double value(const Vec& x) const = 0;
  virtual Outcome outcome() const = 0;
};

// The union of closed balls of one radius around the targets (of the position p = P(x), the
// leading components of the state): Outcome::kReached.
class GoalBalls final : public TerminalSet {
 public:
  GoalBalls(std::vector<Vec> centers, double radius)
      : centers_(std::move(centers)), radius_(radius) {}
  double value(const Vec& x) const override {
    double best = std::numeric_limits<double>::infinity();
    // The centres are positions: a plant's state starts with its position (core/plant.hpp).
    for (const Vec& c : centers_) best = std::min(best, (x.head(c.size()) - c).norm());
    return best - radius_;
  }
  Outcome outcome() const override { return Outcome::kReached; }
  double radius() const { return radius_; }
  const std::vector<Vec>& centers() const { return centers_; }

 private:
  std::vector<Vec> centers_;
  double radius_;
};

}  // namespace hb
