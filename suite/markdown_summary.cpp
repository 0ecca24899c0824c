#include "suite/markdown_summary.hpp"

#include <string>

#include "analysis/success_rate.hpp"
#include "experiment/result_writer.hpp"
#include "plants/plant_registry.hpp"
#include "suite/result_format.hpp"

namespace hb::results {

namespace fs = std::filesystem;

namespace {

std::string toleranceText(const ToleranceRow& r) {
  if (r.status == "incomplete") return "incomplete";
  if (r.status == "no_nominal") return "no start reached without noise";
  if (r.est.status == ToleranceStatus::kAllPass) return ">= " + num(r.est.epsStar, "%.4g");
  if (r.est.status == ToleranceStatus::kNonePass) return "< " + num(*r.est.epsFail, "%.4g");
  std::string t = num(r.est.epsStar, "%.4g") + " (fails at " + num(*r.est.epsFail, "%.4g") + ")";
  if (r.est.gridRecovery) t += ", passes again at " + num(*r.est.gridRecovery, "%.4g");
  return t;
}

std::string worstText(const ToleranceRow& r) {
  if (r.worstModel.empty()) return "";
  ToleranceRow w = r;
  w.est = r.worst;
  w.status = toString(r.worst.status);
  w.est.gridRecovery.reset();
  std::string t = toleranceText(w);
  if (const auto cut = t.find(" (fails"); cut != std::string::npos) t.resize(cut);
  return t + " (" + r.worstModel + ")";
}

std::string vehicleText(const SuitePlan& plan) {
  std::string md = "Vehicle (the same for every contender of an environment: x' = sat(u)): ";
  bool first = true;
  for (const auto& [env, v] : vehicles(plan)) {
    md += (first ? "" : "; ") + env + " " + describe(v);
    first = false;
  }
  return md + ".\n\n";
}

}  // namespace

void writeMarkdown(const SuitePlan& plan, const std::vector<GroupRows>& all,
                   const std::vector<ToleranceRow>& tol, const fs::path& dir) {
  const SuiteSpec& spec = *plan.spec;
  std::string md = "# Suite `" + spec.name + "`: summary\n\n";
  if (!spec.description.empty()) md += spec.description + "\n\n";
  md += "Seed " + std::to_string(spec.seed) + "; goal radius " + num(spec.goalRadius) +
        " m; horizon " + num(spec.simulation.horizon) +
        " s. A trial succeeds when it enters the "
        "goal ball. Noise tolerance eps* = the largest grid eps at which, with every smaller one, "
        "the success rate over the starts the contender reaches without noise (nominal) stays at "
        "or above the threshold, bisected between grid points to the declared resolution " +
        num(spec.toleranceResolution, "%.4g") +
        ". `>=` marks the grid's top (a bound), `<` a failure at the first grid eps. eps* is an "
        "upper bound on the contender's true tolerance found by the suite's adversaries, not a "
        "proof of robustness. The worst case is the least eps* over the deterministic models.\n\n";
  md += vehicleText(plan);
  md +=
      "## Noise tolerance eps*\n\n| env | contender | start set | noise | threshold | nominal "
      "| eps* | worst case | trials per eps |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const ToleranceRow& r : tol)
    md += "| " + r.group->env->spec->name + " | " + r.group->contender->name + " | " +
          r.group->startSet->name + " | " + r.group->noise->spec.kind + " | " +
          num(r.group->noise->threshold, "%.3g") + " | " + std::to_string(r.nominalStarts) + "/" +
          std::to_string(r.starts) + (r.nominalStarts < r.starts ? " (fails without noise)" : "") +
          " | " + toleranceText(r) + " | " + worstText(r) + " | " + std::to_string(r.perEps) +
          " |\n";
  md +=
      "\n## Success per cell (95 % Wilson interval)\n\n| env | contender | start set | noise | "
      "eps | successes / trials | interval | failures |\n|---|---|---|---|---|---|---|---|\n";
  for (const GroupRows& g : all)
    for (const auto& [eps, rows] : g.byEps) {
      const Cell c = cellOf(rows);
      const Interval w = wilsonInterval(c.successes, c.trials);
      std::string fails;
      for (std::size_t k = 1; k < c.counts.size(); ++k)
        if (c.counts[k])
          fails += (fails.empty() ? "" : ", ") + std::string(toString(kAllOutcomes[k])) + " " +
                   std::to_string(c.counts[k]);
      md += "| " + g.group->env->spec->name + " | " + g.group->contender->name + " | " +
            g.group->startSet->name + " | " + g.group->noise->spec.kind + " | " + num(eps, "%.4g") +
            " | " + std::to_string(c.successes) + " / " + std::to_string(c.trials) + " | [" +
            num(w.lo, "%.3f") + ", " + num(w.hi, "%.3f") + "] | " + fails + " |\n";
    }
  if (!plan.skipped.empty()) {
    md +=
        "\n## Skipped combinations\n\n| env | contender | start set | noise | reason |\n"
        "|---|---|---|---|---|\n";
    for (const SkippedCombination& s : plan.skipped)
      md += "| " + s.env + " | " + s.contender + " | " + s.startSet + " | " + s.noise + " | " +
            s.reason + " |\n";
  }
  writeFileAtomically(dir / "summary.md", md);
}

}  // namespace hb::results
