// The JSON report of a 3-D map (see env_report3d.hpp).
#include "experiment/env_report3d.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/critical_points.hpp"

namespace hb {
namespace {

nlohmann::json columnsJson(const Eigen::MatrixXd& m) {
  nlohmann::json j = nlohmann::json::array();
  for (Eigen::Index c = 0; c < m.cols(); ++c) j.push_back(vecJson(m.col(c)));
  return j;
}

// V = 1/2 |x - x_t|^2 + B(d) on one field; null (JSON) where d <= 0.
double barrierValue(const DistanceField& f, const Barrier& b, const Eigen::Vector3d& target,
                    const Eigen::Vector3d& x) {
  const double d = f.clearance(x).distance;
  return d > 0 ? 0.5 * (x - target).squaredNorm() + b.value(d) : INFINITY;
}

nlohmann::json finiteOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nullptr;
}

// The section through the target and the first saddle (or, without saddles, through the target
// and the first obstacle's centre, across world z).
nlohmann::json sectionJson(const EnvironmentSpec& env, const MapFields& f, int cells) {
  Eigen::Vector3d origin = env.target, a = Eigen::Vector3d::UnitX(), b = Eigen::Vector3d::UnitY();
  const CriticalPointNd* saddle = nullptr;
  for (const CriticalPointNd& c : f.singleBarrierCriticalNd)
    if (c.kind == CriticalKind::kSaddle) {
      saddle = &c;
      break;
    }
  Eigen::Vector3d towards = Eigen::Vector3d::Zero();
  if (saddle) {
    towards = Eigen::Vector3d(saddle->position.head<3>()) - env.target;
    const Eigen::MatrixXd u = saddle->unstableBasis();
    if (u.cols() > 0) b = Eigen::Vector3d(u.col(0).head<3>());
  } else if (!env.solids.empty()) {
    towards = env.solids.front().center - env.target;
    b = Eigen::Vector3d::UnitZ();
  }
  if (towards.norm() > 1e-12) a = towards.normalized();
  b = (b - b.dot(a) * a);
  if (b.norm() < 1e-9) b = a.unitOrthogonal();
  b.normalize();
  // Extent: the workspace's diagonal, centred between target and saddle, cut to the box below.
  const double half = 0.5 * (env.boundsHi - env.boundsLo).norm();
  const Eigen::Vector3d centre = origin + 0.5 * towards;
  const int nu = std::max(3, cells), nv = std::max(3, cells * 2 / 3);
  nlohmann::json grid = {{"origin", vecJson(centre)},
                         {"axes", {vecJson(a), vecJson(b)}},
                         {"u", nlohmann::json::array()},
                         {"v", nlohmann::json::array()}};
  const double hu = 0.6 * half, hv = 0.4 * half;
  for (int i = 0; i < nu; ++i) grid["u"].push_back(-hu + 2 * hu * i / (nu - 1));
  for (int j = 0; j < nv; ++j) grid["v"].push_back(-hv + 2 * hv * j / (nv - 1));
  nlohmann::json V = nlohmann::json::array(), V1 = V, V2 = V, D = V;
  for (int j = 0; j < nv; ++j) {
    nlohmann::json rv = nlohmann::json::array(), r1 = rv, r2 = rv, rd = rv;
    for (int i = 0; i < nu; ++i) {
      const Eigen::Vector3d x =
          centre + grid["u"][i].get<double>() * a + grid["v"][j].get<double>() * b;
      const bool inside =
          ((x - env.boundsLo).array() >= 0).all() && ((env.boundsHi - x).array() >= 0).all();
      if (!inside) {
        for (auto* r : {&rv, &r1, &r2, &rd}) r->push_back(nullptr);
        continue;
      }
      rd.push_back(f.obstacles->clearance(x).distance);
      rv.push_back(finiteOrNull(barrierValue(*f.obstacles, f.barrier, env.target, x)));
      r1.push_back(f.regionComplement[0] ? finiteOrNull(barrierValue(*f.regionComplement[0],
                                                                     f.barrier, env.target, x))
                                         : nullptr);
      r2.push_back(f.regionComplement[1] ? finiteOrNull(barrierValue(*f.regionComplement[1],
                                                                     f.barrier, env.target, x))
                                         : nullptr);
    }
    V.push_back(rv), V1.push_back(r1), V2.push_back(r2), D.push_back(rd);
  }
  grid["V"] = V, grid["V_1"] = V1, grid["V_2"] = V2, grid["clearance"] = D;
  return grid;
}

}  // namespace

nlohmann::json criticalJson3d(const CriticalPointNd& c) {
  return {{"kind", toString(c.kind)},
          {"position", vecJson(c.position)},
          {"eigenvalues", vecJson(c.eigenvalues)},
          {"unstable", columnsJson(c.unstableBasis())},
          {"stable", columnsJson(c.stableBasis())},
          {"value", c.value},
          {"gradient_norm", c.gradientNorm}};
}

nlohmann::json envJson3d(const EnvironmentSpec& env, const MapFields& f,
                         const HysteresisParameters& h, int cells) {
  nlohmann::json j = mapJson(env, f);
  j["dimension"] = 3;
  j["hysteresis"] = {{"mu", h.mu}, {"lambda", h.lambda}, {"gamma", h.gamma}};
  for (int q = 0; q < 2; ++q) {
    nlohmann::json w = nlohmann::json::array();
    for (const SolidSpec& o : f.walls[static_cast<std::size_t>(q)]) w.push_back(obstacleJson(o));
    j["walls"][std::to_string(q + 1)] = w;
  }
  nlohmann::json single = nlohmann::json::array();
  for (const CriticalPointNd& c : f.singleBarrierCriticalNd) single.push_back(criticalJson3d(c));
  j["critical_points"]["single_barrier"] = single;
  j["section"] = sectionJson(env, f, cells);
  return j;
}

}  // namespace hb
