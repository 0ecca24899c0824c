// stableManifoldCurve: the stable manifold of a saddle of a planar flow y' = u(y), traced as a
// polyline - the curve whose states the nominal closed loop carries into the saddle, and so the
// decision boundary between going round an obstacle one way or the other. Each of its two
// branches is traced by the backward flow from s +- h v (v the stable eigenvector), in arc length
// (dy/ds = -u / |u|, classical RK4 with step `step`), until it has `maxLength` metres, leaves
// `inDomain`, meets a point where u is not finite or vanishes (a source, where the backward flow
// ends), or turns back on itself. The curve runs from the end of the branch along -v, through the
// saddle, to the end of the branch along +v. Units of y (metres on maps).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "analysis/equilibria.hpp"

namespace hb {

struct StableManifoldOptions {
  double offset = 1e-5;    // h: the first point's distance from the saddle along +-v
  double step = 0.005;     // arc-length step of the trace
  double maxLength = 1.0;  // per branch
};

// Throws std::invalid_argument for a direction that is not a unit vector or options <= 0.
std::vector<Eigen::Vector2d> stableManifoldCurve(const PlanarField& u, const PlanarDomain& inDomain,
                                                 const Eigen::Vector2d& saddle,
                                                 const Eigen::Vector2d& stableDirection,
                                                 const StableManifoldOptions& o = {});

}  // namespace hb
