#include "suite/result_aggregation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>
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
                                   const RecordMap& records, const std::vector<char>* only) {
  CellCount c;
  for (const TrialTask& t : groupTasks(spec, g, eps)) {
    if (only && !(*only)[static_cast<std::size_t>(t.start)]) continue;
    auto it = records.find(t.key);
    if (it == records.end()) return std::nullopt;
    ++c.trials;
    c.successes += it->second.success ? 1 : 0;
  }
  return c;
}

std::optional<std::vector<char>> nominalStarts(const SuiteSpec& spec, const TrialGroup& g,
                                               const RecordMap& records) {
  if (!g.nominal) return std::nullopt;
  // By name: the twin holds the same start set, but a start one group could not take would
  // shift the indices.
  std::map<std::string, bool> reached;
  for (const TrialTask& t : groupTasks(spec, *g.nominal, 0.0)) {
    auto it = records.find(t.key);
    if (it == records.end()) return std::nullopt;
    const std::string& name = g.nominal->starts[static_cast<std::size_t>(t.start)].name;
    const auto [at, added] = reached.try_emplace(name, it->second.success);
    if (!added) at->second = at->second && it->second.success;
  }
  std::vector<char> ok;
  for (const NamedPoint& s : g.starts) {
    const auto it = reached.find(s.name);
    ok.push_back(it != reached.end() && it->second ? 1 : 0);
  }
  return ok;
}

std::optional<double> GroupTolerance::nextProbe() const {
  if (!nominal || nominalCount == 0) return std::nullopt;
  return search.nextProbe();
}

bool GroupTolerance::done() const {
  return nominal && (nominalCount == 0 || search.done());
}

namespace {

// The replay of replayTolerance, telling `visit` every probe it reaches (the first one whose
// trials are not all recorded included): what recordableKeys needs to know of the bisection.
template <class Visit>
GroupTolerance replay(const SuiteSpec& spec, const TrialGroup& g, const RecordMap& records,
                      Visit&& visit) {
  GroupTolerance t{ToleranceSearch(spec.eps, spec.toleranceResolution, spec.toleranceMaxSteps),
                   nominalStarts(spec, g, records), 0};
  // No zero-noise twin applies: there is no nominal start to score against.
  if (!g.nominal) t.nominal.emplace(g.starts.size(), 0);
  if (t.nominal)
    t.nominalCount = static_cast<int>(std::count(t.nominal->begin(), t.nominal->end(), 1));
  while (const auto probe = t.nextProbe()) {
    visit(*probe);
    const auto c = cellCount(spec, g, *probe, records, &*t.nominal);
    if (!c) break;
    t.search.record(*probe, meetsThreshold(c->successes, c->trials, g.noise->threshold));
  }
  return t;
}

}  // namespace

GroupTolerance replayTolerance(const SuiteSpec& spec, const TrialGroup& g,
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

namespace {

// Where a row's eps* ranks among the cell's worst-case models: a search that failed its first
// grid eps is below all the others (eps* < that eps), then by eps*.
bool lessTolerant(const ToleranceRow& a, const ToleranceRow& b) {
  const bool an = a.est.status == ToleranceStatus::kNonePass;
  const bool bn = b.est.status == ToleranceStatus::kNonePass;
  if (an != bn) return an;
  return a.est.epsStar < b.est.epsStar;
}

// Fills worst/worstModel of the rows of each (env, contender, start set).
void markWorstCase(std::vector<ToleranceRow>& rows) {
  std::map<std::tuple<const void*, const void*, const void*>, std::vector<ToleranceRow*>> cells;
  for (ToleranceRow& r : rows)
    cells[{r.group->env, r.group->contender, r.group->startSet}].push_back(&r);
  for (auto& [cell, members] : cells) {
    const ToleranceRow* worst = nullptr;
    bool complete = true;
    for (const ToleranceRow* r : members) {
      if (r->group->noise->random()) continue;
      if (r->status == "incomplete" || r->status == "no_nominal")
        complete = false;
      else if (!worst || lessTolerant(*r, *worst))
        worst = r;
    }
    if (!complete || !worst) continue;
    const ToleranceEstimate est = worst->est;
    const std::string model = worst->group->noise->spec.kind;
    for (ToleranceRow* r : members) r->worst = est, r->worstModel = model;
  }
}

}  // namespace

std::vector<ToleranceRow> tolerances(const SuiteSpec& spec, const std::vector<GroupRows>& all,
                                     const RecordMap& records) {
  std::vector<ToleranceRow> out;
  for (const GroupRows& g : all) {
    if (g.group->zeroNoise()) continue;
    const GroupTolerance t = replayTolerance(spec, *g.group, records);
    ToleranceRow row;
    row.group = g.group;
    row.perEps = static_cast<int>(g.group->starts.size()) * g.group->repeats;
    row.starts = static_cast<int>(g.group->starts.size());
    row.nominalStarts = t.nominalCount;
    if (t.noNominal()) {
      row.status = "no_nominal";
    } else if (t.done()) {
      row.est = t.search.result();
      row.status = toString(row.est.status);
      const std::vector<char>* only = &*t.nominal;
      if (row.est.epsPass > 0)
        row.atPass =
            cellCount(spec, *g.group, row.est.epsPass, records, only).value_or(CellCount{});
      if (row.est.epsFail)
        row.atFail =
            cellCount(spec, *g.group, *row.est.epsFail, records, only).value_or(CellCount{});
    }
    out.push_back(row);
  }
  markWorstCase(out);
  return out;
}

std::map<std::string, VehicleSpec> vehicles(const SuitePlan& plan) {
  std::map<std::string, VehicleSpec> v;
  for (const TrialGroup& g : plan.groups) v[g.env->spec->name] = g.problem->vehicle;
  return v;
}

}  // namespace results
}  // namespace hb
