// Result files: arc.csv (one row per sample of the hybrid arc) and summary.json (the trial's
// record), written atomically: each file goes to a temporary name in the same directory and is
// renamed into place, so a reader never sees half a file.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "experiment/trial.hpp"
#include "experiment/vec_json.hpp"  // vecJson, with the writers

namespace hb {

void writeFileAtomically(const std::filesystem::path& path, const std::string& content);

// Columns t, j, the state's components by name (Plant::componentName: x1, x2, then e.g. theta
// or v1, v2), q, the measurement's (y1, y2, then y_theta, ...), the noise's (e1, e2, then
// e_theta, ...); q 1-based. On the single integrator: t, j, x1, x2, q, y1, y2, e1, e2.
std::string arcCsv(const HybridArc& arc, const Plant& plant);

// outcome, time, jumps, final_state, final_mode, seed and the trial's inputs; for planner
// contenders also path_length (travelled by x) and "plan" (planJson).
nlohmann::json summaryJson(const std::string& name, const std::string& controller,
                           const TrialSpec& spec, const TrialResult& result);

// The plan record: status, failure, planning_time, simplification_time, path_length,
// min_clearance, num_states (first plan), replans, failed_replans, homotopy_switches,
// time_cap_hit, seed, and "plans" (one object per plan, with its tracked path). Times are wall
// clock.
nlohmann::json planJson(const PlanRecord& plan);

}  // namespace hb
