#include "suite/csv_results.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "analysis/success_rate.hpp"
#include "experiment/result_writer.hpp"
#include "suite/result_format.hpp"

namespace hb::results {

namespace fs = std::filesystem;

long writeTrials(const std::vector<GroupRows>& all, const fs::path& dir) {
  std::string trials = "id," + trialColumns() + "\n";
  std::string timings = "id,planning_time,simplification_time,wall_time\n";
  long id = 0;
  for (const GroupRows& g : all)
    for (const auto& [eps, rows] : g.byEps)
      for (const TrialRecord* r : rows) {
        trials += std::to_string(id) + "," + trialRow(*r) + "\n";
        timings += std::to_string(id) + "," + timingRow(*r) + "\n";
        ++id;
      }
  writeFileAtomically(dir / "trials.csv", trials);
  writeFileAtomically(dir / "timings.csv", timings);
  return id;
}

void writeSummary(const std::vector<GroupRows>& all, const fs::path& dir) {
  std::string s =
      "env,contender,family,start_set,noise,eps,trials,successes,rate,wilson_lo,wilson_hi";
  for (Outcome o : kAllOutcomes) s += "," + std::string(toString(o));
  s += ",mean_time,mean_path_length,mean_min_clearance,max_speed\n";
  for (const GroupRows& g : all)
    for (const auto& [eps, rows] : g.byEps) {
      const Cell c = cellOf(rows);
      const Interval w = wilsonInterval(c.successes, c.trials);
      s += cellPrefix(*g.group) + "," + num(eps, "%.10g") + "," + std::to_string(c.trials) + "," +
           std::to_string(c.successes) + "," + num(double(c.successes) / c.trials, "%.6f") + "," +
           num(w.lo, "%.6f") + "," + num(w.hi, "%.6f");
      for (int n : c.counts) s += "," + std::to_string(n);
      s += "," + (c.successes ? num(c.time / c.successes) : "") + "," +
           (c.successes ? num(c.path / c.successes) : "") + "," +
           (c.clearanceN ? num(c.clearance / c.clearanceN) : "") + "," + maxSpeedValue(*g.group) +
           "\n";
    }
  writeFileAtomically(dir / "summary.csv", s);
}

namespace {

// The tag of a saddle start: whose saddle it is (`saddle0_u1@cbf-qp` -> cbf-qp); the map's
// single-barrier V saddles carry none and are tagged "V".
std::string startTag(const std::string& start) {
  const std::size_t at = start.rfind('@');
  return at == std::string::npos ? "V" : start.substr(at + 1);
}

bool hasTaggedStarts(const GroupRows& g) {
  for (const auto& [eps, rows] : g.byEps)
    for (const TrialRecord* r : rows)
      if (r->start.find('@') != std::string::npos) return true;
  return false;
}

}  // namespace

void writeTagSummary(const std::vector<GroupRows>& all, const fs::path& dir) {
  std::string s =
      "env,contender,family,start_set,noise,eps,tag,trials,successes,rate,wilson_lo,wilson_hi\n";
  for (const GroupRows& g : all) {
    if (!hasTaggedStarts(g)) continue;
    for (const auto& [eps, rows] : g.byEps) {
      // Tags in order of first appearance (the start set's order: V saddles, then contenders').
      std::vector<std::pair<std::string, std::pair<int, int>>> byTag;
      for (const TrialRecord* r : rows) {
        const std::string tag = startTag(r->start);
        auto it = std::find_if(byTag.begin(), byTag.end(),
                               [&tag](const auto& t) { return t.first == tag; });
        if (it == byTag.end()) it = byTag.insert(byTag.end(), {tag, {0, 0}});
        ++it->second.first;
        it->second.second += r->success ? 1 : 0;
      }
      for (const auto& [tag, counts] : byTag) {
        const auto [trials, successes] = counts;
        const Interval w = wilsonInterval(successes, trials);
        s += cellPrefix(*g.group) + "," + num(eps, "%.10g") + "," + tag + "," +
             std::to_string(trials) + "," + std::to_string(successes) + "," +
             num(double(successes) / trials, "%.6f") + "," + num(w.lo, "%.6f") + "," +
             num(w.hi, "%.6f") + "\n";
      }
    }
  }
  writeFileAtomically(dir / "summary_by_tag.csv", s);
}

namespace {

// eps* as a reader should take it: a bracketed value, a lower bound at the grid's top
// (">= top": every grid eps passed), an upper bound below the grid ("< first": the first grid
// eps failed already), empty when there is nothing to score.
std::string reported(const std::string& status, const ToleranceEstimate& e) {
  if (status == "all_pass") return ">=" + num(e.epsStar, "%.10g");
  if (status == "none_pass") return "<" + num(*e.epsFail, "%.10g");
  if (status == "bisected") return num(e.epsStar, "%.10g");
  return "";
}

std::string countCells(const CellCount& c, bool upper) {
  if (c.trials == 0) return ",,";
  const Interval w = wilsonInterval(c.successes, c.trials);
  return std::to_string(c.successes) + "," + std::to_string(c.trials) + "," +
         num(upper ? w.hi : w.lo, "%.6f");
}

}  // namespace

void writeTolerance(const std::vector<ToleranceRow>& rows, const fs::path& dir) {
  std::string s =
      "env,contender,family,start_set,noise,threshold,eps_star,status,eps_pass,eps_fail,"
      "trials_per_eps,max_speed,reported,starts,nominal_starts,pass_successes,pass_trials,"
      "pass_wilson_lo,fail_successes,fail_trials,fail_wilson_hi,recovers_at,worst_case,"
      "worst_case_model\n";
  for (const ToleranceRow& r : rows) {
    const bool done = r.status != "incomplete" && r.status != "no_nominal";
    s += cellPrefix(*r.group) + "," + num(r.group->noise->threshold, "%.6g") + "," +
         (done ? num(r.est.epsStar, "%.10g") : "") + "," + r.status + "," +
         (done ? num(r.est.epsPass, "%.10g") : "") + "," +
         (done && r.est.epsFail ? num(*r.est.epsFail, "%.10g") : "") + "," +
         std::to_string(r.perEps) + "," + maxSpeedValue(*r.group) + "," +
         reported(r.status, r.est) + "," + std::to_string(r.starts) + "," +
         std::to_string(r.nominalStarts) + "," + countCells(r.atPass, false) + "," +
         countCells(r.atFail, true) + "," +
         (done && r.est.gridRecovery ? num(*r.est.gridRecovery, "%.10g") : "") + "," +
         (r.worstModel.empty() ? "" : reported(toString(r.worst.status), r.worst)) + "," +
         r.worstModel + "\n";
  }
  writeFileAtomically(dir / "tolerance.csv", s);
}

}  // namespace hb::results
