// Equilibrium finder against closed forms: linear fields of every kind, the negated gradient of
// Example 5.2's single-barrier V (against findCriticalPoints), CBF-QP fields whose active set
// switches (Reis, Aguiar, Tabuada 2021: a boundary equilibrium whose stability depends on the
// gain; a goal on the constraint's boundary, where u has a kink), Khatib's potential field with
// its kink at the influence distance, fields without zeros, and the controllers of paper_ex52
// through equilibriaOfController.
#include "analysis/equilibria.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "analysis/critical_points.hpp"
#include "controllers/barrier_lyapunov.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

using Eigen::Matrix2d;
using Eigen::Vector2d;
using Kind = EquilibriumKind;

bool anywhere(const Vector2d&) {
  return true;
}

EquilibriumOptions box(double x0, double y0, double x1, double y1) {
  EquilibriumOptions o;
  o.lo = Vector2d(x0, y0);
  o.hi = Vector2d(x1, y1);
  o.gridPerAxis = 20;  // the fields below are simple; the map tests use the default search
  o.randomSeeds = 50;
  return o;
}

// |cos angle| between two directions (sign-free comparison of eigenvectors).
double alignment(const Vector2d& a, const Vector2d& b) {
  return std::abs(a.normalized().dot(b.normalized()));
}

int count(const std::vector<Equilibrium>& pts, Kind kind) {
  return static_cast<int>(std::count_if(pts.begin(), pts.end(),
                                        [kind](const Equilibrium& e) { return e.kind == kind; }));
}

// u = A (y - c): one equilibrium at c with J = A (off the origin, so nothing is exactly 0).
const Vector2d kCentre(0.3, -0.2);
std::vector<Equilibrium> linear(const Matrix2d& a) {
  const PlanarField u = [a](const Vector2d& y) { return Vector2d(a * (y - kCentre)); };
  return findEquilibria(u, anywhere, box(-2, -2, 2, 2));
}

Matrix2d m(double a, double b, double c, double d) {
  Matrix2d r;
  r << a, b, c, d;
  return r;
}

TEST(Equilibria, LinearStableNodeWithItsEigenvectors) {
  // Eigenvalues -3 (eigenvector (-1, 4)) and -1 (eigenvector (1, 0)), not orthogonal.
  const auto pts = linear(m(-1, 0.5, 0, -3));
  ASSERT_EQ(pts.size(), 1u);
  const Equilibrium& e = pts[0];
  EXPECT_EQ(e.kind, Kind::kStableNode);
  EXPECT_TRUE(e.asymptoticallyStable());
  EXPECT_NEAR((e.position - kCentre).norm(), 0.0, 1e-12);
  EXPECT_NEAR(e.eigenvaluesReal[0], -3.0, 1e-8);
  EXPECT_NEAR(e.eigenvaluesReal[1], -1.0, 1e-8);
  EXPECT_EQ(e.eigenvaluesImag, Vector2d::Zero());
  EXPECT_NEAR(alignment(e.stableDirection, Vector2d(-1, 4)), 1.0, 1e-8);  // fastest
  EXPECT_NEAR(alignment(e.unstableDirection, Vector2d(1, 0)), 1.0, 1e-8);
  EXPECT_GT(e.stableDirection.y(), 0.0);  // the sign rule: largest component positive
  EXPECT_NEAR((e.jacobian - m(-1, 0.5, 0, -3)).norm(), 0.0, 1e-8);
  EXPECT_LT(e.kinkRatio, 1e-6);
  EXPECT_FALSE(e.inJumpSet);
}

