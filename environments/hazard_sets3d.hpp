// Terminal sets of 3-D maps, as hazard_sets.hpp for the plane: entering an obstacle
// (`collision`: the clearance d(x) <= 0 of the vehicle's ball) and leaving the workspace box
// (`left_workspace`). The simulator records the least value of each along the arc: for the
// collision set that is the minimum clearance. Metres, the map's world frame.
#pragma once

#include <algorithm>
#include <memory>

#include "core/terminal_set.hpp"
#include "environments/distance_field3d.hpp"

namespace hb {

class CollisionSet3d final : public TerminalSet {
 public:
  explicit CollisionSet3d(std::shared_ptr<const DistanceField3d> field)
      : field_(std::move(field)) {}
  double value(const Vec& x) const override {
    return field_->clearance(Eigen::Vector3d(x[0], x[1], x[2])).distance;
  }
  Outcome outcome() const override { return Outcome::kCollision; }

 private:
  std::shared_ptr<const DistanceField3d> field_;
};

// value = distance to the box's boundary inside, shifted by a rounding margin so that the closed
// box is inside; <= 0 once x is out of it (as WorkspaceExit in 2-D).
class WorkspaceExit3d final : public TerminalSet {
 public:
  WorkspaceExit3d(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
      : lo_(lo), hi_(hi), margin_(1e-9 * (1.0 + (hi - lo).cwiseAbs().maxCoeff())) {}
  double value(const Vec& x) const override {
    double v = INFINITY;
    for (int i = 0; i < 3; ++i) v = std::min({v, x[i] - lo_[i], hi_[i] - x[i]});
    return v + margin_;
  }
  Outcome outcome() const override { return Outcome::kLeftWorkspace; }

 private:
  Eigen::Vector3d lo_, hi_;
  double margin_;
};

}  // namespace hb
