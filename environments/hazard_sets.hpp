// Terminal sets of obstacle maps: entering an obstacle (`collision`, clearance d(x) <= 0 for the
// vehicle's radius) and leaving the workspace box (`left_workspace`). The simulator records the
// least value of each along the arc: for the collision set that is the minimum clearance.
#pragma once

#include <algorithm>
#include <memory>

#include "core/terminal_set.hpp"
#include "environments/distance_field.hpp"

namespace hb {

class CollisionSet final : public TerminalSet {
 public:
  explicit CollisionSet(std::shared_ptr<const DistanceField> field) : field_(std::move(field)) {}
  double value(const Vec& x) const override {
    return field_->clearance(Eigen::Vector2d(x[0], x[1])).distance;
  }
  Outcome outcome() const override { return Outcome::kCollision; }

 private:
  std::shared_ptr<const DistanceField> field_;
};

// value = distance to the box boundary inside, shifted by a rounding margin so that the closed box
// (its boundary included: maps may start on it) is inside; <= 0 once x is out of it.
class WorkspaceExit final : public TerminalSet {
 public:
  WorkspaceExit(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi)
      : lo_(lo), hi_(hi), margin_(1e-9 * (1.0 + (hi - lo).cwiseAbs().maxCoeff())) {}
  double value(const Vec& x) const override {
    return std::min({x[0] - lo_.x(), hi_.x() - x[0], x[1] - lo_.y(), hi_.y() - x[1]}) + margin_;
  }
  Outcome outcome() const override { return Outcome::kLeftWorkspace; }

 private:
  Eigen::Vector2d lo_, hi_;
  double margin_;
};

}  // namespace hb
