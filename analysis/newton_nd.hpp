// newtonRunNd: one local damped Newton / Levenberg-Marquardt run on F(x) = 0 in R^n, and the
// multistart seeds of the n-dimensional searches - the part findCriticalPointsNd
// (F = grad V, analysis/critical_points_nd.hpp) and findEquilibriaNd (F = u, the closed loop's
// field, analysis/equilibria_nd.hpp) share. The planar searches have their own
// (analysis/planar_newton.hpp).
//
// A run: Newton steps (Levenberg-Marquardt damping where J is singular or the step fails), each
// with an Armijo backtracking line search on |F|^2 / 2 whose trials stay inside the box and the
// caller's domain. It is local: abandoned once it moves farther than `radius` from its seed (a
// point that far away is some other seed's to find). Its end is accepted where
// |F| <= tolerance * max(1, |J|_2 max(1, |x|_inf)) and the point is admissible.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/vec.hpp"

namespace hb {

// F and its Jacobian, each false where undefined at x, and the admissible set (the box is
// checked separately). `symmetric`: J is symmetric (a Hessian), so |J|_2 is its largest
// |eigenvalue|; otherwise its largest singular value.
struct NewtonNdField {
  std::function<bool(const Vec& x, Vec& f)> value;
  std::function<bool(const Vec& x, Eigen::MatrixXd& j)> jacobian;
  std::function<bool(const Vec& x)> admissible;
  bool symmetric = false;
};

struct NewtonNdRun {
  Vec x, f;
  Eigen::MatrixXd j;  // J at x
};

struct NewtonNdLimits {
  Vec lo, hi;  // the box the iterates stay in
  int maxIterations = 100;
  double tolerance = 1e-10;  // relative acceptance threshold, see above
  double radius = 1.0;       // locality bound (units of x)
};

std::optional<NewtonNdRun> newtonRunNd(const NewtonNdField& f, const NewtonNdLimits& limits,
                                       const Vec& seed);

// A run's locality bound: `localRadius` where > 0, else twice the diagonal of a grid cell.
double localRadiusNd(const Vec& lo, const Vec& hi, int gridPerAxis, double localRadius);

// The multistart search: a run from every seed inside the box where `f.admissible` holds, the
// accepted ends merged (two closer than mergeDistance are one: the one with the smaller |F|, on
// a tie the earlier seed's), in the order of their first seed.
std::vector<NewtonNdRun> multistartNd(const NewtonNdField& f, const NewtonNdLimits& limits,
                                      const std::vector<Vec>& seeds, double mergeDistance);

// Grid cell centres (gridPerAxis per axis, odometer order, first coordinate fastest), then
// `randomSeeds` uniform points from hb::Rng(seed), then `extra` (those of the box's dimension).
std::vector<Vec> multistartSeedsNd(const Vec& lo, const Vec& hi, int gridPerAxis,
                                   std::uint64_t seed, int randomSeeds,
                                   const std::vector<Vec>& extra);

// Throws std::invalid_argument naming `who` for a box that is not finite with lo <= hi, of
// dimension 0 or above kMaxStateDim, or more than 10^7 seeds (gridPerAxis^n, or randomSeeds).
void checkSearchNd(const char* who, const Vec& lo, const Vec& hi, int gridPerAxis, int randomSeeds);

// Lexicographic order of positions: the searches' output order within a kind.
bool lexLessNd(const Vec& a, const Vec& b);

// The unit vector along v with its largest-magnitude component positive (ties: the first).
Eigen::VectorXd canonicalSignNd(Eigen::VectorXd v);

}  // namespace hb
