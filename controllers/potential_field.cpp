#include "controllers/potential_field.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "controllers/gradient_controller.hpp"

namespace hb {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

void requireIn(const char* field, double v, double hi, const char* unit) {
  if (!(v > 0))
    throw std::invalid_argument(std::string(field) + ": must be > 0 (got " + num(v) + ")");
  if (!(v <= hi))
    throw std::invalid_argument(std::string(field) + ": must be <= " + num(hi) + " " + unit +
                                " (got " + num(v) + ")");
}

}  // namespace

void PotentialFieldParameters::validate() const {
  requireIn("k_att", kAtt, 1e3, "1/s");
  requireIn("eta", eta, 1e6, "m^4/s");
  requireIn("rho0", rho0, 1e6, "m");
}

PotentialField::PotentialField(const Vec& target, std::vector<ObstaclePiece> pieces,
                               std::shared_ptr<const DistanceField> all,
                               const PotentialFieldParameters& p)
    : target_(target), p_(p), pieces_(std::move(pieces)), all_(std::move(all)) {
  p_.validate();
  if (!all_) throw std::invalid_argument("PotentialField: no obstacle field");
  if (target_.size() != 2 && target_.size() != 3)
    throw std::invalid_argument("PotentialField: a target in R^2 or R^3");
  if (all_->dimension() != dimension())
    throw std::invalid_argument("PotentialField: the field's dimension is not the target's");
  for (const ObstaclePiece& piece : pieces_)
    if (!piece.field || piece.dimension() != dimension())
      throw std::invalid_argument("PotentialField: an obstacle has no field of the dimension");
}

// U and (if grad) grad U; +inf, grad untouched, inside an obstacle (grown by the vehicle).
template <int N>
double PotentialField::evaluateN(const Vec& x, Vec* grad) const {
  using P = Eigen::Matrix<double, N, 1>;
  const P xn = x.head<N>();
  const P e = xn - target_.head<N>();
  double u = 0.5 * p_.kAtt * e.squaredNorm();
  P g = p_.kAtt * e;
  for (const ObstaclePiece& piece : pieces_) {
    if (piece.fartherThan<N>(xn, p_.rho0)) continue;
    const Clearance c = piece.field->clearance(x);
    if (!(c.distance > 0)) return kInf;
    if (c.distance > p_.rho0) continue;
    const double s = 1.0 / c.distance - 1.0 / p_.rho0;  // >= 0
    u += 0.5 * p_.eta * s * s;
    // d/drho [1/2 eta s^2] = -eta s / rho^2, along the clearance gradient.
    g -= (p_.eta * s / (c.distance * c.distance)) * c.gradient.head<N>();
  }
  if (grad) *grad = g;
  return u;
}

double PotentialField::evaluate(const Vec& x, Vec* grad) const {
  return target_.size() == 2 ? evaluateN<2>(x, grad) : evaluateN<3>(x, grad);
}

double PotentialField::value(const Vec& x) const {
  return evaluate(x, nullptr);
}

void PotentialField::gradient(const Vec& x, Vec& g) const {
  valueAndGradient(x, g);
}

// evaluate() writes the gradient only where U is finite, straight into g (no temporary).
double PotentialField::valueAndGradient(const Vec& x, Vec& g) const {
  return evaluate(x, &g);
}

double PotentialField::domainClearance(const Vec& x) const {
  return all_->clearance(x).distance;
}

Vec PotentialField::escapeDirection(const Vec& x) const {
  const Vec d = all_->clearance(x).gradient;
  if (d.norm() > 0) return d;
  Vec side = Vec::Zero(x.size());
  side[0] = (x[0] - target_[0]) >= 0 ? 1 : -1;
  return side;
}

std::shared_ptr<const Controller> makePotentialField(const Vec& target,
                                                     std::vector<ObstaclePiece> pieces,
                                                     std::shared_ptr<const DistanceField> all,
                                                     const PotentialFieldParameters& p) {
  auto u = std::make_shared<const PotentialField>(target, std::move(pieces), std::move(all), p);
  auto escape = [u](const Vec& y, Vec& d) { d = u->escapeDirection(y); };
  return std::make_shared<GradientController>("potential-field", u, 0.0, escape);
}

}  // namespace hb
