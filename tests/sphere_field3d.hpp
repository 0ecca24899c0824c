// Closed-form DistanceField's for the 3-D tests that must not depend on FCL's field (an
// independent reference for FCL's ObstacleField): SphereField3d of a few
// balls (the clearance of a point is the least |x - c_i| - r_i) and ShapeField3d of spheres and
// rotated boxes given as SolidSpec (the standard signed distances), minus a vehicle radius.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Geometry>
#include <stdexcept>

#include "environments/distance_field.hpp"
#include "environments/environment_spec.hpp"

namespace hb::test {

struct Ball {
  Eigen::Vector3d center;
  double radius;
};

class SphereField3d final : public DistanceField {
 public:
  explicit SphereField3d(std::vector<Ball> balls) : balls_(std::move(balls)) {}
  int dimension() const override { return 3; }
  Clearance clearance(const Vec& point) const override {
    const Eigen::Vector3d x = point.head<3>();
    Clearance c;
    c.distance = std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(balls_.size()); ++i) {
      const Eigen::Vector3d r = x - balls_[i].center;
      const double d = r.norm() - balls_[i].radius;
      if (d < c.distance) {
        c.distance = d;
        c.gradient = r.norm() > 0 ? Eigen::Vector3d(r.normalized()) : Eigen::Vector3d::UnitX();
        c.nearest = balls_[i].center + balls_[i].radius * c.gradient;
        c.obstacle = i;
      }
    }
    return c;
  }

 private:
  std::vector<Ball> balls_;
};

class ShapeField3d final : public DistanceField {
 public:
  ShapeField3d(std::vector<SolidSpec> shapes, double vehicleRadius)
      : shapes_(std::move(shapes)), r_(vehicleRadius) {
    for (const auto& s : shapes_)
      if (s.kind != SolidKind::kSphere && s.kind != SolidKind::kBox)
        throw std::invalid_argument("ShapeField3d: spheres and boxes only");
  }
  int dimension() const override { return 3; }
  Clearance clearance(const Vec& point) const override {
    const Eigen::Vector3d x = point.head<3>();
    Clearance best;
    best.distance = std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(shapes_.size()); ++i) {
      Clearance c = one(shapes_[i], x);
      c.distance -= r_;
      c.obstacle = i;
      if (c.distance < best.distance) best = c;
    }
    return best;
  }

 private:
  static Clearance one(const SolidSpec& s, const Eigen::Vector3d& x) {
    Clearance c;
    if (s.kind == SolidKind::kSphere) {
      const Eigen::Vector3d r = x - s.center;
      c.gradient = r.norm() > 0 ? Eigen::Vector3d(r.normalized()) : Eigen::Vector3d::UnitX();
      c.distance = r.norm() - s.radius;
      c.nearest = s.center + s.radius * c.gradient;
      return c;
    }
    const Eigen::Matrix3d rot = s.rotation.toRotationMatrix();
    const Eigen::Vector3d p = rot.transpose() * (x - s.center);
    const Eigen::Vector3d q = p.cwiseAbs() - s.halfExtents;
    const Eigen::Vector3d sign = p.unaryExpr([](double v) { return v < 0 ? -1.0 : 1.0; });
    Eigen::Vector3d local;
    if ((q.array() > 0).any()) {
      const Eigen::Vector3d out = q.cwiseMax(0.0);
      c.distance = out.norm();
      local = out.cwiseProduct(sign) / c.distance;
    } else {
      Eigen::Index i = 0;
      c.distance = q.maxCoeff(&i);
      local = Eigen::Vector3d::Zero();
      local[i] = sign[i];
    }
    c.gradient = rot * local;
    c.nearest = x - c.distance * c.gradient;
    return c;
  }
  std::vector<SolidSpec> shapes_;
  double r_;
};

inline std::shared_ptr<const DistanceField> makeShapeField(std::vector<SolidSpec> shapes,
                                                           double vehicleRadius) {
  return std::make_shared<ShapeField3d>(std::move(shapes), vehicleRadius);
}

}  // namespace hb::test
