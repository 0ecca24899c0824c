#include "controllers/potential_field3d.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "controllers/gradient_controller.hpp"

namespace hb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Vector3d at(const Vec& x) {
  return Eigen::Vector3d(x[0], x[1], x[2]);
}

}  // namespace

PotentialField3d::PotentialField3d(const Eigen::Vector3d& target,
                                   std::vector<ObstaclePiece3d> pieces,
                                   std::shared_ptr<const DistanceField> all,
                                   const PotentialFieldParameters& p)
    : target_(target), pieces_(std::move(pieces)), all_(std::move(all)), p_(p) {
  p_.validate();
  if (!all_) throw std::invalid_argument("PotentialField3d: no obstacle field");
  for (const ObstaclePiece3d& piece : pieces_)
    if (!piece.field) throw std::invalid_argument("PotentialField3d: an obstacle has no field");
}

double PotentialField3d::evaluate(const Eigen::Vector3d& x, Eigen::Vector3d* grad) const {
  const Eigen::Vector3d e = x - target_;
  double u = 0.5 * p_.kAtt * e.squaredNorm();
  Eigen::Vector3d g = p_.kAtt * e;
  for (const ObstaclePiece3d& piece : pieces_) {
    if ((x - piece.centre).norm() - piece.radius > p_.rho0) continue;  // rho_i > rho0
    const Clearance c = piece.field->clearance(x);
    if (!(c.distance > 0)) return kInf;
    if (c.distance > p_.rho0) continue;
    const double s = 1.0 / c.distance - 1.0 / p_.rho0;
    u += 0.5 * p_.eta * s * s;
    g -= (p_.eta * s / (c.distance * c.distance)) * c.gradient;
  }
  if (grad) *grad = g;
  return u;
}

double PotentialField3d::value(const Vec& x) const {
  return evaluate(at(x), nullptr);
}

void PotentialField3d::gradient(const Vec& x, Vec& g) const {
  valueAndGradient(x, g);
}

double PotentialField3d::valueAndGradient(const Vec& x, Vec& g) const {
  Eigen::Vector3d grad;
  const double u = evaluate(at(x), &grad);
  if (u < kInf) {
    g.resize(3);
    g << grad.x(), grad.y(), grad.z();
  }
  return u;
}

double PotentialField3d::domainClearance(const Vec& x) const {
  return all_->clearance(at(x)).distance;
}

Eigen::Vector3d PotentialField3d::escapeDirection(const Vec& x) const {
  const Eigen::Vector3d d = all_->clearance(at(x)).gradient;
  return d.norm() > 0 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d::UnitX();
}

std::shared_ptr<const Controller> makePotentialField3d(const Eigen::Vector3d& target,
                                                       std::vector<ObstaclePiece3d> pieces,
                                                       std::shared_ptr<const DistanceField> all,
                                                       const PotentialFieldParameters& p) {
  auto u = std::make_shared<const PotentialField3d>(target, std::move(pieces), std::move(all), p);
  auto escape = [u](const Vec& y, Vec& d) {
    const Eigen::Vector3d e = u->escapeDirection(y);
    d.resize(3);
    d << e.x(), e.y(), e.z();
  };
  return std::make_shared<GradientController>("potential-field", u, 0.0, escape);
}

}  // namespace hb
