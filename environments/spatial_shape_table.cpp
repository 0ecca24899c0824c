// SpatialShapeTable: FCL collision objects for the obstacles of a 3-D map (primitives with their
// pose, meshes as BVHModel<OBBRSS>), a DynamicAABBTree broadphase over them, and the signed
// post-processing: FCL in unsigned mode answers for points outside a primitive (closed forms inside
// FCL, see /work/shared/notes/fcl-0.7.md) and reports contact (-1, no nearest point) inside, so
// inside tests, depths and boundary points come from each primitive's closed form here. A mesh's
// surface distance is FCL's in and out; its inside is a closed mesh's generalised winding number.
#include "environments/spatial_shape_table.hpp"

#include "environments/fcl_broadphase_query.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>
#include <fcl/narrowphase/detail/traversal/collision_node.h>
#include <fcl/narrowphase/detail/traversal/distance/mesh_shape_distance_traversal_node.h>
#include <fcl/narrowphase/distance.h>

namespace hb {
namespace {

using Vec3 = Eigen::Vector3d;
using Mesh = fcl::BVHModel<fcl::OBBRSSd>;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Below this distance (relative to the coordinates' size) the direction of x - p carries
// rounding errors above ~1e-7 and the boundary's normal is used as the gradient instead.
double tinyDistance(const Vec3& x) {
  return 1e-9 * (1.0 + x.cwiseAbs().maxCoeff());
}

// One obstacle as the queries see it: its pose and sizes for the closed forms, the mesh data for
// the winding number, and its FCL object (whose user data points back here).
struct Entry {
  int index = -1;
  SolidKind kind = SolidKind::kSphere;
  Vec3 center = Vec3::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // local -> world
  double radius = 0.0;
  Vec3 halfExtents = Vec3::Zero();
  double halfLength = 0.0;                   // cylinder, capsule: half the axis segment
  std::shared_ptr<const TriangleMesh> mesh;  // local frame
  std::vector<Vec3> outwardNormals;          // mesh: one unit normal per triangle
  std::unique_ptr<fcl::CollisionObjectd> object;
};

struct Candidate {
  double signedDistance = kInf;  // sd_O(x), vehicle radius not yet subtracted
  Vec3 nearest = Vec3::Zero();
  Vec3 gradient = Vec3::Zero();
  int obstacle = -1;
};

void requireFinite(const Vec3& p, const std::string& what) {
  if (!p.allFinite()) throw std::invalid_argument(what + ": non-finite coordinate");
}

void requirePositive(double v, const std::string& what, const char* field) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw std::invalid_argument(what + ": " + field + " must be finite and > 0");
}

// The signed volume of a triangle soup times 6: > 0 when the triangles are wound
// counter-clockwise seen from outside (outward normals by the right-hand rule).
double sixVolume(const TriangleMesh& m) {
  double v = 0.0;
  for (const Eigen::Vector3i& t : m.triangles) {
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]]));
  }
  return v;
}

