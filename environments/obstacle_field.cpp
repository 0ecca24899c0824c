// ObstacleField: one field over the shape table of the map's dimension (see the header).
#include "environments/obstacle_field.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "environments/spatial_shape_table.hpp"

namespace hb {
namespace {

Clearance toClearance(const ClearanceQuery& q) {
  return Clearance{q.distance, q.nearest, q.gradient, q.obstacle};
}

Point2 planarPoint(const Vec& x) {
  return Point2(x[0], x[1]);
}

Eigen::Vector3d spatialPoint(const Vec& x) {
  return Eigen::Vector3d(x[0], x[1], x[2]);
}

const std::vector<ObstacleSpec> kNoObstacles;
const std::vector<SolidSpec> kNoSolids;

}  // namespace

ObstacleField::ObstacleField(std::vector<ObstacleSpec> obstacles, double vehicleRadius,
                             double broadphasePiece)
    : planar_(std::make_shared<const PlanarShapeTable>(std::move(obstacles), vehicleRadius,
                                                       broadphasePiece)) {}

ObstacleField::ObstacleField(std::vector<SolidSpec> obstacles, double vehicleRadius)
    : spatial_(std::make_shared<const SpatialShapeTable>(std::move(obstacles), vehicleRadius)) {}

ObstacleField::ObstacleField(const EnvironmentSpec& env)
    : ObstacleField(env.dimension() == 3 ? ObstacleField(env.solids, env.vehicleRadius)
                                         : ObstacleField(env.obstacles, env.vehicleRadius)) {}

ObstacleField ObstacleField::fromPolygons(const std::vector<std::vector<Point2>>& polygons,
                                          double vehicleRadius) {
  std::vector<ObstacleSpec> specs;
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    ObstacleSpec s;
    s.name = "polygon " + std::to_string(i);
    s.kind = ObstacleKind::kPolygon;
    s.vertices = polygons[i];  // convexParts left empty: the outline may be non-convex
    specs.push_back(std::move(s));
  }
  return ObstacleField(std::move(specs), vehicleRadius);
}

Clearance ObstacleField::query(const Vec& x, const ObstacleFilter& filter, double cutoff) const {
  if (planar_) return toClearance(planar_->query(planarPoint(x), filter, cutoff));
  return spatial_->query(spatialPoint(x), filter, cutoff);
}

Clearance ObstacleField::queryNormalised(const Vec& x, const ObstacleWidths& widths,
                                         const ObstacleFilter& filter) const {
  requireWidths(widths);
  if (planar_) return toClearance(planar_->queryNormalised(planarPoint(x), widths, filter));
  return spatial_->queryNormalised(spatialPoint(x), widths, filter);
}

Clearance ObstacleField::queryBruteForce(const Vec& x) const {
  if (planar_) return toClearance(planar_->queryBruteForce(planarPoint(x)));
  return spatial_->queryBruteForce(spatialPoint(x));
}

ClearanceQuery ObstacleField::planarQuery(const Point2& x, const ObstacleFilter& filter,
                                          double cutoff) const {
  return planar().query(x, filter, cutoff);
}

ClearanceQuery ObstacleField::planarQueryNormalised(const Point2& x, const ObstacleWidths& widths,
                                                    const ObstacleFilter& filter) const {
  requireWidths(widths);
  return planar().queryNormalised(x, widths, filter);
}

ClearanceQuery ObstacleField::planarQueryBruteForce(const Point2& x) const {
  return planar().queryBruteForce(x);
}

double ObstacleField::vehicleRadius() const {
  return planar_ ? planar_->vehicleRadius() : spatial_->vehicleRadius();
}

int ObstacleField::size() const {
  return planar_ ? planar_->size() : spatial_->size();
}

const std::vector<ObstacleSpec>& ObstacleField::obstacles() const {
  return planar_ ? planar_->obstacles() : kNoObstacles;
}

const std::vector<SolidSpec>& ObstacleField::solids() const {
  return spatial_ ? spatial_->obstacles() : kNoSolids;
}

const PlanarShapeTable& ObstacleField::planar() const {
  if (!planar_) throw std::logic_error("ObstacleField: a planar query on a 3-D field");
  return *planar_;
}

void ObstacleField::requireWidths(const ObstacleWidths& widths) const {
  if (widths.size() != size())
    throw std::invalid_argument("ObstacleField: " + std::to_string(widths.size()) + " widths for " +
                                std::to_string(size()) + " obstacles");
}

std::shared_ptr<const DistanceField> fclObstacleField(const EnvironmentSpec& env) {
  return std::make_shared<ObstacleField>(env);
}

}  // namespace hb
