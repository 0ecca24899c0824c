// Plant: the vehicle's dynamics xdot = f(x, u), the "P" of the paper's closed loop (6). The state
// x and the input u are in the plant's own units (a single integrator: metres and m/s).
#pragma once

#include "core/vec.hpp"

namespace hb {

class Plant {
 public:
  virtual ~Plant() = default;
  virtual int stateDim() const = 0;
  virtual int inputDim() const = 0;
  virtual void dynamics(const Vec& x, const Vec& u, Vec& xdot) const = 0;
};

}  // namespace hb
