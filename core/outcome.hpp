// Outcome: the closed set of causes that end a trial, printed by name in every result file.
#pragma once

#include <optional>
#include <string_view>

namespace hb {

enum class Outcome {
  kReached,        // x entered the goal set
  kCollision,      // x entered an obstacle (environments with obstacles)
  kLeftWorkspace,  // x left the workspace bounds
  kTimeout,        // the time horizon elapsed first
  kNoSolution,     // y in neither C nor D: the existence failure of Section III
  kChattering,     // more than K jumps (or vector-field restarts) within a window W
  kJumpLimit,      // more jumps than the configured limit
  kNonFinite,      // the state or the vector field became NaN or infinite
  kNoPlan,         // a planner found no path (planner contenders)
};

inline constexpr Outcome kAllOutcomes[] = {
    Outcome::kReached,   Outcome::kCollision,  Outcome::kLeftWorkspace,
    Outcome::kTimeout,   Outcome::kNoSolution, Outcome::kChattering,
    Outcome::kJumpLimit, Outcome::kNonFinite,  Outcome::kNoPlan};

constexpr std::string_view toString(Outcome o) {
  switch (o) {
    case Outcome::kReached:
      return "reached";
    case Outcome::kCollision:
      return "collision";
    case Outcome::kLeftWorkspace:
      return "left_workspace";
    case Outcome::kTimeout:
      return "timeout";
    case Outcome::kNoSolution:
      return "no_solution";
    case Outcome::kChattering:
      return "chattering";
    case Outcome::kJumpLimit:
      return "jump_limit";
    case Outcome::kNonFinite:
      return "non_finite";
    case Outcome::kNoPlan:
      return "no_plan";
  }
  return "unknown";
}

inline std::optional<Outcome> outcomeFromString(std::string_view s) {
  for (Outcome o : kAllOutcomes)
    if (toString(o) == s) return o;
  return std::nullopt;
}

}  // namespace hb
