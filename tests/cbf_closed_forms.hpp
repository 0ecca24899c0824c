// Boundary equilibria of the CBF-QP safety filter around one disk: the closed-form counterpart,
// for the filter of controllers/cbf_qp_controller.hpp, of Reis, Aguiar and Tabuada, "Control
// barrier function based quadratic programs introduce undesirable asymptotically stable
// equilibria" (IEEE L-CSS 2021, arXiv 2003.07819), which tests/test_cbf_qp.cpp checks the
// filter against. Plane, metres, seconds.
//
// Setting: x' = u, u_nom = -K (x - x_g) with K symmetric positive definite, one disk obstacle of
// centre c and radius r (the obstacle grown by the vehicle radius), u = argmin |u - u_nom|^2
// subject to grad h . u >= -alpha h. Where the constraint is active,
//   u(x) = -P(x) K (x - x_g) - alpha h(x) grad h(x) / |grad h(x)|^2,  P = I - n n^T,
// n = (x - c)/|x - c|. An equilibrium with the constraint active has u = 0, so h = 0 (on the
// circle, x* = c + r n) and K (x* - x_g) = lambda n with multiplier lambda = n^T K (x* - x_g) > 0.
// Its Jacobian, in the basis (n, t) with t the tangent, is lower triangular:
//   J = [ -alpha, 0 ; -t^T K n, lambda / r - t^T K t ],
// so the eigenvalues are -alpha (across the boundary) and lambda / r - t^T K t (along it), and
// x* is asymptotically stable iff  t^T K t > lambda / r.
// For x_g behind the disk (e = (c - x_g)/D, D = |c - x_g| > r) and e an eigenvector of K, the
// equilibrium sits at x* = c + r e (on the side facing away from the goal), lambda = k_e (D + r)
// with k_e = e^T K e, k_t = t^T K t, and
//   tangential eigenvalue = k_e (D + r)/r - k_t:  a saddle for K = k I (eigenvalue k D / r > 0,
//   only the axis deadlocks), asymptotically stable iff k_t / k_e > 1 + D / r.
//
// Barrier choice. The paper works with CLF-CBF QPs and, as far as we could read it, quadratic
// barriers such as h = |x - c|^2 - r^2; the controller uses the distance h = |x - c| - r (what FCL
// gives for any shape). Both have the same zero set and the same normal, alpha h / |grad h| agrees
// to first order at h = 0 (alpha (|x-c|^2 - r^2) / (2|x - c|) = alpha (|x - c| - r) + O(h^2)), so
// the equilibria, multipliers, Jacobians and the stability condition are identical; only the flow
// away from the boundary differs. diskFilterVelocity() gives both in closed form so the tests check
// it.
#pragma once

#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "environments/environment_spec.hpp"

