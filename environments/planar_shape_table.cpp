// PlanarShapeTable: FCL collision objects for a planar map's obstacles, a broadphase over them,
// and the 2-D post-processing (inside tests, depth, gradient) that turns FCL's unsigned 3-D
// distances into the exact signed 2-D clearance. See the header for the design.
#include "environments/planar_shape_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>
#include <fcl/narrowphase/detail/traversal/collision_node.h>
#include <fcl/narrowphase/detail/traversal/distance/mesh_shape_distance_traversal_node.h>
#include <fcl/narrowphase/distance.h>
#include <Eigen/Geometry>

#include "environments/fcl_broadphase_query.hpp"
#include "geometry/point_in_polygon.hpp"

namespace hb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Every obstacle is extruded over z in [kLift, kLift + kHeight] while the query point is at
// z = 0, so FCL's 3-D distance is sqrt(d^2 + kLift^2) > 0: it never reports contact (-1, no
// nearest point; on meshes an uninitialised value) and its nearest point lies on the bottom rim,
// directly above the 2-D nearest point. kLift must be far above rounding at the map's scale
// (eps * 1e3 m ~ 2e-13) for FCL's triangle projection to classify the point correctly, and small
// so that FCL's argmin over triangles, made on squared 3-D distances, resolves 2-D distances
// finely (worst case ~ sqrt(eps) * kLift ~ 1e-14 m). A power of two keeps kLift^2 exact.
constexpr double kLift = 1.0 / (1 << 20);
constexpr double kHeight = 1.0;

// Below this 2-D distance (relative to the coordinates' size) x - p is dominated by rounding and
// the boundary's normal is used as the gradient instead.
double tinyDistance(const Point2& x) {
  return 1e-13 * (1.0 + x.cwiseAbs().maxCoeff());
}

fcl::Transform3d liftedPose(const Point2& center, double angle) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  tf.translation() << center.x(), center.y(), kLift + 0.5 * kHeight;
  return tf;
}

// One obstacle as the queries see it: the 2-D data for inside tests and normals, and its FCL
// object (whose user data points back here).
struct Entry {
  int index = -1;
  ObstacleKind kind = ObstacleKind::kCircle;
  Point2 center = Point2::Zero();
  double radius = 0.0;                                     // circle
  Eigen::Matrix2d rotation = Eigen::Matrix2d::Identity();  // box: local -> world
  Point2 halfExtents = Point2::Zero();                     // box
  std::vector<Point2> ring;            // polygon, counter-clockwise, no repeated vertices
  std::vector<Point2> outwardNormals;  // polygon, one per edge ring[i] -> ring[i + 1]
  std::unique_ptr<fcl::CollisionObjectd> object;
  // Broadphase stand-ins for a long box (see ObstacleField's constructor): consecutive pieces
  // along its length whose union is the box; the tree holds them instead of `object`, and the
  // narrow phase still runs on `object`.
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> proxies;
};

// The most pieces a long box is cut into for the broadphase.
constexpr int kMaxProxies = 4096;

// Cuts a box entry's long axis into pieces of about `piece` for the broadphase (nothing if it is
// not longer than two pieces).
void addProxies(Entry& e, const ObstacleSpec& spec, double piece) {
  const int axis = spec.halfExtents.x() >= spec.halfExtents.y() ? 0 : 1;
  const double length = 2 * spec.halfExtents[axis];
  if (!(piece > 0) || length <= 2 * piece) return;
  const int n = static_cast<int>(std::min(std::ceil(length / piece), double{kMaxProxies}));
  Point2 size = 2 * spec.halfExtents;
  size[axis] = length / n;
  const auto shape = std::make_shared<fcl::Boxd>(size.x(), size.y(), kHeight);
  const Point2 along = e.rotation.col(axis);
  for (int i = 0; i < n; ++i) {
    const Point2 c = spec.center + along * (-0.5 * length + (i + 0.5) * length / n);
    e.proxies.push_back(std::make_unique<fcl::CollisionObjectd>(shape, liftedPose(c, spec.angle)));
  }
}

struct Candidate {
  double signedDistance = kInf;  // sd_O(x), vehicle radius not yet subtracted
  Point2 nearest = Point2::Zero();
  Point2 gradient = Point2::Zero();
  int obstacle = -1;
};

void requireFinite(const Point2& p, const std::string& what) {
  if (!p.allFinite()) throw std::invalid_argument(what + ": non-finite coordinate");
}

