#include "controllers/avoidance_hybrid_controller.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "environments/obstacle_field.hpp"

namespace hb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void require(bool ok, const char* field, const char* reason) {
  if (!ok) throw std::invalid_argument(std::string(field) + ": " + reason);
}

// cos phi of the curve cos b = c0 at radius R about a disk whose centre is L from the target
// (see jumpMargin in the header); c0 = 0 gives the Thales circle R / L.
double curveCosine(double R, double L, double c0) {
  const double k = 1.0 - c0 * c0;
  const double c = (R * k + c0 * std::sqrt(std::max(0.0, L * L - k * R * R))) / L;
  return std::clamp(c, -1.0, 1.0);
}

// Distance from the point at polar (Ra, phiA) to the curve R -> (R, acos(curveCosine(R))) for R
// in (0, Rmax]: a dense scan, then golden section around the best sample.
double distanceToCurve(double Ra, double phiA, double L, double c0, double Rmax) {
  auto dist = [&](double R) {
    const double phi = std::acos(curveCosine(R, L, c0));
    return std::sqrt(std::max(0.0, Ra * Ra + R * R - 2.0 * Ra * R * std::cos(phiA - phi)));
  };
  constexpr int kSamples = 2000;
  const double h = Rmax / kSamples;
  int best = kSamples;
  double bestValue = dist(Rmax);
  for (int i = 1; i < kSamples; ++i) {
    const double v = dist(i * h);
    if (v < bestValue) bestValue = v, best = i;
  }
  double a = std::max(1e-12, (best - 1) * h), b = std::min(Rmax, (best + 1) * h);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 100; ++it) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (dist(c) < dist(d))
      b = d;
    else
      a = c;
  }
  return std::min(bestValue, dist(0.5 * (a + b)));
}

std::uint64_t nextSerial() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

// This thread's last geometry: the key (controller serial, bits of y) and the value. The
// geometry does not depend on the mode, so control, flowSetValue, jumpSetValue and jumpModes at
// one measurement (the simulator calls them at the same point) share one field query.
struct GeometrySlot {
  std::uint64_t serial = 0;  // 0: empty
  std::array<std::uint64_t, 3> y{};
  AvoidanceHybridController::Geometry g{};

  // Whether the slot holds controller `serial`'s geometry at y (of dimension 2 or 3).
  bool holds(std::uint64_t s, const Vec& y) const {
    return serial == s && this->y[0] == std::bit_cast<std::uint64_t>(y[0]) &&
           this->y[1] == std::bit_cast<std::uint64_t>(y[1]) &&
           (y.size() < 3 || this->y[2] == std::bit_cast<std::uint64_t>(y[2]));
  }
};

GeometrySlot& geometrySlot() {
  static thread_local GeometrySlot slot;
  return slot;
}

// The geometry from the field's answer c at y, on fixed-size vectors of the dimension N.
template <int N>
AvoidanceGeometry geometryFrom(const Clearance& c, const Vec& y, const Eigen::Vector3d& target,
                               double cutoff, int obstacles) {
  using VecN = Eigen::Matrix<double, N, 1>;
  AvoidanceGeometry g{cutoff, Eigen::Vector3d::Zero(), 1.0, -1};
  const VecN gradient = c.gradient.template head<N>();
  const bool near = c.obstacle >= 0 && c.obstacle < obstacles && c.distance < cutoff &&
                    gradient.allFinite() && gradient.squaredNorm() > 0.0;
  if (!near) return g;
  g.clearance = c.distance;
  const VecN normal = gradient.normalized();
  g.normal.template head<N>() = normal;
  g.obstacle = c.obstacle;
  const VecN toTarget = target.template head<N>() - y.template head<N>();
  const double r = toTarget.norm();
  if (r > 0.0) g.cosAngle = std::clamp(toTarget.dot(normal) / r, -1.0, 1.0);
  return g;
}

