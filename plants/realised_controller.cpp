#include "plants/realised_controller.hpp"

#include <stdexcept>

namespace hb {

RealisedController::RealisedController(std::shared_ptr<const Controller> workspace,
                                       std::shared_ptr<const Realiser> realiser)
    : workspace_(std::move(workspace)), realiser_(std::move(realiser)) {
  if (!workspace_ || !realiser_)
    throw std::invalid_argument("RealisedController: null contender or realiser");
}

void RealisedController::control(const Vec& y, int q, Vec& u) const {
  const Vec zy = z(y);
  Vec w(2);
  workspace_->control(zy, q, w);
  realiser_->realise(y, w, u);
}

}  // namespace hb