// The outline without repeated consecutive vertices (zero-length edges would give FCL degenerate
// triangles), counter-clockwise.
std::vector<Point2> cleanRing(const std::vector<Point2>& vertices, const std::string& what) {
  std::vector<Point2> ring;
  for (const Point2& v : vertices) {
    requireFinite(v, what);
    if (ring.empty() || v != ring.back()) ring.push_back(v);
  }
  while (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  if (ring.size() < 3) throw std::invalid_argument(what + ": fewer than 3 distinct vertices");
  double twiceArea = 0.0;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    twiceArea += ring[j].x() * ring[i].y() - ring[i].x() * ring[j].y();
  }
  if (!(std::abs(twiceArea) > 0.0)) throw std::invalid_argument(what + ": zero area");
  if (twiceArea < 0.0) std::reverse(ring.begin(), ring.end());
  return ring;
}

// The triangle mesh of the polygon's edge walls: edge i is the rectangle over ring[i] ->
// ring[i+1], split into triangles 2i and 2i+1.
std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> wallMesh(const std::vector<Point2>& ring) {
  const int n = static_cast<int>(ring.size());
  std::vector<fcl::Vector3d> vertices;
  std::vector<fcl::Triangle> triangles;
  vertices.reserve(2 * n);
  triangles.reserve(2 * n);
  for (const Point2& v : ring) {
    vertices.emplace_back(v.x(), v.y(), kLift);
    vertices.emplace_back(v.x(), v.y(), kLift + kHeight);
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    triangles.emplace_back(2 * i, 2 * j, 2 * j + 1);
    triangles.emplace_back(2 * i, 2 * j + 1, 2 * i + 1);
  }
  auto mesh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  if (mesh->beginModel(2 * n, 2 * n) != fcl::BVH_OK ||
      mesh->addSubModel(vertices, triangles) != fcl::BVH_OK || mesh->endModel() != fcl::BVH_OK) {
    throw std::runtime_error("ObstacleField: FCL could not build a polygon mesh");
  }
  return mesh;
}

Entry makeEntry(const ObstacleSpec& spec, int index) {
  const std::string what = "obstacle " + std::to_string(index) + " '" + spec.name + "'";
  Entry e;
  e.index = index;
  e.kind = spec.kind;
  switch (spec.kind) {
    case ObstacleKind::kCircle: {
      requireFinite(spec.center, what);
      if (!(spec.radius > 0.0) || !std::isfinite(spec.radius)) {
        throw std::invalid_argument(what + ": circle radius must be positive");
      }
      e.center = spec.center;
      e.radius = spec.radius;
      e.object = std::make_unique<fcl::CollisionObjectd>(
          std::make_shared<fcl::Cylinderd>(spec.radius, kHeight), liftedPose(spec.center, 0.0));
      break;
    }
    case ObstacleKind::kBox: {
      requireFinite(spec.center, what);
      requireFinite(spec.halfExtents, what);
      if (!(spec.halfExtents.minCoeff() > 0.0) || !std::isfinite(spec.angle)) {
        throw std::invalid_argument(what + ": box half extents must be positive");
      }
      e.center = spec.center;
      e.halfExtents = spec.halfExtents;
      e.rotation = Eigen::Rotation2Dd(spec.angle).toRotationMatrix();
      e.object = std::make_unique<fcl::CollisionObjectd>(
          std::make_shared<fcl::Boxd>(2 * spec.halfExtents.x(), 2 * spec.halfExtents.y(), kHeight),
          liftedPose(spec.center, spec.angle));
      break;
    }
    case ObstacleKind::kPolygon: {
      e.ring = cleanRing(spec.vertices, what);
      const std::size_t n = e.ring.size();
      for (std::size_t i = 0; i < n; ++i) {
        const Point2 edge = e.ring[(i + 1) % n] - e.ring[i];
        e.outwardNormals.emplace_back(Point2(edge.y(), -edge.x()).normalized());
      }
      e.object = std::make_unique<fcl::CollisionObjectd>(wallMesh(e.ring));
      break;
    }
  }
  return e;
}

// Fills the gradient from the nearest boundary point: pointing away from the obstacle outside,
// towards the boundary inside; `normal` when x is (numerically) on the boundary.
// Normalised by the vector's own length (not |sd|, which may come from another formula and
// differ by rounding) so that it is a unit vector to rounding.
void setGradient(Candidate& c, const Point2& x, bool inside, const Point2& normal) {
  const Point2 away = inside ? Point2(c.nearest - x) : Point2(x - c.nearest);
  const double d = away.norm();
  c.gradient = d > tinyDistance(x) ? Point2(away / d) : normal;
}