TEST(Equilibria, LinearFocusSaddleAndUnstableKinds) {
  const auto focus = linear(m(-1, -2, 2, -1));  // -1 +- 2i
  ASSERT_EQ(focus.size(), 1u);
  EXPECT_EQ(focus[0].kind, Kind::kStableFocus);
  EXPECT_NEAR(focus[0].eigenvaluesReal[0], -1.0, 1e-8);
  EXPECT_NEAR(focus[0].eigenvaluesReal[1], -1.0, 1e-8);
  EXPECT_NEAR(focus[0].eigenvaluesImag[0], -2.0, 1e-8);
  EXPECT_NEAR(focus[0].eigenvaluesImag[1], 2.0, 1e-8);
  EXPECT_EQ(focus[0].stableDirection, Vector2d::Zero());  // no real eigenvectors

  const auto saddle = linear(m(1, 2, 0, -2));  // -2 along (-2, 3), +1 along (1, 0)
  ASSERT_EQ(saddle.size(), 1u);
  const Equilibrium& s = saddle[0];
  EXPECT_EQ(s.kind, Kind::kSaddle);
  EXPECT_FALSE(s.asymptoticallyStable());
  EXPECT_NEAR(s.eigenvaluesReal[0], -2.0, 1e-8);
  EXPECT_NEAR(s.eigenvaluesReal[1], 1.0, 1e-8);
  EXPECT_NEAR((s.stableDirection - Vector2d(-2, 3).normalized()).norm(), 0.0, 1e-8);
  EXPECT_NEAR((s.unstableDirection - Vector2d(1, 0)).norm(), 0.0, 1e-8);
  EXPECT_STREQ(toString(s.kind), "saddle");

  EXPECT_EQ(linear(m(1, -0.5, 0, 3))[0].kind, Kind::kUnstableNode);
  EXPECT_EQ(linear(m(1, 2, -2, 1))[0].kind, Kind::kUnstableFocus);
  const auto star = linear(m(-2, 0, 0, -2));  // repeated eigenvalue: a stable (star) node
  ASSERT_EQ(star.size(), 1u);
  EXPECT_EQ(star[0].kind, Kind::kStableNode);
  EXPECT_NEAR(star[0].eigenvaluesReal[0], -2.0, 1e-8);
}

TEST(Equilibria, CenterAndDegeneratePointsAreNotClassifiedAsStable) {
  const auto center = linear(m(0, -1, 1, 0));  // +- i
  ASSERT_EQ(center.size(), 1u);
  EXPECT_EQ(center[0].kind, Kind::kCenter);
  EXPECT_NEAR(center[0].eigenvaluesImag[1], 1.0, 1e-8);

  // Isolated, J = diag(0, -1) at the point: u = (-(x - 0.3)^3, -(y + 0.2)).
  const PlanarField cubic = [](const Vector2d& y) {
    return Vector2d(-std::pow(y.x() - kCentre.x(), 3), -(y.y() - kCentre.y()));
  };
  const auto deg = findEquilibria(cubic, anywhere, box(-2, -2, 2, 2));
  ASSERT_EQ(deg.size(), 1u);  // linear convergence still merges to one point
  EXPECT_EQ(deg[0].kind, Kind::kDegenerate);
  EXPECT_NEAR((deg[0].position - kCentre).norm(), 0.0, 1e-5);

  // A singular linear field vanishes on a line: every point found is on it, and degenerate.
  const auto line = linear(m(-1, 0, 0, 0));
  ASSERT_GE(line.size(), 2u);
  for (const Equilibrium& e : line) {
    EXPECT_EQ(e.kind, Kind::kDegenerate);
    EXPECT_NEAR(e.position.x(), kCentre.x(), 1e-9);
  }
}

// ---------------------------------------------------------------------------------------------
// The negated gradient of paper_ex52's single-barrier V has findCriticalPoints' points.

struct Ex52 {
  EnvironmentSpec env = hb::testing::shippedMap("paper_ex52");
  MapFields fields = buildMapFields(env);
  PlanarDomain free() const {
    return [this](const Vector2d& y) { return fields.obstacles->clearance(y).distance > 0; };
  }
  EquilibriumOptions options() const {
    EquilibriumOptions o;
    o.lo = env.boundsLo;
    o.hi = env.boundsHi;
    return o;
  }
};

const Ex52& ex52() {
  static const Ex52 e;
  return e;
}