std::shared_ptr<Mesh> fclMesh(const TriangleMesh& m) {
  std::vector<fcl::Vector3d> vertices(m.vertices.begin(), m.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(m.triangles.size());
  for (const Eigen::Vector3i& t : m.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  auto model = std::make_shared<Mesh>();
  model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  model->addSubModel(vertices, triangles);
  model->endModel();
  model->computeLocalAABB();
  return model;
}

void setMesh(Entry& e, const SolidSpec& spec, const std::string& what) {
  if (!spec.mesh || spec.mesh->triangles.empty())
    throw std::invalid_argument(what + ": mesh without triangles");
  const TriangleMesh& m = *spec.mesh;
  for (const Vec3& v : m.vertices) requireFinite(v, what);
  const int n = static_cast<int>(m.vertices.size());
  for (const Eigen::Vector3i& t : m.triangles) {
    if (t.minCoeff() < 0 || t.maxCoeff() >= n)
      throw std::invalid_argument(what + ": triangle vertex index out of range");
  }
  e.mesh = spec.mesh;
  const double orientation = sixVolume(m) < 0 ? -1.0 : 1.0;
  for (const Eigen::Vector3i& t : m.triangles) {
    const Vec3 nrm =
        (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    const double len = nrm.norm();
    e.outwardNormals.push_back(len > 0 ? Vec3(orientation * nrm / len) : Vec3::UnitZ());
  }
}

fcl::Transform3d poseOf(const Entry& e) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = e.rotation;
  tf.translation() = e.center;
  return tf;
}

Entry makeEntry(const SolidSpec& spec, int index) {
  const std::string what = "obstacle " + std::to_string(index) + " '" + spec.name + "'";
  Entry e;
  e.index = index;
  e.kind = spec.kind;
  requireFinite(spec.center, what);
  const double qn = spec.rotation.norm();
  if (!(qn > 0.0) || !std::isfinite(qn)) throw std::invalid_argument(what + ": bad rotation");
  e.center = spec.center;
  e.rotation = spec.rotation.normalized().toRotationMatrix();
  std::shared_ptr<fcl::CollisionGeometryd> shape;
  switch (spec.kind) {
    case SolidKind::kSphere:
      requirePositive(spec.radius, what, "radius");
      e.radius = spec.radius;
      shape = std::make_shared<fcl::Sphered>(spec.radius);
      break;
    case SolidKind::kBox:
      requireFinite(spec.halfExtents, what);
      requirePositive(spec.halfExtents.minCoeff(), what, "half extents");
      e.halfExtents = spec.halfExtents;
      shape = std::make_shared<fcl::Boxd>(2 * spec.halfExtents);
      break;
    case SolidKind::kCylinder:
    case SolidKind::kCapsule:
      requirePositive(spec.radius, what, "radius");
      requirePositive(spec.length, what, "length");
      e.radius = spec.radius;
      e.halfLength = 0.5 * spec.length;
      if (spec.kind == SolidKind::kCylinder) {
        shape = std::make_shared<fcl::Cylinderd>(spec.radius, spec.length);
      } else {
        shape = std::make_shared<fcl::Capsuled>(spec.radius, spec.length);
      }
      break;
    case SolidKind::kMesh:
      setMesh(e, spec, what);
      shape = fclMesh(*spec.mesh);
      break;
  }
  e.object = std::make_unique<fcl::CollisionObjectd>(shape, poseOf(e));
  return e;
}

// A primitive's closed form at a local point: the signed distance, the nearest boundary point and
// the outward normal there (all local). Used inside (where FCL reports only contact) and wherever
// FCL reports contact for a point on the boundary.
struct LocalAnswer {
  double sd = 0.0;
  Vec3 nearest = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
};

LocalAnswer sphereLocal(const Entry& e, const Vec3& l) {
  const double rho = l.norm();
  const Vec3 radial = rho > 0.0 ? Vec3(l / rho) : Vec3::UnitX();
  return {rho - e.radius, e.radius * radial, radial};
}

LocalAnswer boxLocal(const Entry& e, const Vec3& l) {
  const Vec3 slack = e.halfExtents - l.cwiseAbs();  // >= 0 per axis inside
  LocalAnswer a;
  if (slack.minCoeff() >= 0.0) {
    int axis = 0;
    slack.minCoeff(&axis);
    a.normal = Vec3::Zero();
    a.normal[axis] = l[axis] >= 0.0 ? 1.0 : -1.0;
    a.nearest = l;
    a.nearest[axis] = a.normal[axis] * e.halfExtents[axis];
    a.sd = -slack[axis];
    return a;
  }
  a.nearest = l.cwiseMax(-e.halfExtents).cwiseMin(e.halfExtents);
  const Vec3 away = l - a.nearest;
  a.sd = away.norm();
  int axis = 0;
  slack.minCoeff(&axis);
  Vec3 n = Vec3::Zero();
  n[axis] = l[axis] >= 0.0 ? 1.0 : -1.0;
  a.normal = a.sd > 0.0 ? Vec3(away / a.sd) : n;
  return a;
}

LocalAnswer cylinderLocal(const Entry& e, const Vec3& l) {
  const double rho = l.head<2>().norm();
  const Vec3 radial = rho > 0.0 ? Vec3(l.x() / rho, l.y() / rho, 0.0) : Vec3::UnitX();
  const double side = rho - e.radius;                 // > 0 outside the infinite cylinder
  const double cap = std::abs(l.z()) - e.halfLength;  // > 0 beyond the caps' planes
  const Vec3 capNormal(0.0, 0.0, l.z() >= 0.0 ? 1.0 : -1.0);
  LocalAnswer a;
  if (side <= 0.0 && cap <= 0.0) {
    if (side >= cap) {
      a = {side, Vec3(e.radius * radial.x(), e.radius * radial.y(), l.z()), radial};
    } else {
      a = {cap, Vec3(l.x(), l.y(), capNormal.z() * e.halfLength), capNormal};
    }
    return a;
  }
  const double r = std::min(rho, e.radius);
  a.nearest = Vec3(r * radial.x(), r * radial.y(), std::clamp(l.z(), -e.halfLength, e.halfLength));
  // x - nearest from its radial and axial parts: exact directions even within rounding of the
  // surface, where l - nearest would be noise.
  const Vec3 away = std::max(side, 0.0) * radial + std::max(cap, 0.0) * capNormal;
  a.sd = away.norm();
  a.normal = a.sd > 0.0 ? Vec3(away / a.sd) : (side > cap ? radial : capNormal);
  return a;
}

LocalAnswer capsuleLocal(const Entry& e, const Vec3& l) {
  const Vec3 axisPoint(0.0, 0.0, std::clamp(l.z(), -e.halfLength, e.halfLength));
  const Vec3 rel = l - axisPoint;
  const double s = rel.norm();
  const Vec3 dir = s > 0.0 ? Vec3(rel / s) : Vec3::UnitX();
  return {s - e.radius, axisPoint + e.radius * dir, dir};
}

LocalAnswer primitiveLocal(const Entry& e, const Vec3& l) {
  switch (e.kind) {
    case SolidKind::kSphere:
      return sphereLocal(e, l);
    case SolidKind::kBox:
      return boxLocal(e, l);
    case SolidKind::kCylinder:
      return cylinderLocal(e, l);
    case SolidKind::kCapsule:
    case SolidKind::kMesh:
      break;
  }
  return capsuleLocal(e, l);
}

// The generalised winding number of a closed mesh around local point l (Van Oosterom and
// Strackee's solid angle per triangle, summed over 4 pi): ~1 inside, ~0 outside, whatever the
// mesh's convexity. Its sign follows the mesh's orientation, hence the absolute value.
double windingNumber(const TriangleMesh& m, const Vec3& l) {
  double total = 0.0;
  for (const Eigen::Vector3i& t : m.triangles) {
    const Vec3 a = m.vertices[t[0]] - l, b = m.vertices[t[1]] - l, c = m.vertices[t[2]] - l;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * std::atan2(num, den);
  }
  return std::abs(total) / (4.0 * M_PI);
}

// Fills the gradient from the nearest boundary point: away from the obstacle outside, towards the
// boundary inside; `normal` (outward, world) when x is (numerically) on the boundary.
void setGradient(Candidate& c, const Vec3& x, bool inside, const Vec3& normal) {
  const Vec3 away = inside ? Vec3(c.nearest - x) : Vec3(x - c.nearest);
  const double d = away.norm();
  c.gradient = d > tinyDistance(x) ? Vec3(away / d) : normal;
}

enum class MeshPath { kFclDistance, kNoAllocation };

Candidate meshCandidate(const Entry& e, const fcl::CollisionObjectd& probe, const Vec3& x,
                        MeshPath path) {
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  fcl::DistanceResultd result;
  if (path == MeshPath::kNoAllocation) {
    fcl_query::meshDistance(*e.object, probe, request, result);
  } else {
    fcl::distance(e.object.get(), &probe, request, result);
  }
  Candidate c;
  const Vec3 local = e.rotation.transpose() * (x - e.center);
  const bool inside = e.mesh->closed && windingNumber(*e.mesh, local) > 0.5;
  // A point exactly on a triangle is contact for FCL (no distance, no nearest point): then x is
  // its own nearest point.
  const bool contact = !(result.min_distance > 0.0) || !std::isfinite(result.min_distance);
  // FCL 0.7 returns mesh-shape nearest points in the mesh's own frame (primitives': world).
  c.nearest = contact ? x : Vec3(e.object->getTransform() * result.nearest_points[0]);
  const double d = (x - c.nearest).norm();
  c.signedDistance = inside ? -d : d;
  const int tri =
      result.b1 >= 0 && result.b1 < static_cast<int>(e.outwardNormals.size()) ? result.b1 : 0;
  setGradient(c, x, inside, e.rotation * e.outwardNormals[static_cast<std::size_t>(tri)]);
  return c;
}

Candidate primitiveCandidate(const Entry& e, const fcl::CollisionObjectd& probe, const Vec3& x) {
  const Vec3 local = e.rotation.transpose() * (x - e.center);
  const LocalAnswer closed = primitiveLocal(e, local);
  Candidate c;
  // The gradient is the closed form's: its local normal is exact along faces (x - p from world
  // coordinates is rounding noise within ~1e-13 of the boundary).
  const Vec3 normal = e.rotation * closed.normal;
  if (closed.sd > 0.0) {
    fcl::DistanceRequestd request;
    request.enable_nearest_points = true;
    fcl::DistanceResultd result;
    fcl::distance(e.object.get(), &probe, request, result);
    if (result.min_distance > 0.0 && std::isfinite(result.min_distance)) {
      c.nearest = result.nearest_points[0];  // on e (the first object), world frame
      c.signedDistance = (x - c.nearest).norm();
      c.gradient = normal;
      return c;
    }
  }
  // Inside, or on the boundary where FCL reports contact: the closed form.
  c.nearest = e.center + e.rotation * closed.nearest;
  c.signedDistance = closed.sd;
  c.gradient = normal;
  return c;
}

Candidate evaluate(const Entry& e, const fcl::CollisionObjectd& probe, const Vec3& x,
                   MeshPath path) {
  Candidate c = e.kind == SolidKind::kMesh ? meshCandidate(e, probe, x, path)
                                           : primitiveCandidate(e, probe, x);
  c.obstacle = e.index;
  return c;
}

// The query point: a radius-0 sphere at x with its AABB computed for the broadphase. It lives on
// the caller's stack; the non-owning aliasing shared_ptr avoids any allocation.
class Probe {
 public:
  explicit Probe(const Vec3& x)
      : sphere_(0.0),
        object_(std::shared_ptr<fcl::CollisionGeometryd>(std::shared_ptr<void>(), &sphere_),
                pose(x)) {}
  const fcl::CollisionObjectd& object() const { return object_; }
  fcl::CollisionObjectd* mutableObject() { return &object_; }

 private:
  static fcl::Transform3d pose(const Vec3& x) {
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() = x;
    return tf;
  }
  fcl::Sphered sphere_;
  fcl::CollisionObjectd object_;  // its constructor computes the AABB
};

// The broadphase's pruning bound for a best signed distance so far, slightly enlarged against
// rounding. Inside an obstacle (best <= 0) only obstacles whose AABB contains x (at distance 0)
// can be deeper; a tiny positive bound still admits them.
double pruneBound(double best) {
  return std::max(best, 0.0) * (1.0 + 1e-10) + std::numeric_limits<double>::min();
}

// The 3-D field's part of the shared broadphase query (fcl_broadphase_query.hpp). Ties go to
// the lower index, so the answer does not depend on the tree's traversal order.
struct SpatialTraits {
  using Point = Vec3;
  using Entry = hb::Entry;
  using Candidate = hb::Candidate;
  static constexpr bool kLowerIndexWinsTies = true;
  static Candidate evaluate(const Entry& e, const fcl::CollisionObjectd& probe, const Vec3& x) {
    return hb::evaluate(e, probe, x, MeshPath::kNoAllocation);
  }
  static double pruneBound(double best) { return hb::pruneBound(best); }
};
using SpatialQuery = fcl_query::BroadphaseQuery<SpatialTraits>;

}  // namespace

struct SpatialShapeTable::Impl {
  double vehicleRadius = 0.0;
  std::vector<SolidSpec> specs;
  std::vector<Entry> entries;  // not resized after construction: FCL user data points here
  fcl::DynamicAABBTreeCollisionManagerd broadphase;

  Clearance finish(const Candidate& c, const Vec3& x) const {
    Clearance q;
    q.distance = c.signedDistance - vehicleRadius;
    q.nearest = c.obstacle >= 0 ? c.nearest : x;
    q.gradient = c.gradient;
    q.obstacle = c.obstacle;
    return q;
  }
};

SpatialShapeTable::SpatialShapeTable(std::vector<SolidSpec> obstacles, double vehicleRadius)
    : impl_(std::make_unique<Impl>()) {
  if (!(vehicleRadius >= 0.0) || !std::isfinite(vehicleRadius))
    throw std::invalid_argument("ObstacleField: vehicle radius must be finite and >= 0");
  impl_->vehicleRadius = vehicleRadius;
  impl_->specs = std::move(obstacles);
  impl_->entries.reserve(impl_->specs.size());
  for (std::size_t i = 0; i < impl_->specs.size(); ++i) {
    impl_->entries.push_back(makeEntry(impl_->specs[i], static_cast<int>(i)));
  }
  std::vector<fcl::CollisionObjectd*> objects;
  for (Entry& e : impl_->entries) {
    e.object->setUserData(&e);
    objects.push_back(e.object.get());
  }
  impl_->broadphase.registerObjects(objects);
  impl_->broadphase.setup();
}

SpatialShapeTable::~SpatialShapeTable() = default;

Clearance SpatialShapeTable::query(const Vec3& x, const ObstacleFilter& filter,
                                   double cutoff) const {
  Probe probe(x);
  SpatialQuery q(x, probe.object(), filter);
  if (cutoff + impl_->vehicleRadius < kInf) q.setCutoff(cutoff + impl_->vehicleRadius);
  return impl_->finish(q.run(impl_->broadphase, probe.mutableObject()), x);
}

Clearance SpatialShapeTable::queryNormalised(const Vec3& x, const ObstacleWidths& widths,
                                             const ObstacleFilter& filter) const {
  Probe probe(x);
  SpatialQuery q(x, probe.object(), filter);
  q.setNormalised(widths, impl_->vehicleRadius);
  return impl_->finish(q.run(impl_->broadphase, probe.mutableObject()), x);
}

Clearance SpatialShapeTable::queryBruteForce(const Vec3& x) const {
  Probe probe(x);
  Candidate best;
  for (const Entry& e : impl_->entries) {
    const Candidate c = evaluate(e, probe.object(), x, MeshPath::kFclDistance);
    if (c.signedDistance < best.signedDistance) best = c;
  }
  return impl_->finish(best, x);
}

int SpatialShapeTable::size() const {
  return static_cast<int>(impl_->specs.size());
}
double SpatialShapeTable::vehicleRadius() const {
  return impl_->vehicleRadius;
}
const std::vector<SolidSpec>& SpatialShapeTable::obstacles() const {
  return impl_->specs;
}

}  // namespace hb