Candidate circleCandidate(const Entry& e, const Point2& x, const Point2& fclNearest) {
  Candidate c;
  const Point2 rel = x - e.center;
  const double rho = rel.norm();
  const Point2 radial = rho > 0.0 ? Point2(rel / rho) : Point2(1.0, 0.0);
  const bool inside = rho <= e.radius;
  if (inside) {
    // FCL sees the point under the disk and reports x itself; the boundary point is radial.
    c.nearest = e.center + e.radius * radial;
    c.signedDistance = rho - e.radius;
  } else {
    c.nearest = fclNearest;
    c.signedDistance = (x - fclNearest).norm();
  }
  setGradient(c, x, inside, radial);
  return c;
}

Candidate boxCandidate(const Entry& e, const Point2& x, const Point2& fclNearest) {
  Candidate c;
  const Point2 local = e.rotation.transpose() * (x - e.center);
  const Point2 slack = e.halfExtents - local.cwiseAbs();  // >= 0 per axis inside
  // The face nearest (inside) or most violated (outside): the axis with the least slack.
  const int axis = slack.x() <= slack.y() ? 0 : 1;
  Point2 normalLocal = Point2::Zero();
  normalLocal[axis] = local[axis] >= 0.0 ? 1.0 : -1.0;
  const bool inside = slack.minCoeff() >= 0.0;
  if (inside) {
    Point2 onFace = local;
    onFace[axis] = normalLocal[axis] * e.halfExtents[axis];
    c.nearest = e.center + e.rotation * onFace;
    c.signedDistance = -slack[axis];
  } else {
    c.nearest = fclNearest;
    c.signedDistance = (x - fclNearest).norm();
  }
  setGradient(c, x, inside, e.rotation * normalLocal);
  return c;
}

Candidate polygonCandidate(const Entry& e, const Point2& x, const Point2& fclNearest,
                           int triangle) {
  Candidate c;
  // The walls give the boundary distance inside as well as outside; only the sign is 2-D.
  const bool inside = evenOddInside(x, e.ring);  // on the boundary either way: d ~ 0
  c.nearest = fclNearest;
  const double d = (x - fclNearest).norm();
  c.signedDistance = inside ? -d : d;
  const int edges = static_cast<int>(e.outwardNormals.size());
  const int edge = triangle >= 0 ? std::min(triangle / 2, edges - 1) : 0;
  setGradient(c, x, inside, e.outwardNormals[edge]);
  return c;
}

// How evaluate() calls FCL: the public fcl::distance for every kind (brute force), or with the
// allocation-free mesh traversal (broadphase).
enum class MeshPath { kFclDistance, kNoAllocation };

// One narrow-phase query of obstacle e against the point probe at x.
Candidate evaluate(const Entry& e, const fcl::CollisionObjectd& probe, const Point2& x,
                   MeshPath meshPath) {
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  fcl::DistanceResultd result;  // fresh: a result keeps a running minimum across queries
  if (e.kind == ObstacleKind::kPolygon && meshPath == MeshPath::kNoAllocation) {
    fcl_query::meshDistance(*e.object, probe, request, result);
  } else {
    fcl::distance(e.object.get(), &probe, request, result);
  }
  // nearest_points[0] is on e (the first object), in the world frame, at z = kLift.
  const Point2 p = result.nearest_points[0].head<2>();
  Candidate c;
  switch (e.kind) {
    case ObstacleKind::kCircle:
      c = circleCandidate(e, x, p);
      break;
    case ObstacleKind::kBox:
      c = boxCandidate(e, x, p);
      break;
    case ObstacleKind::kPolygon:
      c = polygonCandidate(e, x, p, result.b1);
      break;
  }
  c.obstacle = e.index;
  return c;
}

// The query point: a radius-0 sphere at (x, y, 0) with its AABB computed for the broadphase.
// It lives on the caller's stack; the non-owning aliasing shared_ptr avoids any allocation.
class Probe {
 public:
  explicit Probe(const Point2& x)
      : sphere_(0.0),
        object_(std::shared_ptr<fcl::CollisionGeometryd>(std::shared_ptr<void>(), &sphere_),
                pose(x)) {}
  const fcl::CollisionObjectd& object() const { return object_; }
  fcl::CollisionObjectd* mutableObject() { return &object_; }

 private:
  static fcl::Transform3d pose(const Point2& x) {
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() << x.x(), x.y(), 0.0;
    return tf;
  }
  fcl::Sphered sphere_;
  fcl::CollisionObjectd object_;  // its constructor computes the AABB
};

