#include "core/closed_loop.hpp"

#include <stdexcept>

namespace hb {

ClosedLoop::ClosedLoop(std::shared_ptr<const Plant> plant,
                       std::shared_ptr<const Controller> controller)
    : plant_(std::move(plant)), controller_(std::move(controller)) {
  if (!plant_ || !controller_) throw std::invalid_argument("ClosedLoop: null plant or controller");
  if (plant_->stateDim() > kMaxStateDim)
    throw std::invalid_argument("ClosedLoop: state dimension exceeds kMaxStateDim");
}

void ClosedLoop::flowMap(const Vec& x, int q, const Vec& y, Vec& xdot) const {
  Vec u(plant_->inputDim());
  controller_->control(y, q, u);
  plant_->dynamics(x, u, xdot);
}

void ClosedLoop::jumpMap(const Vec& x, int q, const Vec& y, JumpCandidates& out) const {
  ModeCandidates modes;
  controller_->jumpModes(y, q, modes);
  out.clear();
  for (int i = 0; i < modes.size(); ++i) out.add(x, modes[i].q, modes[i].score);
}

}  // namespace hb
