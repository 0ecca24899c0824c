// Plant: the vehicle's dynamics xdot = f(x, u), the "P" of the paper's closed loop (6). The state
// x and the input u are in the plant's own units (a single integrator: metres and m/s; a
// unicycle: metres and radians, m/s and rad/s).
//
// The workspace the obstacles and targets live in is the plant's position p = P(x): by the
// convention of every plant here, the first positionDim() components of x. Terminal sets (the
// goal ball, collisions, leaving the map), obstacle distances, planners and plots read p; the
// simulator and the result files keep the whole state. componentName() names each component in
// result files (arc.csv columns, trials.csv states).
#pragma once

#include <string>

#include "core/vec.hpp"

namespace hb {

class Plant {
 public:
  virtual ~Plant() = default;
  virtual int stateDim() const = 0;
  virtual int inputDim() const = 0;
  virtual void dynamics(const Vec& x, const Vec& u, Vec& xdot) const = 0;
  // Number of leading state components that are the position in the workspace.
  virtual int positionDim() const { return stateDim(); }
  // Name of state component i (0-based) in result files: "x1", "x2" for positions.
  virtual std::string componentName(int i) const { return "x" + std::to_string(i + 1); }
};

// p = P(x): the plant's position, the leading positionDim components of x.
inline Vec plantPosition(const Plant& plant, const Vec& x) {
  return x.head(plant.positionDim());
}

}  // namespace hb