// The broadphase's pruning bound for a best signed distance so far: the 3-D FCL distance an
// obstacle would need to improve on it, slightly enlarged against rounding. When x is inside an
// obstacle (best <= 0) only obstacles whose footprint contains x can be deeper; their AABBs are
// at 3-D distance kLift, which the bound still admits.
double pruneBound(double best) {
  const double planar = std::max(best, 0.0);
  return std::sqrt(planar * planar + kLift * kLift) * (1.0 + 1e-10);
}

// The planar field's part of the shared broadphase query (fcl_broadphase_query.hpp).
struct PlanarTraits {
  using Point = Point2;
  using Entry = hb::Entry;
  using Candidate = hb::Candidate;
  static constexpr bool kLowerIndexWinsTies = false;
  static Candidate evaluate(const Entry& e, const fcl::CollisionObjectd& probe, const Point2& x) {
    return hb::evaluate(e, probe, x, MeshPath::kNoAllocation);
  }
  static double pruneBound(double best) { return hb::pruneBound(best); }
};
using PlanarQuery = fcl_query::BroadphaseQuery<PlanarTraits>;

}  // namespace

struct PlanarShapeTable::Impl {
  double vehicleRadius = 0.0;
  std::vector<ObstacleSpec> specs;
  std::vector<Entry> entries;  // not resized after construction: FCL user data points here
  fcl::DynamicAABBTreeCollisionManagerd broadphase;

  ClearanceQuery finish(const Candidate& c, const Point2& x) const {
    ClearanceQuery q;
    q.distance = c.signedDistance - vehicleRadius;
    q.nearest = c.obstacle >= 0 ? c.nearest : x;
    q.gradient = c.gradient;
    q.obstacle = c.obstacle;
    return q;
  }
};

PlanarShapeTable::PlanarShapeTable(std::vector<ObstacleSpec> obstacles, double vehicleRadius,
                                   double broadphasePiece)
    : impl_(std::make_unique<Impl>()) {
  if (!(vehicleRadius >= 0.0) || !std::isfinite(vehicleRadius)) {
    throw std::invalid_argument("ObstacleField: vehicle radius must be finite and >= 0");
  }
  impl_->vehicleRadius = vehicleRadius;
  impl_->specs = std::move(obstacles);
  impl_->entries.reserve(impl_->specs.size());
  std::vector<fcl::CollisionObjectd*> objects;
  for (std::size_t i = 0; i < impl_->specs.size(); ++i) {
    impl_->entries.push_back(makeEntry(impl_->specs[i], static_cast<int>(i)));
  }
  for (std::size_t i = 0; i < impl_->entries.size(); ++i) {
    Entry& e = impl_->entries[i];
    e.object->setUserData(&e);
    if (e.kind == ObstacleKind::kBox) addProxies(e, impl_->specs[i], broadphasePiece);
    for (auto& proxy : e.proxies) {
      proxy->setUserData(&e);
      objects.push_back(proxy.get());
    }
    if (e.proxies.empty()) objects.push_back(e.object.get());
  }
  impl_->broadphase.registerObjects(objects);
  impl_->broadphase.setup();
}

PlanarShapeTable::~PlanarShapeTable() = default;

ClearanceQuery PlanarShapeTable::query(const Point2& x, const ObstacleFilter& filter,
                                       double cutoff) const {
  Probe probe(x);
  PlanarQuery q(x, probe.object(), filter);
  if (cutoff + impl_->vehicleRadius < kInf) q.setCutoff(cutoff + impl_->vehicleRadius);
  return impl_->finish(q.run(impl_->broadphase, probe.mutableObject()), x);
}

ClearanceQuery PlanarShapeTable::queryNormalised(const Point2& x, const ObstacleWidths& widths,
                                                 const ObstacleFilter& filter) const {
  Probe probe(x);
  PlanarQuery q(x, probe.object(), filter);
  q.setNormalised(widths, impl_->vehicleRadius);
  return impl_->finish(q.run(impl_->broadphase, probe.mutableObject()), x);
}

ClearanceQuery PlanarShapeTable::queryBruteForce(const Point2& x) const {
  Probe probe(x);
  Candidate best;
  for (const Entry& e : impl_->entries) {
    const Candidate c = evaluate(e, probe.object(), x, MeshPath::kFclDistance);
    if (c.signedDistance < best.signedDistance) best = c;
  }
  return impl_->finish(best, x);
}

double PlanarShapeTable::vehicleRadius() const {
  return impl_->vehicleRadius;
}
int PlanarShapeTable::size() const {
  return static_cast<int>(impl_->specs.size());
}
const std::vector<ObstacleSpec>& PlanarShapeTable::obstacles() const {
  return impl_->specs;
}

}  // namespace hb