namespace hb {

struct DiskCbfProblem {
  Point2 centre = Point2::Zero();
  double radius = 1.0;  // m, > 0: obstacle radius plus vehicle radius
  Point2 goal = Point2::Zero();
  Eigen::Matrix2d gain = Eigen::Matrix2d::Identity();  // K, 1/s
  double alpha = 1.0;                                  // 1/s
};

enum class DiskBarrier {
  kDistance,  // h = |x - c| - r (the controller's)
  kSquared,   // h = |x - c|^2 - r^2
};

struct BoundaryEquilibrium {
  Point2 position = Point2::Zero();
  Point2 normal = Point2::Zero();                      // n, outward
  Point2 tangent = Point2::Zero();                     // t, n rotated by +90 degrees
  double multiplier = 0.0;                             // lambda = n^T K (x* - x_g) > 0, 1/s x m
  Eigen::Matrix2d jacobian = Eigen::Matrix2d::Zero();  // d u / d x at x*, world frame
  double normalEigenvalue = 0.0;                       // -alpha
  double tangentialEigenvalue = 0.0;                   // lambda / r - t^T K t
  bool asymptoticallyStable() const { return tangentialEigenvalue < 0 && normalEigenvalue < 0; }
};

namespace cbf_closed_forms_detail {

inline Point2 perp(const Point2& n) {
  return Point2(-n.y(), n.x());
}

// t(theta)^T K (c + r n(theta) - x_g): zero at an equilibrium candidate.
inline double tangentialResidual(const DiskCbfProblem& p, double theta) {
  const Point2 n(std::cos(theta), std::sin(theta));
  return perp(n).dot(p.gain * (p.centre + p.radius * n - p.goal));
}

}  // namespace cbf_closed_forms_detail

// The filter's velocity for the one disk in closed form (no FCL), either barrier.
inline Point2 diskFilterVelocity(const DiskCbfProblem& p, const Point2& x,
                                 DiskBarrier barrier = DiskBarrier::kDistance) {
  const Point2 v = x - p.centre;
  const double rho = v.norm();
  const Point2 uNom = -p.gain * (x - p.goal);
  const Point2 g = barrier == DiskBarrier::kDistance ? Point2(v / rho) : Point2(2.0 * v);
  const double h =
      barrier == DiskBarrier::kDistance ? rho - p.radius : rho * rho - p.radius * p.radius;
  const double lambda = (-p.alpha * h - g.dot(uNom)) / g.squaredNorm();
  return lambda > 0 ? Point2(uNom + lambda * g) : uNom;
}

// The equilibrium at angle position x = c + r n with its Jacobian and eigenvalues (closed form).
inline BoundaryEquilibrium equilibriumAt(const DiskCbfProblem& p, const Point2& normal) {
  BoundaryEquilibrium e;
  e.normal = normal.normalized();
  e.tangent = cbf_closed_forms_detail::perp(e.normal);
  e.position = p.centre + p.radius * e.normal;
  e.multiplier = e.normal.dot(p.gain * (e.position - p.goal));
  const Eigen::Matrix2d proj = Eigen::Matrix2d::Identity() - e.normal * e.normal.transpose();
  e.jacobian =
      -proj * p.gain + (e.multiplier / p.radius) * proj - p.alpha * e.normal * e.normal.transpose();
  e.normalEigenvalue = -p.alpha;
  e.tangentialEigenvalue = e.multiplier / p.radius - e.tangent.dot(p.gain * e.tangent);
  return e;
}

// x* = c + r e, e = (c - x_g)/|c - x_g|. Throws std::invalid_argument unless |c - x_g| > r and
// e is an eigenvector of K (then it is an equilibrium; otherwise use boundaryEquilibria()).
inline BoundaryEquilibrium axisEquilibrium(const DiskCbfProblem& p) {
  const Point2 w = p.centre - p.goal;
  const double d = w.norm();
  if (!(d > p.radius))
    throw std::invalid_argument("axisEquilibrium: the goal must lie outside the disk");
  const Point2 e = w / d;
  const Point2 ke = p.gain * e;
  if (std::abs(cbf_closed_forms_detail::perp(e).dot(ke)) > 1e-12 * ke.norm())
    throw std::invalid_argument(
        "axisEquilibrium: (c - x_g) is not an eigenvector of K; use boundaryEquilibria");
  return equilibriumAt(p, e);
}

// x* = c + r e, e = (c - x_g)/|c - x_g|. Throws std::invalid_argument unless |c - x_g| > r and
inline std::vector<BoundaryEquilibrium> boundaryEquilibria(const DiskCbfProblem& p) {
  std::vector<BoundaryEquilibrium> out;
  constexpr int kSamples = 4096;
  const double step = 2.0 * M_PI / kSamples;
  double a = 0.0, fa = cbf_closed_forms_detail::tangentialResidual(p, a);
  for (int i = 1; i <= kSamples; ++i) {
    double b = i * step, fb = cbf_closed_forms_detail::tangentialResidual(p, b);
    double root = NAN;
    if (fa == 0.0) {
      root = a;
    } else if ((fa < 0) != (fb < 0) && fb != 0.0) {
      double lo = a, hi = b, flo = fa;
      for (int it = 0; it < 200 && hi - lo > 1e-16; ++it) {
        const double mid = 0.5 * (lo + hi),
                     fm = cbf_closed_forms_detail::tangentialResidual(p, mid);
        if ((fm < 0) == (flo < 0)) {
          lo = mid;
          flo = fm;
        } else {
          hi = mid;
        }
      }
      root = 0.5 * (lo + hi);
    }
    if (std::isfinite(root)) {
      const BoundaryEquilibrium e = equilibriumAt(p, Point2(std::cos(root), std::sin(root)));
      if (e.multiplier > 0) out.push_back(e);
    }
    a = b;
    fa = fb;
  }
  return out;
}

// The paper's gain condition for the axis equilibrium, K diagonal in (e, t): asymptotically
// stable iff k_t / k_e > criticalGainRatio = 1 + D / r.
inline double criticalGainRatio(const DiskCbfProblem& p) {
  return 1.0 + (p.centre - p.goal).norm() / p.radius;
}

}  // namespace hb
