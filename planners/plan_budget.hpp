// PlanBudget: the termination condition every OMPL plan of hybridbench runs under (geometric and
// control planners alike): an iteration budget OR-ed with a wall-clock cap, recording which one
// ended the plan. Seconds.
#pragma once

#include <atomic>
#include <chrono>

namespace hb {

// Evaluated by the planner once per iteration: counts, and stops at the iteration budget (as
// ompl::base::IterationTerminationCondition(N): the first N + 1 evaluations pass) or at the
// wall-clock cap, recording which. The clock is read every 32 evaluations (it costs more than a
// cheap planner iteration on a VM). Relaxed atomics without read-modify-write: PRM's
// solution-checking thread evaluates it too (a lost count there only adds to PRM's documented
// nondeterminism), and single-threaded planners pay no locked instruction.
struct PlanBudget {
  using Clock = std::chrono::steady_clock;
  long limit = 0;  // iterations; 0 = the wall-clock cap only
  Clock::time_point deadline;
  std::atomic<long> calls{0};
  std::atomic<bool> capHit{false};
  // A budget of `iterations` (0 = none) with its cap `seconds` after now.
  PlanBudget(long iterations, double seconds)
      : limit(iterations),
        deadline(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(seconds))) {}
  bool operator()() {
    const long n = calls.load(std::memory_order_relaxed);
    calls.store(n + 1, std::memory_order_relaxed);
    if (limit > 0 && n > limit) return true;
    if (capHit.load(std::memory_order_relaxed)) return true;
    if (n % 32 != 0) return false;
    if (Clock::now() < deadline) return false;
    capHit = true;
    return true;
  }
};

}  // namespace hb