TEST(Equilibria, NegatedGradientHasTheCriticalPointsWithNegatedEigenvalues) {
  const Ex52& m = ex52();
  const BarrierLyapunov v(m.env.target, m.fields.barrierClearance, m.fields.barrier);
  const PlanarField u = [&v](const Vector2d& y) {
    Vec x(2), g(2);
    x << y.x(), y.y();
    if (!std::isfinite(v.valueAndGradient(x, g)))
      return Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()).eval();
    return Vector2d(-g[0], -g[1]);
  };
  CriticalPointOptions co;
  co.lo = m.env.boundsLo;
  co.hi = m.env.boundsHi;
  const auto critical = findCriticalPoints(v, m.free(), co);
  const auto equilibria = findEquilibria(u, m.free(), m.options());
  ASSERT_EQ(critical.size(), 2u);  // the target and the saddle behind the disk
  ASSERT_EQ(equilibria.size(), critical.size());
  // Both sorted by kind: minimum / stable node first, saddle second.
  for (std::size_t i = 0; i < critical.size(); ++i) {
    const CriticalPoint& c = critical[i];
    const Equilibrium& e = equilibria[i];
    EXPECT_EQ(e.kind, c.kind == CriticalKind::kMinimum ? Kind::kStableNode : Kind::kSaddle);
    EXPECT_NEAR((e.position - c.position).norm(), 0.0, 1e-9);
    // J = -H: the ascending eigenvalues of J are those of H negated, in reverse order.
    EXPECT_NEAR(e.eigenvaluesReal[0], -c.eigenvalues[1], 1e-5 * std::abs(c.eigenvalues[1]));
    EXPECT_NEAR(e.eigenvaluesReal[1], -c.eigenvalues[0], 1e-5 * std::abs(c.eigenvalues[0]));
    if (c.kind == CriticalKind::kSaddle) {
      EXPECT_NEAR(alignment(e.stableDirection, c.stableDirection), 1.0, 1e-8);
      EXPECT_NEAR(alignment(e.unstableDirection, c.unstableDirection), 1.0, 1e-8);
      EXPECT_NEAR(e.position.x(), 0.6008449, 1e-6);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// CBF-QP safety filters in closed form: min |u - u_nom|^2 s.t. grad h . u >= -alpha h with one
// constraint, |grad h| = 1, u_nom = -K y (goal at the origin): u = u_nom + max(0, -(n . u_nom +
// alpha h)) n. u switches between the two expressions along a curve.

struct CbfQp {
  Matrix2d k;
  double alpha;
  Vector2d c;  // disk centre; radius r; h = |y - c| - r, n = (y - c) / |y - c|
  double r;
  Vector2d operator()(const Vector2d& y) const {
    const Vector2d nominal = -k * y;
    const Vector2d n = (y - c).normalized();
    const double h = (y - c).norm() - r;
    return nominal + std::max(0.0, -(n.dot(nominal) + alpha * h)) * n;
  }
};

// Reis, Aguiar, Tabuada (2021) on a disk of radius r = 1 centred at (L, 0) = (2, 0), K =
// diag(k1, k2): the boundary equilibrium behind the disk, y* = (L + r, 0), has J = diag(-alpha,
// k1 (L + r) / r - k2); it is a saddle for k2 < k1 (L + r) / r = 3 and asymptotically stable
// above. Then two more boundary equilibria appear at cos(theta) = k1 L / ((k2 - k1) r), with
// eigenvalues -alpha and sigma / r - t^T K t (sigma = n . K y, t the tangent): saddles.
TEST(Equilibria, CbfQpBoundaryEquilibriumIsASaddleBelowTheGainThreshold) {
  const CbfQp qp{m(1, 0, 0, 2), 1.5, Vector2d(2, 0), 1.0};
  const auto pts = findEquilibria(qp, anywhere, box(-2, -3, 6, 3));
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[0].kind, Kind::kStableNode);  // the goal
  EXPECT_NEAR(pts[0].position.norm(), 0.0, 1e-10);
  const Equilibrium& s = pts[1];
  ASSERT_EQ(s.kind, Kind::kSaddle);
  EXPECT_NEAR((s.position - Vector2d(3, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(s.eigenvaluesReal[0], -1.5, 1e-6);
  EXPECT_NEAR(s.eigenvaluesReal[1], 1.0 * 3.0 / 1.0 - 2.0, 1e-6);
  EXPECT_NEAR(alignment(s.stableDirection, Vector2d(1, 0)), 1.0, 1e-8);  // across the boundary
  EXPECT_NEAR(alignment(s.unstableDirection, Vector2d(0, 1)), 1.0, 1e-8);
  EXPECT_LT(s.kinkRatio, 1e-3);  // strictly active there: smooth
}

TEST(Equilibria, CbfQpBoundaryEquilibriumIsStableAboveTheGainThreshold) {
  const double k1 = 1, k2 = 5, alpha = 1.5, L = 2, r = 1;
  const CbfQp qp{m(k1, 0, 0, k2), alpha, Vector2d(L, 0), r};
  const auto pts = findEquilibria(qp, anywhere, box(-2, -3, 6, 3));
  ASSERT_EQ(pts.size(), 4u);
  ASSERT_EQ(count(pts, Kind::kStableNode), 2);
  ASSERT_EQ(count(pts, Kind::kSaddle), 2);
  EXPECT_NEAR(pts[0].position.norm(), 0.0, 1e-10);  // the goal, then the deadlock
  const Equilibrium& trap = pts[1];
  EXPECT_NEAR((trap.position - Vector2d(L + r, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(trap.eigenvaluesReal[0], k1 * (L + r) / r - k2, 1e-6);  // -2
  EXPECT_NEAR(trap.eigenvaluesReal[1], -alpha, 1e-6);
  const double cosT = k1 * L / ((k2 - k1) * r), sinT = std::sqrt(1 - cosT * cosT);
  for (int i = 2; i < 4; ++i) {
    const Equilibrium& s = pts[static_cast<std::size_t>(i)];
    const double side = i == 2 ? -1.0 : 1.0;  // sorted by x, then y
    const Vector2d n(cosT, side * sinT), t(-side * sinT, cosT);
    EXPECT_NEAR((s.position - (Vector2d(L, 0) + r * n)).norm(), 0.0, 1e-9);
    const Matrix2d k = m(k1, 0, 0, k2);
    const double sigma = n.dot(k * s.position);
    const double tangential = sigma / r - t.dot(k * t);
    EXPECT_NEAR(s.eigenvaluesReal[0], -alpha, 1e-6);
    EXPECT_NEAR(s.eigenvaluesReal[1], tangential, 1e-6);
    EXPECT_NEAR(alignment(s.unstableDirection, t), 1.0, 1e-7);
    // J in the basis (n, t) is lower triangular: the stable eigenvector is n + v t.
    const double v = t.dot(k * n) / (tangential + alpha);
    EXPECT_NEAR(alignment(s.stableDirection, n + v * t), 1.0, 1e-7);
  }
  // The boundary equilibria lie on h = 0: a domain that excludes it (h > 0, as free space is
  // open) still finds them, from inside, with the same classification.
  const PlanarDomain safe = [&](const Vector2d& y) { return (y - Vector2d(L, 0)).norm() > r; };
  const auto open = findEquilibria(qp, safe, box(-2, -3, 6, 3));
  ASSERT_EQ(open.size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(open[i].kind, pts[i].kind);
    EXPECT_NEAR((open[i].position - pts[i].position).norm(), 0.0, 1e-9);
  }
}

// The goal on the boundary of the half-plane y2 >= 0 (h = y2): for y2 > 0 the constraint is
// active (k2 > alpha) and u2 = -alpha y2, below it u = -K y. The zero sits on the switching line
// and u has a kink there: the one-sided derivatives of u2 along y2 are -alpha and -k2.
TEST(Equilibria, ZeroOnASwitchingLineIsReportedNonsmooth) {
  const double k1 = 1, k2 = 3, alpha = 0.5;
  const auto halfPlane = [&](double a) {
    return [k1, k2, a](const Vector2d& y) {
      const Vector2d nominal(-k1 * y.x(), -k2 * y.y());
      const double viol = -(nominal.y() + a * y.y());
      return Vector2d(nominal.x(), nominal.y() + std::max(0.0, viol));
    };
  };
  const auto kinked = findEquilibria(halfPlane(alpha), anywhere, box(-2, -2, 2, 2));
  ASSERT_EQ(kinked.size(), 1u);
  const Equilibrium& e = kinked[0];
  EXPECT_EQ(e.kind, Kind::kNonsmooth);
  EXPECT_FALSE(e.asymptoticallyStable());  // not claimed from an averaged Jacobian
  EXPECT_NEAR(e.position.norm(), 0.0, 1e-9);
  EXPECT_NEAR(e.kinkRatio, (k2 - alpha) / std::max(k1, 0.5 * (k2 + alpha)), 1e-6);
  EXPECT_EQ(e.stableDirection, Vector2d::Zero());
  // alpha = k2: the constraint never changes u, the field is linear again.
  const auto smooth = findEquilibria(halfPlane(k2), anywhere, box(-2, -2, 2, 2));
  ASSERT_EQ(smooth.size(), 1u);
  EXPECT_EQ(smooth[0].kind, Kind::kStableNode);
  EXPECT_EQ(smooth[0].kinkRatio, 0.0);
}

// Khatib's potential field for a disk (centre (1, 0), radius r = 0.2): u = -(y - g) +
// eta (1/rho - 1/rho0) / rho^2 n within rho < rho0 of the surface. d/drho of the repulsion is
// -1/rho0^4 at rho0, so u has a kink on the circle rho = rho0. With the goal (1.7, 0) exactly on
// it the goal is reported nonsmooth (one-sided du1/dy1 = -1 - eta / rho0^4 and -1), and the
// saddle behind the disk, inside the influence region, is smooth.
TEST(Equilibria, PotentialFieldKinkAtTheInfluenceDistance) {
  const double r = 0.2, rho0 = 0.5, eta = 0.1;
  const Vector2d c(1, 0), g(1 + r + rho0, 0);
  const PlanarField u = [&](const Vector2d& y) {
    const double rho = (y - c).norm() - r;
    if (!(rho > 0)) return Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()).eval();
    Vector2d v = -(y - g);
    if (rho < rho0) v += eta * (1 / rho - 1 / rho0) / (rho * rho) * (y - c).normalized();
    return v;
  };
  const auto pts = findEquilibria(u, anywhere, box(-1, -1.5, 4, 1.5));
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[0].kind, Kind::kSaddle);
  EXPECT_NEAR(pts[0].position.y(), 0.0, 1e-12);
  EXPECT_LT(pts[0].position.x(), c.x() - r);
  EXPECT_GT(pts[0].position.x(), c.x() - r - rho0);
  EXPECT_EQ(pts[1].kind, Kind::kNonsmooth);
  EXPECT_NEAR((pts[1].position - g).norm(), 0.0, 1e-12);
  const double inside = -1 - eta / std::pow(rho0, 4), outside = -1;
  EXPECT_NEAR(pts[1].kinkRatio, (outside - inside) / std::abs(0.5 * (inside + outside)), 1e-4);
}

TEST(Equilibria, FieldsWithoutZerosGiveNone) {
  const PlanarField drift = [](const Vector2d& y) { return Vector2d(1.0, 0.3 * std::sin(y.x())); };
  EXPECT_TRUE(findEquilibria(drift, anywhere, box(-3, -3, 3, 3)).empty());
  // u jumps across x = 0 from (-1, .) to (1, .): the central difference there is huge, |u|
  // never small; a sliding (Filippov) equilibrium is not a zero of u.
  const PlanarField jump = [](const Vector2d& y) {
    return Vector2d(y.x() >= 0 ? 1.0 : -1.0, -y.y());
  };
  EXPECT_TRUE(findEquilibria(jump, anywhere, box(-3, -3, 3, 3)).empty());
  // Undefined (NaN) around the only zero of u = -y: the caller's field says where it exists.
  const PlanarField holed = [](const Vector2d& y) {
    if (y.norm() < 0.5) return Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()).eval();
    return Vector2d(-y);
  };
  EXPECT_TRUE(findEquilibria(holed, anywhere, box(-3, -3, 3, 3)).empty());
}

// u1 jumps at y1 = 0 from y1 - 1 (left) to y1 + gap (right). The central difference there is
// about 1 / (2 step), which lifts the residual threshold above gap = 1e-5: only the re-check
// (|u| does not shrink on a smaller ring) keeps the point out. With gap = 0, u(0) = 0 exactly,
// but u jumps there: the documented limit, no linear classification exists, it is left out.
TEST(Equilibria, NearZeroAtAJumpOfUIsRejectedByTheRecheck) {
  for (const double gap : {1e-5, 0.0}) {
    const PlanarField u = [gap](const Vector2d& y) {
      return Vector2d(y.x() >= 0 ? y.x() + gap : y.x() - 1, -y.y());
    };
    EXPECT_TRUE(findEquilibria(u, anywhere, box(-2, -2, 2, 2)).empty()) << gap;
  }
}

TEST(Equilibria, DeterministicForFixedSeed) {
  const CbfQp qp{m(1, 0, 0, 5), 1.5, Vector2d(2, 0), 1.0};
  EquilibriumOptions o = box(-2, -3, 6, 3);
  o.gridPerAxis = 4;  // mostly random seeds, so the seed matters
  o.randomSeeds = 400;
  o.seed = 99;
  const auto a = findEquilibria(qp, anywhere, o);
  const auto b = findEquilibria(qp, anywhere, o);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), 4u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].kind, b[i].kind);
    EXPECT_EQ(a[i].position, b[i].position);  // bitwise
    EXPECT_EQ(a[i].jacobian, b[i].jacobian);
    EXPECT_EQ(a[i].stableDirection, b[i].stableDirection);
  }
  o.seed = 7;  // other seeds: the same points to convergence accuracy
  const auto c = findEquilibria(qp, anywhere, o);
  ASSERT_EQ(c.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_NEAR((c[i].position - a[i].position).norm(), 0.0, 1e-9);
}

TEST(Equilibria, RejectsInvalidOptions) {
  const PlanarField u = [](const Vector2d& y) { return Vector2d(-y); };
  EXPECT_THROW(findEquilibria(u, anywhere, box(1, 0, 0, 1)), std::invalid_argument);
  EquilibriumOptions o = box(0, 0, 1, 1);
  o.jacobianStep = 0;
  EXPECT_THROW(findEquilibria(u, anywhere, o), std::invalid_argument);
  o = box(0, 0, 1, 1);
  o.lo.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(findEquilibria(u, anywhere, o), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Controllers in a fixed mode.

// Two modes: mode q drives to c_q = (+-1, 0); mode 0 flows only where x <= 0.5 (so its own
// equilibrium (1, 0) is not a flowing one), mode 1 everywhere, and its jump set is x <= -0.5
// (the controller leaves mode 1 at its equilibrium (-1, 0)).
class TwoModes final : public Controller {
 public:
  std::string name() const override { return "two-modes"; }
  int numModes() const override { return 2; }
  void control(const Vec& y, int q, Vec& u) const override {
    u.resize(2);
    u << -(y[0] - (q == 0 ? 1.0 : -1.0)), -y[1];
  }
  double flowSetValue(const Vec& y, int q) const override { return q == 0 ? y[0] - 0.5 : -1.0; }
  double jumpSetValue(const Vec& y, int q) const override { return q == 1 ? y[0] + 0.5 : 1.0; }
};

TEST(EquilibriaOfController, KeepsFlowingPointsAndSaysWhichLieInTheJumpSet) {
  const TwoModes c;
  EXPECT_TRUE(equilibriaOfController(c, 0, anywhere, box(-2, -2, 2, 2)).empty());
  const auto one = equilibriaOfController(c, 1, anywhere, box(-2, -2, 2, 2));
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR((one[0].position - Vector2d(-1, 0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(one[0].kind, Kind::kStableNode);
  EXPECT_TRUE(one[0].inJumpSet);
  EXPECT_THROW(equilibriaOfController(c, 2, anywhere, box(-2, -2, 2, 2)), std::invalid_argument);
  EXPECT_THROW(equilibriaOfController(c, -1, anywhere, box(-2, -2, 2, 2)), std::invalid_argument);
}

TEST(EquilibriaOfController, SingleBarrierOnPaperEx52HasTheSaddleBehindTheDisk) {
  const Ex52& m = ex52();
  ControllerSpec spec;
  spec.kind = "single-barrier";
  const Problem p = makeMapProblem(m.env, m.fields, spec);
  const auto pts = equilibriaOfController(*p.controller, 0, m.free(), m.options());
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[0].kind, Kind::kStableNode);
  EXPECT_NEAR((pts[0].position - m.env.target).norm(), 0.0, 1e-9);
  const Equilibrium& s = pts[1];
  ASSERT_EQ(s.kind, Kind::kSaddle);
  // The saddle of HasOneSaddleBehindTheObstacle (test_example52.cpp): on the axis at 0.6008.
  EXPECT_NEAR(s.position.x(), 0.6008449, 1e-6);
  EXPECT_NEAR(s.position.y(), 0.0, 1e-9);
  EXPECT_NEAR(alignment(s.unstableDirection, Vector2d(0, 1)), 1.0, 1e-8);
  EXPECT_NEAR(alignment(s.stableDirection, Vector2d(1, 0)), 1.0, 1e-8);
  for (const Equilibrium& e : pts) EXPECT_FALSE(e.inJumpSet);  // a pure state feedback
}

TEST(EquilibriaOfController, HybridOnPaperEx52FlowsToNoEquilibriumButTheTarget) {
  const Ex52& m = ex52();
  const auto c = makeBladeHybrid(m.env, m.fields, mapHysteresis(m.env, {}));
  ASSERT_EQ(c->numModes(), 2);
  for (int q = 0; q < 2; ++q) {
    const auto pts = equilibriaOfController(*c, q, m.free(), m.options());
    ASSERT_EQ(pts.size(), 1u) << "mode " << q;
    EXPECT_EQ(pts[0].kind, Kind::kStableNode);
    EXPECT_NEAR((pts[0].position - m.env.target).norm(), 0.0, 1e-9);
    EXPECT_FALSE(pts[0].inJumpSet);
  }
}

}  // namespace
}  // namespace hb
