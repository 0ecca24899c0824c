#include "controllers/navigation_function.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "controllers/gradient_controller.hpp"

namespace hb {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxKappa = 1e4;
constexpr double kMaxSpeed = 1e3;

// ln(e^a + e^b) without overflow; -inf + -inf = -inf.
double logAddExp(double a, double b) {
  const double hi = std::max(a, b), lo = std::min(a, b);
  if (hi == -kInf) return -kInf;
  return hi + std::log1p(std::exp(lo - hi));
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// How a map's sphere world is named in the reasons it is refused (the words differ by
// dimension: disk and circle, ball and sphere).
struct SphereWorldWords {
  const char* shape;          // "circle", "sphere"
  const char* boundaryClash;  // what a grown ball does to the workspace boundary
  const char* targetOutside;  // the whole reason for a target outside the free space
};

// Why the balls (grown) in the workspace ws (shrunk) are no sphere world, or nullopt.
std::optional<std::string> sphereWorldProblem(const Vec& target, const SphereBall& ws,
                                              const std::vector<SphereBall>& balls,
                                              const std::vector<std::string>& names,
                                              const SphereWorldWords& words) {
  for (std::size_t i = 0; i < balls.size(); ++i) {
    const SphereBall& a = balls[i];
    if ((a.center - ws.center).norm() + a.radius >= ws.radius)
      return "not a sphere world: obstacle '" + names[i] + "' (grown by the vehicle radius) " +
             words.boundaryClash;
    for (std::size_t k = i + 1; k < balls.size(); ++k) {
      if ((a.center - balls[k].center).norm() > a.radius + balls[k].radius) continue;
      return "not a sphere world: obstacles '" + names[i] + "' and '" + names[k] +
             "' (grown by the vehicle radius) overlap or touch";
    }
  }
  const NavigationFunction phi(target, ws, balls, 1.0);
  if (!(phi.domainClearance(target) > 0)) return std::string(words.targetOutside);
  return std::nullopt;
}

const SphereWorldWords kDiskWords{
    "circle", "touches or crosses the workspace circle",
    "the target is not in the free space (inside an obstacle or on a boundary)"};
const SphereWorldWords kBallWords{
    "sphere", "touches or leaves the workspace ball inscribed in the bounds",
    "the target is not in the sphere world's free space (inside an obstacle, on a boundary or "
    "outside the workspace ball inscribed in the bounds)"};

}  // namespace

NavigationFunction::NavigationFunction(const Vec& target, const SphereBall& workspace,
                                       std::vector<SphereBall> obstacles, double kappa)
    : target_(target), workspace_(workspace), obstacles_(std::move(obstacles)), kappa_(kappa) {
  if (!(kappa_ > 0) || !std::isfinite(kappa_))
    throw std::invalid_argument("kappa: must be > 0 (got " + num(kappa_) + ")");
  if (dimension() != 2 && dimension() != 3)
    throw std::invalid_argument("a navigation function in R^2 or R^3");
  if (!(workspace_.radius > 0)) throw std::invalid_argument("workspace radius must be > 0");
  if (workspace_.center.size() != dimension())
    throw std::invalid_argument("the workspace centre's dimension is not the target's");
  for (const SphereBall& o : obstacles_) {
    if (!(o.radius > 0)) throw std::invalid_argument("obstacle radius must be > 0");
    if (o.center.size() != dimension())
      throw std::invalid_argument("an obstacle centre's dimension is not the target's");
  }
}

// beta is a product of M + 1 factors; the product in double is exact enough and one log is
// cheaper than M + 1, but it can under- or overflow on extreme maps: then the sum of logs.
template <int N>
bool NavigationFunction::logBetaN(const Vec& pv, double& lnBeta,
                                  Eigen::Matrix<double, N, 1>* gradOverBeta) const {
  using P = Eigen::Matrix<double, N, 1>;
  const P p = pv.head<N>();
  const P d0 = p - workspace_.center.head<N>();
  const double n0 = d0.norm();
  const double b0 = (workspace_.radius - n0) * (workspace_.radius + n0);
  if (!(b0 > 0)) return false;
  double product = b0, sumLog = 0.0;
  if (gradOverBeta) *gradOverBeta = -2.0 * d0 / b0;
  for (const SphereBall& o : obstacles_) {
    const P di = p - o.center.head<N>();
    const double ni = di.norm();
    const double bi = (ni - o.radius) * (ni + o.radius);
    if (!(bi > 0)) return false;
    if (bi > 1e-100 && bi < 1e100 && product > 1e-100 && product < 1e100) {
      product *= bi;  // stays well inside the normal range
    } else {
      sumLog += std::log(product) + std::log(bi);
      product = 1.0;
    }
    if (gradOverBeta) *gradOverBeta += 2.0 * di / bi;
  }
  lnBeta = sumLog + std::log(product);
  return true;
}

bool NavigationFunction::logBeta(const Vec& p, double& lnBeta, Vec* gradOverBeta) const {
  if (dimension() == 2) {
    Eigen::Vector2d g;
    const bool in = logBetaN<2>(p, lnBeta, gradOverBeta ? &g : nullptr);
    if (in && gradOverBeta) *gradOverBeta = g;
    return in;
  }
  Eigen::Vector3d g;
  const bool in = logBetaN<3>(p, lnBeta, gradOverBeta ? &g : nullptr);
  if (in && gradOverBeta) *gradOverBeta = g;
  return in;
}

template <int N>
double NavigationFunction::logValueN(const Vec& p) const {
  double lnBeta = 0.0;
  if (!logBetaN<N>(p, lnBeta, nullptr)) return kInf;
  const double lnGamma = std::log((p.head<N>() - target_.head<N>()).squaredNorm());
  // <= 0 exactly (L >= kappa ln gamma); min() keeps rounding from putting phi a hair above 1.
  return std::min(0.0, lnGamma - logAddExp(kappa_ * lnGamma, lnBeta) / kappa_);
}

double NavigationFunction::logValue(const Vec& p) const {
  return dimension() == 2 ? logValueN<2>(p) : logValueN<3>(p);
}

double NavigationFunction::value(const Vec& q) const {
  const double l = logValue(q);
  return l == kInf ? kInf : std::exp(l);
}

void NavigationFunction::gradient(const Vec& q, Vec& g) const {
  valueAndGradient(q, g);
}

template <int N>
double NavigationFunction::valueAndGradientN(const Vec& p, Vec& g) const {
  using P = Eigen::Matrix<double, N, 1>;
  double lnBeta = 0.0;
  P gradBetaOverBeta;
  if (!logBetaN<N>(p, lnBeta, &gradBetaOverBeta)) return kInf;
  const P e = p.head<N>() - target_.head<N>();
  const double lnGamma = std::log(e.squaredNorm());  // -inf at the target: phi = 0, grad = 0
  const double L = logAddExp(kappa_ * lnGamma, lnBeta);
  const double phi = std::exp(std::min(0.0, lnGamma - L / kappa_));
  const double oneMinusW = std::exp(lnBeta - L);  // beta / (gamma^kappa + beta), no cancellation
  const P grad = oneMinusW * (2.0 * std::exp(-L / kappa_) * e - (phi / kappa_) * gradBetaOverBeta);
  g = grad;
  return phi;
}

double NavigationFunction::valueAndGradient(const Vec& p, Vec& g) const {
  return dimension() == 2 ? valueAndGradientN<2>(p, g) : valueAndGradientN<3>(p, g);
}

double NavigationFunction::domainClearance(const Vec& p) const {
  double c = workspace_.radius - (p - workspace_.center).norm();
  for (const SphereBall& o : obstacles_) c = std::min(c, (p - o.center).norm() - o.radius);
  return c;
}

Vec NavigationFunction::escapeDirection(const Vec& p) const {
  Vec dir = workspace_.center - p;  // back towards the workspace centre
  double worst = workspace_.radius - dir.norm();
  for (const SphereBall& o : obstacles_) {
    const double c = (p - o.center).norm() - o.radius;
    if (c < worst) {
      worst = c;
      dir = p - o.center;
    }
  }
  const double n = dir.norm();
  if (n > 0) return dir / n;
  Vec e1 = Vec::Zero(p.size());
  e1[0] = 1;
  return e1;
}

NavigationFunctionShape::NavigationFunctionShape(std::shared_ptr<const NavigationFunction> phi)
    : phi_(std::move(phi)) {
  if (!phi_) throw std::invalid_argument("NavigationFunctionShape: no navigation function");
}

double NavigationFunctionShape::value(const Vec& q) const {
  Vec g(q.size());
  return valueAndGradient(q, g);
}

void NavigationFunctionShape::gradient(const Vec& q, Vec& g) const {
  valueAndGradient(q, g);
}

// psi = exp(ln gamma - ln beta / kappa), grad psi = psi (grad gamma / gamma - grad beta / (kappa
// beta)) = exp(-ln beta / kappa) grad gamma - (psi / kappa) grad beta / beta.
template <int N>
double NavigationFunctionShape::valueAndGradientN(const Vec& p, Vec& g) const {
  using P = Eigen::Matrix<double, N, 1>;
  double lnBeta = 0.0;
  P gradBetaOverBeta;
  if (!phi_->template logBetaN<N>(p, lnBeta, &gradBetaOverBeta)) return kInf;
  const P e = p.head<N>() - phi_->target().head<N>();
  const double k = phi_->kappa();
  const double scale = std::exp(-lnBeta / k);
  const double psi = e.squaredNorm() * scale;
  const P grad = 2.0 * scale * e - (psi / k) * gradBetaOverBeta;
  g = grad;
  return psi;
}

double NavigationFunctionShape::valueAndGradient(const Vec& p, Vec& g) const {
  return phi_->dimension() == 2 ? valueAndGradientN<2>(p, g) : valueAndGradientN<3>(p, g);
}

void NavigationFunctionParameters::validate() const {
  if (!(kappa > 0)) throw std::invalid_argument("kappa: must be > 0 (got " + num(kappa) + ")");
  if (!(kappa <= kMaxKappa))
    throw std::invalid_argument("kappa: must be <= " + num(kMaxKappa) + " (got " + num(kappa) +
                                ")");
  if (!(speed >= 0))
    throw std::invalid_argument("speed: must be >= 0 m/s (got " + num(speed) + ")");
  if (!(speed <= kMaxSpeed))
    throw std::invalid_argument("speed: must be <= " + num(kMaxSpeed) + " m/s (got " + num(speed) +
                                ")");
}

namespace {

// A map read as a sphere world (Rimon and Koditschek): the workspace ball (the planar map's disk,
// or the ball inscribed in a 3-D map's bounds) shrunk by the vehicle radius, and the obstacles as
// balls grown by it; or why the map is not one.
struct SphereWorld {
  SphereBall workspace;
  std::vector<SphereBall> balls;
  std::vector<std::string> names;
  std::optional<std::string> problem;
};

SphereWorld sphereWorldOf(const EnvironmentSpec& env) {
  const bool planar = env.dimension() == 2;
  const SphereWorldWords& words = planar ? kDiskWords : kBallWords;
  const double rv = env.vehicleRadius;
  SphereWorld w;
  if (planar && !env.workspaceDisk) {
    w.problem = "not a sphere world: the map has no workspace disk";
    return w;
  }
  w.workspace = planar ? SphereBall{Vec(env.workspaceDisk->center), env.workspaceDisk->radius}
                       : workspaceBall(env);
  w.workspace.radius -= rv;
  if (!(w.workspace.radius > 0)) {
    w.problem = planar ? "not a sphere world: the vehicle does not fit in the workspace disk"
                       : "not a sphere world: the vehicle does not fit in the ball inscribed in "
                         "the bounds";
    return w;
  }
  const auto add = [&](const std::string& name, bool round, const auto& center, double radius) {
    if (!round) w.problem = "not a sphere world: obstacle '" + name + "' is not a " + words.shape;
    w.balls.push_back({Vec(center), radius + rv});
    w.names.push_back(name);
    return round;
  };
  for (const ObstacleSpec& o : env.obstacles)
    if (!add(o.name, o.kind == ObstacleKind::kCircle, o.center, o.radius)) return w;
  for (const SolidSpec& o : env.solids)
    if (!add(o.name, o.kind == SolidKind::kSphere, o.center, o.radius)) return w;
  w.problem = sphereWorldProblem(env.target, w.workspace, w.balls, w.names, words);
  return w;
}

}  // namespace

SphereBall workspaceBall(const EnvironmentSpec& env) {
  return {Vec(0.5 * (env.boundsLo + env.boundsHi)), 0.5 * (env.boundsHi - env.boundsLo).minCoeff()};
}

std::optional<std::string> navigationFunctionApplies(const EnvironmentSpec& env) {
  return sphereWorldOf(env).problem;
}

std::shared_ptr<const NavigationFunction> makeNavigationFunctionPotential(
    const EnvironmentSpec& env, double kappa) {
  SphereWorld w = sphereWorldOf(env);
  if (w.problem) throw std::invalid_argument(*w.problem);
  return std::make_shared<const NavigationFunction>(env.target, w.workspace, std::move(w.balls),
                                                    kappa);
}

namespace {

// The contender on phi: the plain flow (speed 0) or the normalised flow on psi.
std::shared_ptr<const Controller> gradientFlow(std::shared_ptr<const NavigationFunction> phi,
                                               const NavigationFunctionParameters& p) {
  auto escape = [phi](const Vec& y, Vec& d) { d = phi->escapeDirection(y); };
  if (p.speed == 0) {  // the plain flow on phi, saturated only by the plant
    return std::make_shared<GradientController>("navigation-function", phi, 0.0, escape);
  }
  // The normalised flow follows grad psi, a positive multiple of grad phi (same direction field)
  // that does not underflow: for kappa = 100, grad phi is exactly 0 in double a few metres from
  // the target (1 - w = beta / (gamma^kappa + beta) < 1e-308), grad psi never is.
  return std::make_shared<GradientController>("navigation-function",
                                              std::make_shared<const NavigationFunctionShape>(phi),
                                              p.speed, escape, true);
}

}  // namespace

std::shared_ptr<const Controller> makeNavigationFunction(const EnvironmentSpec& env,
                                                         const NavigationFunctionParameters& p) {
  p.validate();
  return gradientFlow(makeNavigationFunctionPotential(env, p.kappa), p);
}

}  // namespace hb