// A map's avoided balls as avoidanceHybridApplies checks them, and the words of its reasons.
struct AvoidedBall {
  std::string name;
  Vec centre;
  double radius;  // not grown
};

struct AvoidanceWords {
  const char* targetNote;  // appended to the target-gap reason
  const char* ring;        // "annulus", "shell"
  const char* workspace;   // "workspace", "bounds"
  const char* rings;       // "annuli", "shells"
};

std::optional<std::string> avoidanceProblem(
    const std::vector<AvoidedBall>& balls, const Vec& target, const Vec& lo, const Vec& hi,
    double r, const AvoidanceHybridParameters& p, const AvoidanceWords& words,
    const std::function<std::optional<std::string>(const AvoidedBall&, double L)>& extra) {
  const double dh = p.releaseDistance;
  std::ostringstream why;
  for (std::size_t i = 0; i < balls.size(); ++i) {
    const AvoidedBall& a = balls[i];
    const double gapTarget = (target - a.centre).norm() - a.radius - r;
    if (!(gapTarget > dh)) {
      why << "the target is " << gapTarget << " m from obstacle '" << a.name
          << "', not more than release_distance " << dh << words.targetNote;
      return why.str();
    }
    const double R = a.radius + r + dh;
    for (int k = 0; k < a.centre.size(); ++k)
      if (a.centre[k] - R < lo[k] || a.centre[k] + R > hi[k]) {
        why << "the avoidance " << words.ring << " of obstacle '" << a.name
            << "' (radius + vehicle radius + release_distance) leaves the " << words.workspace;
        return why.str();
      }
    if (extra)
      if (auto reason = extra(a, (target - a.centre).norm())) return reason;
    for (std::size_t j = i + 1; j < balls.size(); ++j) {
      const AvoidedBall& b = balls[j];
      const double gap = (a.centre - b.centre).norm() - a.radius - b.radius - 2 * r;
      if (!(gap > 2 * dh)) {
        why << "obstacles '" << a.name << "' and '" << b.name << "' are " << gap
            << " m apart, not more than 2 release_distance = " << 2 * dh << " (the avoidance "
            << words.rings << " must be disjoint)";
        return why.str();
      }
    }
  }
  return std::nullopt;
}

}  // namespace

void validate(const AvoidanceHybridParameters& p) {
  require(std::isfinite(p.gain) && p.gain > 0, "gain",
          "must be a finite number > 0 (allowed (0, inf), 1/s)");
  require(std::isfinite(p.activationDistance) && p.activationDistance > 0, "activation_distance",
          "must be a finite number > 0 (allowed (0, inf), m)");
  require(std::isfinite(p.releaseDistance) && p.releaseDistance > p.activationDistance,
          "release_distance",
          "must be finite and > activation_distance (allowed (activation_distance, inf), m)");
  require(std::isfinite(p.exitCosine) && p.exitCosine > 0 && p.exitCosine < 1, "exit_cosine",
          "must be in (0, 1) (allowed (0, 1))");
  require(std::isfinite(p.escapeSpeed) && p.escapeSpeed > 0, "escape_speed",
          "must be a finite number > 0 (allowed (0, inf), m/s)");
  require(std::isfinite(p.auxiliaryAngle) && p.auxiliaryAngle > 0 && p.auxiliaryAngle < 90,
          "auxiliary_angle", "must be in (0, 90) degrees (allowed (0, 90))");
}

AvoidanceHybridController::AvoidanceHybridController(std::shared_ptr<const DistanceField> field,
                                                     std::vector<SphereBall> obstacles,
                                                     const Vec& target, AvoidanceHybridParameters p,
                                                     std::shared_ptr<const AvoidanceLaw> law)
    : serial_(nextSerial()),
      field_(std::move(field)),
      obstacles_(std::move(obstacles)),
      target_(target),
      p_(p),
      law_(std::move(law)) {
  validate(p_);
  if (!field_) throw std::invalid_argument("AvoidanceHybridController: no obstacle field");
  if (!law_) throw std::invalid_argument("AvoidanceHybridController: no avoidance law");
  if (dimension() != 2 && dimension() != 3)
    throw std::invalid_argument("AvoidanceHybridController: the target is not in R^2 or R^3");
  if (field_->dimension() != dimension())
    throw std::invalid_argument(
        "AvoidanceHybridController: the field's dimension is not the target's");
  target3_.head(dimension()) = target_;
}

