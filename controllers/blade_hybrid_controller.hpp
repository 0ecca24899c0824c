// BladeHybridController: the hybrid controller H_c of Section IV on an obstacle map, for any
// number K of blocking-blade pairs (one pair per saddle of the single-barrier V, see
// construction/blocking_blade.hpp), on a single integrator.
//
// Mode q in {0, ..., 2^K - 1}: bit k says which blade of pair k is excluded from O_q (0: W_k1,
// 1: W_k2). V_q(x) = 1/2 |x - x_t|^2 + B(d̄_q(x)), d̄_q the clearance from the obstacles and the
// selected blade of every pair (FCL, one broadphase over all of them, blades cut into short pieces
// so that it prunes, with a per-mode filter), V_q = +inf outside O_q. The hysteresis compares V_q
// with its neighbours q^k (pair k flipped):
//   C_c = {V_q <= mu min(V_q, min_k V_q^k)} u {V_q <= gamma}
//   D_c = {V_q >= (mu - lambda) min_k V_q^k},   Q_c = {q^k : V_q >= (mu - lambda) V_q^k}.
// Flipping a pair whose blade is not the nearest part of the excluded set can only bring a blade
// nearer, so it never lowers V: only the pair k* of the nearest blade (within the barrier width)
// matters, and an evaluation costs two field queries whatever K is. With K = 1 this is exactly
// the paper's controller with V_1, V_2 of Example 5.2. Where no blade is nearest the jump-set
// function is (mu - lambda - 1) V_q > 0 (its value where k* appears, so it stays continuous),
// and at the target, where V_q = 0, it is the least positive double: as for the
// HybridLyapunovController, A x {q} is taken out of D_c (see that header). A measurement inside
// an obstacle (noise larger than the clearance; in no O_q) is in C_c and not in D_c, and u leaves
// the obstacle along its outward normal at 1 m/s (the single barrier's escape): without that
// extension C_c u D_c would not cover it and the solution would end as no_solution. Metres, m^2.
//
// Speed. control, flowSetValue, jumpSetValue and jumpModes at one (y, q) share one evaluation
// (the simulator calls them at the same point: a step's end, then the next step's first stage):
// the last one is kept per thread (thread_local, keyed by this controller's serial number, y's
// bits and q; no lock, no allocation), so a point costs one field query for control and at most
// one more for the flip. Both queries are cut off at the barrier width: B and B' vanish beyond
// it, so the values are bitwise those of unbounded queries while far blade pieces are pruned.
// lyapunov() and regionClearance() stay exact, uncached queries.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/barrier_lyapunov.hpp"
#include "controllers/hybrid_lyapunov_controller.hpp"
#include "core/closed_loop.hpp"
#include "environments/obstacle_field.hpp"

namespace hb {

class BladeHybridController final : public Controller {
 public:
  // Throws std::invalid_argument for more than 30 pairs or impossible parameters. widths: per
  // obstacle and per pair (see BarrierWidths; empty: every part has the barrier's width); with
  // them d̄_q is the normalised clearance of environments/barrier_clearance_field.hpp, the
  // blades of pair k counting with width widths.pairs[k].
  BladeHybridController(const std::vector<ObstacleSpec>& obstacles,
                        const std::vector<std::array<ObstacleSpec, 2>>& wedgePairs,
                        double vehicleRadius, const Point2& target, Barrier barrier,
                        HysteresisParameters parameters, const BarrierWidths& widths = {});

  std::string name() const override { return "hybrid"; }
  int numModes() const override { return 1 << pairs_; }
  void control(const Vec& y, int q, Vec& u) const override;
  double flowSetValue(const Vec& y, int q) const override;
  double jumpSetValue(const Vec& y, int q) const override;
  void jumpModes(const Vec& y, int q, ModeCandidates& out) const override;
  // Per pair, the wedge farther from y0 is excluded (the vehicle starts well inside O_q).
  int initialMode(const Vec& y0) const override;
  // d̄_q(y): the clearance from the complement of O_q.
  double domainClearance(const Vec& y, int q) const override;

  int pairs() const { return pairs_; }
  // V_q(y) and its clearance d̄_q(y) (exact, uncached).
  double lyapunov(const Vec& y, int q) const;
  bool hasModeLyapunov() const override { return true; }
  double modeLyapunov(const Vec& y, int q) const override { return lyapunov(y, q); }
  Clearance regionClearance(const Point2& y, int q) const;
  // The clearance from the obstacles alone (no blades): <= 0 where y is inside one.
  Clearance obstacleClearance(const Point2& y) const;
  // The pair k of a part of the field (Clearance::obstacle of regionClearance), -1 for an
  // obstacle of the map.
  int pairOfPart(int part) const;
  const HysteresisParameters& parameters() const { return p_; }

 private:
  // What the four calls share at one (y, q). The planar table's answers (Point2), as the
  // queries below: no Vec copies per step.
  struct Evaluation {
    ClearanceQuery c;  // d̄_q(y) when near; else only c.distance >= width is known
    bool near;         // d̄_q(y) < width
    double v;          // V_q(y)
    int kStar;         // -1 when the nearest part is an obstacle or none is within the width
    bool flipDone;     // vFlip is computed (always when kStar < 0)
    double vFlip;      // V_q^k*(y), +inf when there is no k*
  };
  // The evaluation at (y, q), from this thread's cache when it holds that point; with
  // withFlip, vFlip is computed too.
  const Evaluation& evaluate(const Vec& y, int q, bool withFlip) const;
  double valueFrom(const Point2& y, double clearance) const;
  // d̄_q(y), exact where it is below the barrier width (cut off there when widths are uniform).
  ClearanceQuery nearClearance(const Point2& y, int q) const;
  // regionClearance and obstacleClearance as the planar table answers them.
  ClearanceQuery planarRegion(const Point2& y, int q) const;
  ClearanceQuery planarObstacles(const Point2& y) const;

  // The field's parts: the obstacles, then every blade cut into pieces no longer than the
  // barrier width; group[i] is -1 for an obstacle, 2 k + side for a piece of blade (k, side).
  struct Parts {
    std::vector<ObstacleSpec> specs;
    std::vector<int> group;
  };
  static Parts layout(const std::vector<ObstacleSpec>& obstacles,
                      const std::vector<std::array<ObstacleSpec, 2>>& pairs, double piece);

  std::uint64_t serial_;  // unique per controller constructed: the evaluation cache's key
  // One width per part (an obstacle's, or its blade pair's); empty when uniform.
  static std::vector<double> partWidths(const Parts& parts, const BarrierWidths& widths,
                                        std::size_t obstacles, std::size_t pairs);

  Parts parts_;
  ObstacleField field_;
  std::optional<ObstacleWidths> widths_;  // per part; none: plain clearances
  int obstacles_;
  int pairs_;
  Point2 target_;
  Barrier barrier_;
  HysteresisParameters p_;
};

}  // namespace hb
