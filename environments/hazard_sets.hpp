// Terminal sets of obstacle maps, in any dimension: entering an obstacle (`collision`, clearance
// d(x) <= 0 for the vehicle's radius) and leaving the workspace (`left_workspace`: the box, and
// a planar map's workspace disk when it has one). The simulator records the least value of each
// along the arc: for the collision set that is the minimum clearance. The vehicle's position is
// the first n coordinates of the plant state, n the map's dimension. Metres, world frame.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/terminal_set.hpp"
#include "environments/distance_field.hpp"
#include "environments/environment_spec.hpp"

namespace hb {

class CollisionSet final : public TerminalSet {
 public:
  explicit CollisionSet(std::shared_ptr<const DistanceField> field)
      : field_(std::move(field)), n_(field_->dimension()) {}
  double value(const Vec& x) const override { return field_->clearance(x.head(n_)).distance; }
  Outcome outcome() const override { return Outcome::kCollision; }

 private:
  std::shared_ptr<const DistanceField> field_;
  int n_;
};

// value = distance to the box boundary inside, shifted by a rounding margin so that the closed box
// (its boundary included: maps may start on it) is inside; <= 0 once x is out of it. Built from a
// planar map (the EnvironmentSpec constructor) with a workspace disk, value is also at most the
// distance from the vehicle's disk to the workspace circle, R - vehicle_radius - |x - c| (same
// margin): the vehicle leaving the disk is `left_workspace` whichever controller drives it.
class WorkspaceExit final : public TerminalSet {
 public:
  // The box [lo, hi] of the dimension of lo (and hi).
  WorkspaceExit(const Vec& lo, const Vec& hi)
      : lo_(lo), hi_(hi), margin_(1e-9 * (1.0 + (hi - lo).cwiseAbs().maxCoeff())) {}
  explicit WorkspaceExit(const EnvironmentSpec& env) : WorkspaceExit(env.boundsLo, env.boundsHi) {
    if (!env.workspaceDisk) return;
    hasDisk_ = true;
    center_ = env.workspaceDisk->center;
    reach_ = env.workspaceDisk->radius - env.vehicleRadius;
  }
  double value(const Vec& x) const override {
    double box = INFINITY;
    for (int i = 0; i < lo_.size(); ++i) box = std::min({box, x[i] - lo_[i], hi_[i] - x[i]});
    box += margin_;
    if (!hasDisk_) return box;
    return std::min(box, reach_ - std::hypot(x[0] - center_.x(), x[1] - center_.y()) + margin_);
  }
  Outcome outcome() const override { return Outcome::kLeftWorkspace; }

 private:
  Vec lo_, hi_;
  double margin_;
  bool hasDisk_ = false;
  Eigen::Vector2d center_ = Eigen::Vector2d::Zero();
  double reach_ = 0.0;  // radius - vehicle radius: the farthest the centre may go, m
};

}  // namespace hb
