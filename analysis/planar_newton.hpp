// Multistart damped Newton / Levenberg-Marquardt for a planar system F(x) = 0 in a box: the
// solver that findCriticalPoints (F = grad V, analysis/critical_points.hpp) and findEquilibria
// (F = u, analysis/equilibria.hpp) share. Each of them supplies F, its Jacobian and where
// iterates may go (PlanarSystem); this file holds the parts that do not depend on what F is:
// the seeds, one seed's run, merging, the acceptance scale and the sign rule of eigenvectors.
// Units are those of the caller: x in the state's units, F in its own.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

namespace hb {

// The system one run solves. Implementations are cheap, const and allocate nothing per call.
class PlanarSystem {
 public:
  virtual ~PlanarSystem() = default;
  // F(x); nullopt where F is not defined (or not finite).
  virtual std::optional<Eigen::Vector2d> residual(const Eigen::Vector2d& x) const = 0;
  // dF/dx at x (a finite-difference estimate); nullopt where a stencil point is undefined.
  virtual std::optional<Eigen::Matrix2d> jacobian(const Eigen::Vector2d& x) const = 0;
  // Where iterates may go: inside the box, the caller's domain, F defined.
  virtual bool admissible(const Eigen::Vector2d& x) const = 0;
};

// Where a multistart search looks, from how many seeds, and how long each run may take. The
// options of findCriticalPoints and findEquilibria extend it with their tolerances.
struct MultistartSearch {
  Eigen::Vector2d lo, hi;       // search box (inclusive); iterates never leave it
  int gridPerAxis = 60;         // grid seeds per axis, placed at cell centres
  std::uint64_t seed = 1;       // seed of the random seeds' hb::Rng
  int randomSeeds = 200;        // uniform random seeds in the box
  double mergeDistance = 1e-5;  // accepted points closer than this are one point
  int maxIterations = 100;      // Newton / LM iterations per seed
  // Further seeds, after the grid and the random ones: points where the caller expects a root
  // (another field's critical points nearby, say).
  std::vector<Eigen::Vector2d> extraSeeds;
};

// Where a run ended: x with F and dF/dx there. Not yet accepted: the caller decides.
struct NewtonRun {
  Eigen::Vector2d x;
  Eigen::Vector2d f;
  Eigen::Matrix2d j;
};

// One seed's run from an admissible x0: Newton steps, Levenberg-Marquardt steps
// -(J^T J + mu I)^{-1} J^T F where Newton fails, each with an Armijo backtracking line search on
// |F|^2 / 2 whose trials stay admissible and inside the box (a step that would leave it is first
// clipped at its edge). It keeps iterating past acceptThreshold while |F| still decreases, so
// that runs from different seeds end within rounding of each other (needed for merging,
// especially at degenerate roots where convergence is only linear). nullopt where F or J became
// undefined along the way. For a symmetric J this is bitwise the solver findCriticalPoints had
// before it was shared.
std::optional<NewtonRun> newtonRun(const PlanarSystem& system, const MultistartSearch& search,
                                   double tolerance, Eigen::Vector2d x0);

// A norm of dF/dx for acceptThreshold (the finders differ: symmetric or general J).
using MatrixNorm = double (*)(const Eigen::Matrix2d&);

// newtonRun from x0, kept when it ends at an admissible x with
// |F| <= acceptThreshold(tolerance, x, norm(J)).
std::optional<NewtonRun> acceptedRun(const PlanarSystem& system, const MultistartSearch& search,
                                     double tolerance, MatrixNorm norm, const Eigen::Vector2d& x0);

// The accepted runs from every admissible seed of multistartSeeds(search), merged (mergeRoot)
// in seed order. Throws std::invalid_argument naming `who` for a box that is not finite with
// lo <= hi, or a negative merge distance.
std::vector<NewtonRun> multistartRoots(const PlanarSystem& system, const MultistartSearch& search,
                                       double tolerance, MatrixNorm norm, const char* who);

// |F| below which a run counts as a root: tolerance * max(1, jNorm * max(1, |x|_inf)), i.e. no
// larger than a relative position error of `tolerance` would cause; absolute for well-scaled F
// near the origin. jNorm is a norm of dF/dx at x.
double acceptThreshold(double tolerance, const Eigen::Vector2d& x, double jNorm);

// Seeds: gridPerAxis^2 cell centres of the box (never on its boundary), then randomSeeds
// uniform points drawn from hb::Rng(seed). Deterministic for fixed options.
std::vector<Eigen::Vector2d> multistartSeeds(const MultistartSearch& search);

// Adds run to the merged roots: within mergeDistance of a known root, the better converged
// (smaller |F|) of the two is kept; ties keep the earlier one, so the result depends only on
// the order of the seeds.
void mergeRoot(std::vector<NewtonRun>& roots, const NewtonRun& run, double mergeDistance);

// The unit vector along v with its largest-magnitude component positive (ties: the first), so
// that eigenvectors come out with a deterministic sign.
Eigen::Vector2d canonicalSign(Eigen::Vector2d v);

bool inBox(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const Eigen::Vector2d& x);

}  // namespace hb