const AvoidanceHybridController::Geometry& AvoidanceHybridController::cachedGeometry(
    const Vec& y) const {
  GeometrySlot& slot = geometrySlot();
  if (slot.holds(serial_, y)) return slot.g;
  slot.serial = 0;  // a throwing query leaves the slot empty, not half-written
  slot.g = geometry(y);
  for (Eigen::Index i = 0; i < y.size(); ++i)
    slot.y[static_cast<std::size_t>(i)] = std::bit_cast<std::uint64_t>(y[i]);
  slot.serial = serial_;
  return slot.g;
}

AvoidanceHybridController::Geometry AvoidanceHybridController::geometry(const Vec& y) const {
  const double cutoff = 2.0 * p_.releaseDistance;
  const Clearance c = field_->clearanceBelow(y, cutoff);
  const int balls = static_cast<int>(obstacles_.size());
  return dimension() == 2 ? geometryFrom<2>(c, y, target3_, cutoff, balls)
                          : geometryFrom<3>(c, y, target3_, cutoff, balls);
}

void AvoidanceHybridController::control(const Vec& y, int q, Vec& u) const {
  const Geometry& g = cachedGeometry(y);
  if (g.clearance < 0.0) {  // inside an obstacle: straight out along the outward normal
    u = p_.escapeSpeed * g.normal.head(dimension());
    return;
  }
  if (q == kStabilize || g.obstacle < 0) {
    u = -p_.gain * (y - target_);
    return;
  }
  law_->velocity(y, g, q, u);
}

// The cosine terms are scaled by d_s so that both parts of a set's sign function are metres.
double AvoidanceHybridController::flowSetValue(const Vec& y, int q) const {
  const Geometry& g = cachedGeometry(y);
  const double s = p_.activationDistance;
  if (q == kStabilize) return std::min(p_.activationDistance - g.clearance, -s * g.cosAngle);
  return std::max(g.clearance - p_.releaseDistance, s * (g.cosAngle - p_.exitCosine));
}

double AvoidanceHybridController::jumpSetValue(const Vec& y, int q) const {
  const Geometry& g = cachedGeometry(y);
  const double s = p_.activationDistance;
  if (q == kStabilize) return std::max(g.clearance - p_.activationDistance, s * g.cosAngle);
  return std::min(p_.releaseDistance - g.clearance, s * (p_.exitCosine - g.cosAngle));
}

void AvoidanceHybridController::jumpModes(const Vec& y, int q, ModeCandidates& out) const {
  out.clear();
  if (q != kStabilize) {
    out.add(Vec::Zero(y.size()), kStabilize, 0.0);  // ClosedLoop fills x+
    return;
  }
  law_->entryModes(y, cachedGeometry(y), out);
}

double AvoidanceHybridController::jumpMargin() const {
  double m = kInf;
  for (const SphereBall& o : obstacles_)
    m = std::min(m, hb::jumpMargin(target_, o.center, o.radius, p_));
  return m;
}

double jumpMargin(const Vec& target, const Vec& centre, double rho,
                  const AvoidanceHybridParameters& p) {
  return jumpMarginAt(target, centre, rho, rho + p.activationDistance, p);
}

