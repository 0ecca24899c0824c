#include "suite/result_aggregation.hpp"

#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "analysis/success_rate.hpp"

namespace hb {
namespace {

std::string groupIdentity(const std::string& env, const std::string& contender,
                          const std::string& startSet, const std::string& noise) {
  return env + "|" + contender + "|" + startSet + "|" + noise;
}

std::string identity(const TrialGroup& g) {
  return groupIdentity(g.env->spec->name, g.contender->name, g.startSet->name, g.noise->spec.kind);
}

}  // namespace

std::optional<CellCount> cellCount(const SuiteSpec& spec, const TrialGroup& g, double eps,
                                   const RecordMap& records) {
  CellCount c;
  for (const TrialTask& t : groupTasks(spec, g, eps)) {
    auto it = records.find(t.key);
    if (it == records.end()) return std::nullopt;
    ++c.trials;
    c.successes += it->second.success ? 1 : 0;
  }
  return c;
}

namespace {

// The replay of replayTolerance, telling `visit` every probe it reaches (the first one whose
// trials are not all recorded included): what recordableKeys needs to know of the bisection.
template <class Visit>
ToleranceSearch replay(const SuiteSpec& spec, const TrialGroup& g, const RecordMap& records,
                       Visit&& visit) {
  ToleranceSearch search(spec.eps, spec.toleranceResolution, spec.toleranceMaxSteps);
  while (const auto probe = search.nextProbe()) {
    visit(*probe);
    const auto c = cellCount(spec, g, *probe, records);
    if (!c) break;
    search.record(*probe, meetsThreshold(c->successes, c->trials, g.noise->threshold));
  }
  return search;
}

}  // namespace

ToleranceSearch replayTolerance(const SuiteSpec& spec, const TrialGroup& g,
                                const RecordMap& records) {
  return replay(spec, g, records, [](double) {});
}

std::set<std::string> recordableKeys(const SuiteSpec& spec, const TrialGroup& g,
                                     const RecordMap& records) {
  std::set<std::string> keys;
  const auto add = [&](double eps) {
    for (const TrialTask& t : groupTasks(spec, g, eps)) keys.insert(t.key);
  };
  // The runner runs the whole grid before any probe, so every grid eps may be recorded even
  // where the replay stops at an incomplete one.
  for (double eps : g.zeroNoise() ? std::vector<double>{0.0} : spec.eps) add(eps);
  if (!g.zeroNoise()) replay(spec, g, records, add);
  return keys;
}

namespace results {

std::vector<GroupRows> collect(const SuiteSpec& spec, const std::vector<const TrialGroup*>& groups,
                               const RecordMap& records) {
  std::map<std::string, std::set<double>> epsOf;
  for (const auto& [key, r] : records)
    epsOf[groupIdentity(r.env, r.contender, r.startSet, r.noise)].insert(r.eps);
  std::vector<GroupRows> out;
  for (const TrialGroup* g : groups) {
    GroupRows rows{g, {}};
    for (double eps : epsOf[identity(*g)])
      for (const TrialTask& t : groupTasks(spec, *g, eps))
        if (auto it = records.find(t.key); it != records.end())
          rows.byEps[eps].push_back(&it->second);
    out.push_back(std::move(rows));
  }
  return out;
}

Cell cellOf(const std::vector<const TrialRecord*>& rows) {
  Cell c;
  for (const TrialRecord* r : rows) {
    ++c.trials;
    if (r->success) {
      ++c.successes;
      c.time += r->time;
      c.path += r->pathLength;
    }
    if (auto o = outcomeFromString(r->outcome)) ++c.counts[static_cast<std::size_t>(*o)];
    if (std::isfinite(r->minClearance)) c.clearance += r->minClearance, ++c.clearanceN;
  }
  return c;
}

std::vector<ToleranceRow> tolerances(const SuiteSpec& spec, const std::vector<GroupRows>& all,
                                     const RecordMap& records) {
  std::vector<ToleranceRow> out;
  for (const GroupRows& g : all) {
    if (g.group->zeroNoise()) continue;
    const ToleranceSearch search = replayTolerance(spec, *g.group, records);
    ToleranceRow row{g.group, "incomplete", {}, 0};
    row.perEps = static_cast<int>(g.group->starts.size()) * g.group->repeats;
    if (search.done()) {
      row.est = search.result();
      row.status = toString(row.est.status);
    }
    out.push_back(row);
  }
  return out;
}

std::map<std::string, VehicleSpec> vehicles(const SuitePlan& plan) {
  std::map<std::string, VehicleSpec> v;
  for (const TrialGroup& g : plan.groups) v[g.env->spec->name] = g.problem->vehicle;
  return v;
}

}  // namespace results
}  // namespace hb
