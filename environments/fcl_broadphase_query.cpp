#include "environments/fcl_broadphase_query.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>
#include <fcl/narrowphase/detail/traversal/collision_node.h>
#include <fcl/narrowphase/detail/traversal/distance/mesh_shape_distance_traversal_node.h>

namespace hb::fcl_query {
namespace {

// The OBBRSS of a point: what fcl's generic fitter computes for a radius-0 sphere, built directly.
fcl::OBBRSSd pointVolume(const fcl::Vector3d& p) {
  fcl::OBBRSSd bv;
  bv.obb.axis.setIdentity();
  bv.obb.To = p;
  bv.obb.extent.setZero();
  bv.rss.axis.setIdentity();
  bv.rss.To = p;
  bv.rss.l[0] = bv.rss.l[1] = 0.0;
  bv.rss.r = 0.0;
  return bv;
}

}  // namespace

void meshDistance(const fcl::CollisionObjectd& mesh, const fcl::CollisionObjectd& probe,
                  const fcl::DistanceRequestd& request, fcl::DistanceResultd& result) {
  using Mesh = fcl::BVHModel<fcl::OBBRSSd>;
  using Solver = fcl::detail::GJKSolver_libccdd;
  const auto& model = static_cast<const Mesh&>(*mesh.collisionGeometry());
  const Solver solver;
  fcl::detail::MeshShapeDistanceTraversalNodeOBBRSS<fcl::Sphered, Solver> node;
  node.request = request;
  node.result = &result;
  node.model1 = &model;
  node.tf1 = mesh.getTransform();
  node.model2 = &static_cast<const fcl::Sphered&>(*probe.collisionGeometry());
  node.tf2 = probe.getTransform();
  node.nsolver = &solver;
  node.vertices = model.vertices;
  node.tri_indices = model.tri_indices;
  node.model2_bv = pointVolume(probe.getTranslation());
  fcl::detail::distance(&node);
}

}  // namespace hb::fcl_query