double jumpMarginAt(const Vec& target, const Vec& centre, double rho, double radius,
                    const AvoidanceHybridParameters& p) {
  validate(p);
  const double L = (target - centre).norm();
  const double ds = p.activationDistance, dh = p.releaseDistance, ex = p.exitCosine;
  if (!(L > rho + dh)) throw std::invalid_argument("jumpMargin: the target is within d_h");
  if (!(radius > 0.0 && radius <= rho + ds))
    throw std::invalid_argument("jumpMargin: the avoidance radius is not in (0, rho + d_s]");
  const double Ra = radius;
  // Entry: the end of the entry arc (cos b = 0 on the avoidance circle) to the exit curve.
  const double phiEntry = std::acos(curveCosine(Ra, L, 0.0));
  const double entry = distanceToCurve(Ra, phiEntry, L, ex, rho + dh);
  // Exit: the exit point on the avoidance circle (cos b = eps_x) to the Thales curve in D_0.
  const double phiExit = std::acos(curveCosine(Ra, L, ex));
  const double exit = distanceToCurve(Ra, phiExit, L, 0.0, rho + ds);
  return std::min({(dh - ds) + ((rho + ds) - Ra), entry, exit});  // exact d_h - d_s at rho + d_s
}

std::optional<std::string> avoidanceHybridApplies(const EnvironmentSpec& env,
                                                  const AvoidanceHybridParameters& p) {
  validate(p);
  const bool planar = env.dimension() == 2;
  std::vector<AvoidedBall> balls;
  for (const ObstacleSpec& o : env.obstacles) {
    if (o.kind != ObstacleKind::kCircle)
      return "obstacle '" + o.name + "' is not a circle: the design's sets and guarantees are " +
             "for disks (balls, ellipsoids in the journal version)";
    balls.push_back({o.name, Vec(o.center), o.radius});
  }
  for (const SolidSpec& o : env.solids) {
    if (o.kind != SolidKind::kSphere)
      return "obstacle '" + o.name + "' is not a sphere: the design's sets and guarantees are " +
             "for balls (ellipsoids in the journal version)";
    balls.push_back({o.name, Vec(o.center), o.radius});
  }
  static const AvoidanceWords planarWords{
      " (the paper assumes the target away from every obstacle)", "annulus", "workspace", "annuli"};
  static const AvoidanceWords spatialWords{"", "shell", "bounds", "shells"};
  const double rv = env.vehicleRadius;
  // In R^3 the auxiliary direction must also end the avoidance inside D (SpatialAvoidance).
  auto endsInD = [&](const AvoidedBall& a, double L) {
    return SpatialAvoidance::refusal(a.name, L, a.radius + rv, p.activationDistance, p.exitCosine,
                                     p.auxiliaryAngle);
  };
  if (planar)
    return avoidanceProblem(balls, env.target, env.boundsLo, env.boundsHi, rv, p, planarWords, {});
  return avoidanceProblem(balls, env.target, env.boundsLo, env.boundsHi, rv, p, spatialWords,
                          endsInD);
}

std::shared_ptr<const Controller> makeAvoidanceHybrid(const EnvironmentSpec& env,
                                                      const AvoidanceHybridParameters& p,
                                                      std::shared_ptr<const DistanceField> field) {
  if (auto reason = avoidanceHybridApplies(env, p)) throw std::invalid_argument(*reason);
  if (!field) field = fclObstacleField(env);
  std::vector<SphereBall> balls;
  for (const ObstacleSpec& o : env.obstacles)
    balls.push_back({Vec(o.center), o.radius + env.vehicleRadius});
  for (const SolidSpec& o : env.solids)
    balls.push_back({Vec(o.center), o.radius + env.vehicleRadius});
  const Vec target = env.target;
  std::shared_ptr<const AvoidanceLaw> law;
  if (env.dimension() == 2)
    law = std::make_shared<PlanarAvoidance>(target, p.gain);
  else
    law = std::make_shared<SpatialAvoidance>(target, balls, p.gain, p.auxiliaryAngle);
  return std::make_shared<AvoidanceHybridController>(std::move(field), std::move(balls), target, p,
                                                     std::move(law));
}

}  // namespace hb
