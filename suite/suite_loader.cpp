// Suite files (see suite_spec.hpp for the format), read with the YAML reader that environment
// files use, so a refusal looks the same: `FILE:LINE: FIELD: reason`.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "analysis/tolerance_search.hpp"
#include "contenders/contender_registry.hpp"
#include "core/errors.hpp"
#include "core/limits.hpp"
#include "environments/map_limits.hpp"
#include "environments/vehicle_reader.hpp"
#include "environments/yaml_fields.hpp"
#include "experiment/noise_registry.hpp"
#include "experiment/trial.hpp"
#include "planners/planner_spec.hpp"
#include "plants/plant_registry.hpp"
#include "suite/suite_spec.hpp"

namespace hb {

bool SuiteNoise::random() const {
  return NoiseRegistry::global().get(spec.kind).random();
}

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kTopKeys = {
    "name",       "seed",      "description", "environments", "contenders",   "start_sets",
    "noise",      "eps",       "trials",      "horizon",      "goal_radius",  "max_jumps",
    "chattering", "tolerance", "arcs",        "vehicle",      "inapplicable", "step"};
const std::vector<std::string> kEnvKeys = {"name", "example", "file", "vehicle"};
const std::vector<std::string> kStartKeys = {"name",  "kind",    "names", "points", "radius",
                                             "count", "saddles", "size",  "margin", "environments"};
const std::vector<std::string> kNoiseKeys = {"kind", "tau", "sigma", "threshold"};
const std::vector<std::string> kToleranceKeys = {"threshold", "random_threshold", "resolution",
                                                 "max_steps"};

std::string parameterNames(const ContenderType& t) {
  std::string s;
  for (const ParameterSpec& p : t.parameters()) s += (s.empty() ? "" : ", ") + p.name;
  return s.empty() ? "none" : s;
}

// The grid parameters of every registered contender, for the error on a list elsewhere.
std::string gridNames() {
  std::string s;
  for (const auto& t : ContenderRegistry::global().all())
    for (const ParameterSpec& p : t->parameters())
      if (p.grid && s.find(p.name) == std::string::npos) s += (s.empty() ? "" : ", ") + p.name;
  return s.empty() ? "none" : s;
}

// "_mu1.5_lambda0.4": the listed parameters' values, in the order the file lists them.
std::string gridTag(const std::vector<const ParameterSpec*>& listed, const ParameterValues& v) {
  std::string tag;
  for (const ParameterSpec* p : listed) {
    tag += '_' + p->name;
    if (p->type == ParameterType::kChoice)
      tag += v.choices().at(p->name);
    else
      tag += formatNumber(v.numbers().at(p->name));
  }
  return tag;
}

class SuiteReader : public YamlReader {
 public:
  using YamlReader::YamlReader;
  SuiteSpec suite(const YAML::Node& root) const;

 private:
  std::vector<std::string> names(const Field& f) const;
  // A name that becomes part of file names: YamlReader::name, the rule maps use too.
  std::string plainName(const Field& f) const;
  // An integer in [1, max].
  int countAtMost(const Field& f, int max) const;
  // A number in (0, max].
  double positiveAtMost(const Field& f, double max) const;
  SuiteEnvironment environment(const Field& f) const;
  VehicleSpec vehicle(const Field& f) const;
  std::vector<SuiteContender> contenders(const Field& f, int entry, bool skipDefault) const;
  std::vector<ParameterValues> parameterValues(const Field& f, const ParameterSpec& spec,
                                               std::vector<ParameterValues> in) const;
  bool skipPolicy(const Field& f) const;
  SuiteStartSet startSet(const Field& f) const;
  Vec startPoint(const Field& f) const;
  SuiteNoise noise(const Field& f, double adversaryThreshold, double randomThreshold) const;
  std::vector<double> epsGrid(const Field& f) const;
  void limits(const MapView& view, SuiteSpec& s) const;
  void tolerance(const MapView& view, SuiteSpec& s, double& adversary, double& random) const;
  void toleranceSteps(const MapView& view, SuiteSpec& s) const;
  void nominalNoise(const MapView& view, SuiteSpec& s) const;
  std::vector<double> logGrid(const Field& f, double start, double stop, int perDecade) const;
  void arcs(const Field& f, SuiteSpec& s) const;
  void crossChecks(const MapView& view, const SuiteSpec& s) const;
  void workChecks(const MapView& view, const SuiteSpec& s) const;
  template <class T>
  void uniqueNames(const std::vector<T>& items, const std::vector<Field>& fields) const;
};

std::string SuiteReader::plainName(const Field& f) const {
  return name(f);
}

int SuiteReader::countAtMost(const Field& f, int max) const {
  const int v = count(f);
  if (v > max) fail(f, "must be <= " + std::to_string(max) + " (got " + f.node.Scalar() + ")");
  return v;
}

double SuiteReader::positiveAtMost(const Field& f, double max) const {
  const double v = positive(f);
  if (v > max) fail(f, "must be <= " + limits::text(max) + " (got " + f.node.Scalar() + ")");
  return v;
}

std::vector<std::string> SuiteReader::names(const Field& f) const {
  std::vector<std::string> out;
  for (const Field& item : list(f)) out.push_back(name(item));
  return out;
}

template <class T>
void SuiteReader::uniqueNames(const std::vector<T>& items, const std::vector<Field>& fields) const {
  std::map<std::string, int> first;  // name -> line; a map keeps this O(n log n)
  for (std::size_t i = 0; i < items.size(); ++i) {
    const auto [it, added] = first.emplace(items[i].name, items[i].line);
    if (!added)
      fail(fields[std::min(i, fields.size() - 1)], "duplicate name '" + items[i].name +
                                                       "' (first at line " +
                                                       std::to_string(it->second) + ")");
  }
}

SuiteEnvironment SuiteReader::environment(const Field& f) const {
  const MapView view = map(f);
  checkKeys(view, kEnvKeys, "");
  SuiteEnvironment e;
  e.line = f.line;
  e.name = plainName(required(view, "name"));
  const Field* ex = view.find("example");
  const Field* file = view.find("file");
  if ((ex != nullptr) == (file != nullptr)) fail(f, "needs exactly one of 'example' and 'file'");
  if (ex) {
    e.example = text(*ex);
    if (e.example != "5.1") fail(*ex, "unknown example '" + e.example + "' (known: 5.1)");
  } else {
    const fs::path p = text(*file);
    e.file = (p.is_absolute() ? p : fs::path(this->file()).parent_path() / p).lexically_normal();
    std::error_code ec;
    const fs::file_status st = fs::status(e.file, ec);
    if (!fs::exists(st)) fail(*file, "no such file: " + e.file);
    if (!fs::is_regular_file(st)) fail(*file, "not a regular file: " + e.file);
  }
  if (const Field* v = view.find("vehicle")) e.vehicle = vehicle(*v);
  return e;
}

VehicleSpec SuiteReader::vehicle(const Field& f) const {
  return readVehicle(*this, f, true);
}

// One parameter's value (or, where the parameter allows a grid, list of values) as declared by
// the contender's registry entry.
std::vector<ParameterValues> SuiteReader::parameterValues(const Field& f, const ParameterSpec& spec,
                                                          std::vector<ParameterValues> in) const {
  auto one = [&](const Field& item, ParameterValues& v) {
    switch (spec.type) {
      case ParameterType::kChoice:
        if (auto why = spec.checkChoice(text(item))) fail(item, *why);
        v.setChoice(spec.name, text(item));
        return;
      case ParameterType::kBool:
        v.set(spec.name, boolean(item) ? 1.0 : 0.0);
        return;
      case ParameterType::kInteger:
      case ParameterType::kReal: {
        const double x = number(item);
        if (auto why = spec.check(x)) fail(item, *why);
        v.set(spec.name, x);
        return;
      }
    }
  };
  if (!f.node.IsSequence()) {
    for (ParameterValues& v : in) one(f, v);
    return in;
  }
  if (!spec.grid) fail(f, "takes one value, not a list (only " + gridNames() + " make grids)");
  const std::vector<Field> items = list(f);
  if (items.empty()) fail(f, "must not be an empty list");
  std::vector<ParameterValues> out;
  for (const ParameterValues& base : in)
    for (const Field& item : items) {
      out.push_back(base);
      one(item, out.back());
    }
  return out;
}

bool SuiteReader::skipPolicy(const Field& f) const {
  const std::string v = text(f);
  if (v != "skip" && v != "refuse") fail(f, "unknown policy '" + v + "' (known: skip, refuse)");
  return v == "skip";
}

// One contender entry, or a grid of them where grid parameters are lists.
std::vector<SuiteContender> SuiteReader::contenders(const Field& f, int entry,
                                                    bool skipDefault) const {
  const MapView view = map(f);
  SuiteContender base;
  base.line = f.line;
  base.entry = entry;
  base.skipInapplicable = skipDefault;
  base.name = plainName(required(view, "name"));
  const Field kindField = required(view, "controller");
  base.controller.kind = text(kindField);
  const ContenderType* type = ContenderRegistry::global().find(base.controller.kind);
  if (!type)
    fail(kindField, "unknown contender '" + base.controller.kind +
                        "' (known: " + ContenderRegistry::global().nameList() + ")");
  if (const std::string why = type->irreproducible(); !why.empty()) fail(kindField, why);
  if (const Field* e = view.find("environments")) base.environments = names(*e);
  if (const Field* i = view.find("inapplicable")) base.skipInapplicable = skipPolicy(*i);
  std::vector<ParameterValues> grid{ParameterValues{}};
  std::vector<const ParameterSpec*> listed;  // grid parameters given as lists, in file order
  double combinations = 1;
  std::string lists;
  for (const ParameterSpec& p : type->parameters())
    if (const Field* l = view.find(p.name);
        l && p.grid && l->node.IsSequence() && l->node.size() > 0) {
      combinations *= static_cast<double>(l->node.size());
      lists += (lists.empty() ? "" : " x ") + p.name;
    }
  if (combinations > limits::kMaxContenderGrid)
    fail(f, lists + " make " + formatNumber(combinations) + " contenders, more than the limit " +
                std::to_string(limits::kMaxContenderGrid));
  for (const std::string& k : view.order) {
    if (k == "name" || k == "controller" || k == "environments" || k == "inapplicable") continue;
    const ParameterSpec* spec = nullptr;
    for (const ParameterSpec& p : type->parameters())
      if (p.name == k) spec = &p;
    const Field& field = view.members.at(k);
    if (!spec)
      fail(field, "not a parameter of contender " + type->name() +
                      " (its parameters: " + parameterNames(*type) + ")");
    if (field.node.IsSequence() && spec->grid) listed.push_back(spec);
    grid = parameterValues(field, *spec, std::move(grid));
  }
  for (const ParameterSpec& p : type->parameters())
    if (!p.requiredInSuites.empty() && !view.find(p.name))
      fail(f, p.name + ": " + p.requiredInSuites);
  std::vector<SuiteContender> out;
  for (const ParameterValues& values : grid) {
    SuiteContender k = base;
    k.controller.params = values;
    try {
      type->validate(Parameters(type->parameters(), values));
    } catch (const ParameterError& e) {
      const Field* at = view.find(e.field());
      fail(at ? *at : f, at ? e.reason() : e.field() + ": " + e.reason());
    }
    if (grid.size() > 1) k.name += gridTag(listed, values);
    out.push_back(k);
  }
  return out;
}

// A start point: [x, y], or [x, y, z] for 3-D maps (planSuite checks it against each map).
Vec SuiteReader::startPoint(const Field& f) const {
  if (!f.node.IsSequence() || (f.node.size() != 2 && f.node.size() != 3))
    fail(f, "must be a point [x, y] or [x, y, z] (got " + describe(f.node) + ")");
  const std::vector<Field> xs = list(f);
  Vec v(static_cast<Eigen::Index>(xs.size()));
  for (std::size_t i = 0; i < xs.size(); ++i) v[static_cast<Eigen::Index>(i)] = number(xs[i]);
  return v;
}

SuiteStartSet SuiteReader::startSet(const Field& f) const {
  const MapView view = map(f);
  checkKeys(view, kStartKeys, "");
  SuiteStartSet s;
  s.line = f.line;
  s.name = plainName(required(view, "name"));
  const Field kindField = required(view, "kind");
  const std::string kind = text(kindField);
  if (kind == "named") {
    s.kind = StartSetKind::kNamed;
    if (const Field* n = view.find("names")) s.names = names(*n);
  } else if (kind == "points") {
    s.kind = StartSetKind::kPoints;
    for (const Field& p : list(required(view, "points"))) s.points.push_back(startPoint(p));
    if (s.points.empty()) fail(required(view, "points"), "must not be empty");
  } else if (kind == "saddle") {
    s.kind = StartSetKind::kSaddle;
    if (const Field* r = view.find("radius")) s.radius = positive(*r);
    if (const Field* c = view.find("count")) s.count = countAtMost(*c, limits::kMaxSaddleOffsets);
    if (const Field* n = view.find("saddles")) s.saddles = count(*n);
  } else if (kind == "grid") {
    s.kind = StartSetKind::kGrid;
    const Field sizeField = required(view, "size");
    const std::vector<Field> n = list(sizeField);
    if (n.size() != 2 && n.size() != 3)
      fail(sizeField, "must be [nx, ny] or, for 3-D maps, [nx, ny, nz] (got " +
                          describe(sizeField.node) + ")");
    s.size = {countAtMost(n[0], limits::kMaxGridStarts), countAtMost(n[1], limits::kMaxGridStarts),
              n.size() == 3 ? countAtMost(n[2], limits::kMaxGridStarts) : 0};
    const double points = static_cast<double>(s.size[0]) * s.size[1] *
                          (n.size() == 3 ? s.size[2] : std::max(1, s.size[1]));
    if (points > limits::kMaxGridStarts)
      fail(sizeField, "the grid has " + limits::text(points) + " points (3-D maps count nz), " +
                          "more than the limit " + limits::text(limits::kMaxGridStarts));
    if (const Field* m = view.find("margin")) s.margin = nonNegative(*m);
  } else if (kind == "random") {
    s.kind = StartSetKind::kRandom;
    s.count = countAtMost(required(view, "count"), limits::kMaxRandomStartsPerSet);
  } else {
    fail(kindField, "unknown kind '" + kind + "' (known: named, points, saddle, grid, random)");
  }
  if (const Field* e = view.find("environments")) s.environments = names(*e);
  return s;
}

SuiteNoise SuiteReader::noise(const Field& f, double adversaryThreshold,
                              double randomThreshold) const {
  const MapView view = map(f);
  // Besides the model's keys, NAME_eps for every noise channel of a registered plant (heading,
  // velocity): whether the cell's plant has it is checked when the suite is planned.
  std::vector<std::string> keys = kNoiseKeys;
  for (const std::string& plant : PlantRegistry::global().names())
    for (const NoiseChannel& c : PlantRegistry::global().find(plant)->noiseChannels())
      if (std::find(keys.begin(), keys.end(), c.name + "_eps") == keys.end())
        keys.push_back(c.name + "_eps");
  checkKeys(view, keys, "");
  SuiteNoise n;
  n.line = f.line;
  const Field kindField = required(view, "kind");
  n.spec.kind = text(kindField);
  if (!NoiseRegistry::global().find(n.spec.kind))
    fail(kindField, "unknown noise model '" + n.spec.kind +
                        "' (known: " + NoiseRegistry::global().nameList() + ")");
  if (const Field* t = view.find("tau")) n.spec.tau = positive(*t);
  if (const Field* s = view.find("sigma")) n.spec.sigma = positiveAtMost(*s, kMaxSigma);
  for (std::size_t k = kNoiseKeys.size(); k < keys.size(); ++k)
    if (const Field* c = view.find(keys[k]))
      n.spec.channels.emplace_back(keys[k].substr(0, keys[k].size() - 4), nonNegative(*c));
  n.threshold = n.random() ? randomThreshold : adversaryThreshold;
  if (const Field* t = view.find("threshold")) {
    n.threshold = positive(*t);
    if (n.threshold > 1) fail(*t, "must be in (0, 1] (got " + t->node.Scalar() + ")");
  }
  return n;
}

std::vector<double> SuiteReader::epsGrid(const Field& f) const {
  std::vector<double> eps;
  if (f.node.IsMap()) {
    const MapView view = map(f);
    checkKeys(view, {"start", "stop", "step", "per_decade"}, "");
    const double a = positive(required(view, "start"));
    const double b = positive(required(view, "stop"));
    if (b < a) fail(f, "stop must be >= start");
    if (view.find("per_decade")) {
      if (view.find("step"))
        fail(f, "give step (a linear grid) or per_decade (a log grid), not both");
      return logGrid(f, a, b, countAtMost(*view.find("per_decade"), 1000));
    }
    const double h = positive(required(view, "step"));
    // Counted in floating point: (b - a) / h may be far beyond any int.
    const double points = std::floor((b - a) / h + 1e-9) + 1;
    if (points > limits::kMaxSuiteEps)
      fail(f, limits::text(points) + " grid points, more than the limit " +
                  std::to_string(limits::kMaxSuiteEps));
    const int n = static_cast<int>(points) - 1;
    for (int i = 0; i <= n; ++i) eps.push_back(std::stod(formatNumber(a + i * h)));
  } else {
    const std::vector<Field> items = list(f);
    if (items.size() > static_cast<std::size_t>(limits::kMaxSuiteEps))
      fail(f, std::to_string(items.size()) + " values, more than the limit " +
                  std::to_string(limits::kMaxSuiteEps));
    for (const Field& item : items) eps.push_back(positive(item));
    // Trial keys and result rows print eps with 10 significant digits: two values that print
    // alike would be one cell, and the run would fail after writing its journal.
    for (std::size_t i = 1; i < eps.size(); ++i) {
      if (eps[i] > eps[i - 1] && formatNumber(eps[i]) == formatNumber(eps[i - 1])) {
        fail(items[i], "prints as " + formatNumber(eps[i]) +
                           ", like the eps before it (results name eps by 10 significant digits)");
      }
    }
  }
  if (eps.empty()) fail(f, "needs at least one eps > 0");
  for (std::size_t i = 1; i < eps.size(); ++i)
    if (eps[i] <= eps[i - 1]) fail(f, "must be strictly increasing");
  return eps;
}

// start * 10^(i / perDecade) up to stop, each to 3 significant digits (a printable, readable
// eps: 0.00215, not 0.002154434690), then stop itself when the last point falls short of it:
// the grid's top is the bound an all-passing contender is reported at.
std::vector<double> SuiteReader::logGrid(const Field& f, double start, double stop,
                                         int perDecade) const {
  const double points = std::floor(perDecade * std::log10(stop / start) + 1e-9) + 1;
  if (points > limits::kMaxSuiteEps)
    fail(f, limits::text(points) + " grid points, more than the limit " +
                std::to_string(limits::kMaxSuiteEps));
  std::vector<double> eps;
  for (int i = 0; i < static_cast<int>(points); ++i) {
    const double v = roundToPrintable(start * std::pow(10.0, double(i) / perDecade), 3);
    if (eps.empty() || v > eps.back()) eps.push_back(std::min(v, stop));
  }
  if (eps.back() < stop * (1 - 1e-9)) eps.push_back(stop);
  return eps;
}

void SuiteReader::limits(const MapView& view, SuiteSpec& s) const {
  SimulationOptions& o = s.simulation;
  o.recordArc = false;
  if (const Field* h = view.find("horizon")) o.horizon = positive(*h);
  // The RK4 step: a suite run at half of it (and half of each tau) tells whether its eps* is
  // the contender's or the integrator's.
  if (const Field* h = view.find("step")) o.integrator.step = positive(*h);
  if (const Field* m = view.find("max_jumps")) o.maxJumps = countAtMost(*m, limits::kMaxJumps);
  if (const Field* c = view.find("chattering")) {
    const MapView cv = map(*c);
    checkKeys(cv, {"jumps", "window"}, "");
    if (const Field* j = cv.find("jumps"))
      o.chattering.jumps = countAtMost(*j, limits::kMaxChatterJumps);
    if (const Field* w = cv.find("window")) o.chattering.window = positive(*w);
  }
  if (const Field* t = view.find("trials")) s.trials = countAtMost(*t, limits::kMaxSuiteRepeats);
}

void SuiteReader::tolerance(const MapView& view, SuiteSpec& s, double& adversary,
                            double& random) const {
  const Field* t = view.find("tolerance");
  if (!t) return;
  const MapView tv = map(*t);
  checkKeys(tv, kToleranceKeys, "");
  auto rate = [&](const char* key, double& out) {
    if (const Field* f = tv.find(key)) {
      out = positive(*f);
      if (out > 1) fail(*f, "must be in (0, 1]");
    }
  };
  rate("threshold", adversary);
  rate("random_threshold", random);
  if (const Field* r = tv.find("resolution")) s.toleranceResolution = positive(*r);
  if (const Field* m = tv.find("max_steps")) {
    s.toleranceMaxSteps = integer(*m);
    if (s.toleranceMaxSteps < 0 || s.toleranceMaxSteps > limits::kMaxBisectionSteps)
      fail(*m, "must be in [0, " + std::to_string(limits::kMaxBisectionSteps) + "] (got " +
                   m->node.Scalar() + ")");
  }
}

// The declared resolution is the delivered one: max_steps (by default exactly what is needed)
// must refine every bracket the grid can leave to the resolution.
void SuiteReader::toleranceSteps(const MapView& view, SuiteSpec& s) const {
  const int needed = bisectionStepsNeeded(s.eps, s.toleranceResolution);
  const Field* t = view.find("tolerance");
  const std::optional<MapView> tv = t ? std::optional<MapView>(map(*t)) : std::nullopt;
  const Field* given = tv ? tv->find("max_steps") : nullptr;
  const Field* resolution = tv ? tv->find("resolution") : nullptr;
  if (!given) {
    if (needed > limits::kMaxBisectionSteps)
      fail(resolution ? *resolution : required(view, "eps"),
           "refining the eps grid to resolution " + formatNumber(s.toleranceResolution) +
               " takes " + std::to_string(needed) + " bisection steps, more than the limit " +
               std::to_string(limits::kMaxBisectionSteps));
    s.toleranceMaxSteps = needed;
    return;
  }
  if (s.toleranceMaxSteps < needed)
    fail(*given, std::to_string(s.toleranceMaxSteps) + " steps cannot refine the eps grid to " +
                     "the declared resolution " + formatNumber(s.toleranceResolution) +
                     " (its widest gap needs " + std::to_string(needed) +
                     "): raise max_steps, coarsen the resolution, or omit max_steps");
}

// A tolerance is scored against what the contender achieves without noise: a suite that does
// not list {kind: zero} gets it, last (the listed models keep their index noise[i] in
// messages), so every cell has its nominal trials.
void SuiteReader::nominalNoise(const MapView& view, SuiteSpec& s) const {
  const bool zero = std::any_of(s.noise.begin(), s.noise.end(),
                                [](const SuiteNoise& n) { return n.spec.kind == "zero"; });
  if (zero) return;
  SuiteNoise n;
  n.spec.kind = "zero";
  n.line = required(view, "noise").line;
  s.noise.push_back(n);
}

void SuiteReader::arcs(const Field& f, SuiteSpec& s) const {
  const MapView view = map(f);
  checkKeys(view, {"start_sets", "noise", "eps", "every"}, "");
  if (const Field* x = view.find("start_sets")) s.arcs.startSets = names(*x);
  if (const Field* x = view.find("noise")) s.arcs.noise = names(*x);
  if (const Field* x = view.find("every")) s.arcs.every = count(*x);
  if (const Field* x = view.find("eps")) {
    if (x->node.IsSequence()) {
      for (const Field& e : list(*x)) {
        const double v = positive(e);
        if (std::find(s.eps.begin(), s.eps.end(), v) == s.eps.end())
          fail(e, "is not in the eps grid");
        s.arcs.eps.push_back(v);
      }
      return;
    }
    const std::string v = text(*x);
    if (v != "max" && v != "all")
      fail(*x, "must be 'max', 'all' or a list of eps (got '" + v + "')");
    s.arcs.allEps = v == "all";
  }
}

// References between sections: names that must exist, the goal radius against the eps grid.
void SuiteReader::crossChecks(const MapView& view, const SuiteSpec& s) const {
  auto known = [&](const std::vector<std::string>& refs, const Field& where) {
    for (const std::string& r : refs)
      if (std::none_of(s.environments.begin(), s.environments.end(),
                       [&](const SuiteEnvironment& e) { return e.name == r; }))
        fail(where, "unknown environment '" + r + "'");
  };
  const std::vector<Field> cf = list(required(view, "contenders"));
  for (const Field& c : cf) {
    const MapView v = map(c);  // the view owns the fields that find() points into
    if (const Field* e = v.find("environments")) known(names(*e), *e);
  }
  const std::vector<Field> sf = list(required(view, "start_sets"));
  for (const Field& f : sf) {
    const MapView v = map(f);
    if (const Field* e = v.find("environments")) known(names(*e), *e);
  }
  if (const Field* a = view.find("arcs"))
    for (const std::string& n : s.arcs.startSets)
      if (std::none_of(s.startSets.begin(), s.startSets.end(),
                       [&](const SuiteStartSet& x) { return x.name == n; }))
        fail(*a, "unknown start set '" + n + "'");
  const Field goal = required(view, "goal_radius");
  if (s.goalRadius <= s.eps.back())
    fail(goal, "must exceed the largest eps swept (" + formatNumber(s.eps.back()) +
                   "): noise of size eps moves a gradient law's equilibrium by up to eps, so a "
                   "smaller goal ball would measure the goal radius, not the controller");
}

// The work of one trial (see core/limits.hpp): steps, noise switches, replans, arc samples.
void SuiteReader::workChecks(const MapView& view, const SuiteSpec& s) const {
  const SimulationOptions& o = s.simulation;
  const Field* horizon = view.find("horizon");
  const Field* step = view.find("step");
  const Field at = horizon ? *horizon
                   : step  ? *step
                           : Field{view.self.node, "horizon", view.self.line};
  auto over = [](double v, double limit) {
    return limits::text(v) + ", more than the limit " + limits::text(limit);
  };
  if (stepBound(o) > limits::kMaxStepsPerTrial)
    fail(at, "horizon / step (" + formatNumber(o.integrator.step) + " s) = " +
                 over(stepBound(o), limits::kMaxStepsPerTrial) + " integration steps per trial");
  if (chatterEventBound(o) > limits::kMaxChatterEvents) {
    const Field* c = view.find("chattering");
    fail(c ? *c : at, "(horizon / window + 1) x jumps = " +
                          over(chatterEventBound(o), limits::kMaxChatterEvents) +
                          " jumps and restarts the chattering limit allows per trial");
  }
  const std::vector<Field> noise = list(required(view, "noise"));
  for (std::size_t i = 0; i < s.noise.size(); ++i) {
    NoiseSpec n = s.noise[i].spec;
    n.eps = s.eps.front();  // the smallest eps sizes the separatrix adversary's work
    if (noiseSwitchBound(o, n) <= limits::kMaxNoiseSwitches) continue;
    if (!holdsNoise(n))
      fail(noise[i], "horizon / eps (smallest, " + formatNumber(n.eps) +
                         ") = " + over(noiseSwitchBound(o, n), limits::kMaxNoiseSwitches) +
                         " estimated adversary switches per trial");
    const MapView nv = map(noise[i]);
    const Field* tau = nv.find("tau");
    fail(tau ? *tau : noise[i],
         "horizon / tau = " + over(o.horizon / n.tau, limits::kMaxNoiseSwitches) +
             " noise switches per trial");
  }
  const std::vector<Field> contenders = list(required(view, "contenders"));
  for (const Field& c : contenders) {
    const MapView cv = map(c);
    const Field* period = cv.find("replan_period");
    if (!period) continue;
    const double t = number(*period);
    if (t > 0 && o.horizon / t > limits::kMaxReplans)
      fail(*period, "horizon / replan_period = " + over(o.horizon / t, limits::kMaxReplans) +
                        " plans per trial");
  }
  if (const Field* a = view.find("arcs"); a && !s.arcs.startSets.empty()) {
    SimulationOptions recorded = o;
    recorded.recordEvery = s.arcs.every;
    // The smallest eps whose arc is kept sizes the separatrix adversary's arc.
    const double arcEps =
        s.arcs.allEps
            ? s.eps.front()
            : (s.arcs.eps.empty() ? s.eps.back()
                                  : *std::min_element(s.arcs.eps.begin(), s.arcs.eps.end()));
    for (const SuiteNoise& k : s.noise) {
      if (!s.arcs.noise.empty() &&
          std::count(s.arcs.noise.begin(), s.arcs.noise.end(), k.spec.kind) == 0)
        continue;
      NoiseSpec n = k.spec;
      n.eps = arcEps;
      if (arcSampleBound(recorded, n) > limits::kMaxArcSamples)
        fail(*a, "an arc (noise " + n.kind + ") may hold " +
                     over(arcSampleBound(recorded, n), limits::kMaxArcSamples) +
                     " samples (horizon / step / every + 2 jumps + 2 noise switches); raise every");
    }
  }
}

SuiteSpec SuiteReader::suite(const YAML::Node& root) const {
  const Field rootField{root, "", 1};
  if (!root.IsMap()) fail(Field{root, "(root)", 1}, "must be a map (got " + describe(root) + ")");
  const MapView view = map(rootField);
  checkKeys(view, kTopKeys, "");
  SuiteSpec s;
  s.name = plainName(required(view, "name"));
  const Field seedField = required(view, "seed");
  // Read exactly: through a double, 2^53 + 1 became 2^53 without a word.
  s.seed = unsignedInteger(seedField, std::uint64_t{1} << 53);
  if (const Field* d = view.find("description")) s.description = text(*d);

  std::vector<Field> items = list(required(view, "environments"));
  for (const Field& f : items) s.environments.push_back(environment(f));
  uniqueNames(s.environments, items);
  const bool skip = view.find("inapplicable") && skipPolicy(*view.find("inapplicable"));
  items = list(required(view, "contenders"));
  std::vector<Field> expanded;
  for (std::size_t i = 0; i < items.size(); ++i)
    for (SuiteContender& c : contenders(items[i], static_cast<int>(i), skip)) {
      const Field& f = items[i];
      s.contenders.push_back(std::move(c));
      expanded.push_back(f);
    }
  if (s.contenders.size() > static_cast<std::size_t>(limits::kMaxContenders))
    fail(required(view, "contenders"), std::to_string(s.contenders.size()) +
                                           " contenders, more than the limit " +
                                           std::to_string(limits::kMaxContenders));
  uniqueNames(s.contenders, expanded);
  items = list(required(view, "start_sets"));
  for (const Field& f : items) s.startSets.push_back(startSet(f));
  uniqueNames(s.startSets, items);

  double adversary = 1.0, random = 0.9;
  tolerance(view, s, adversary, random);
  items = list(required(view, "noise"));
  for (const Field& f : items) s.noise.push_back(noise(f, adversary, random));
  for (std::size_t i = 0; i < s.noise.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (s.noise[i].spec.kind == s.noise[k].spec.kind)
        fail(items[i], "noise model '" + s.noise[i].spec.kind + "' listed twice");
  for (const auto& [what, list] : {std::pair{"environments", s.environments.size()},
                                   {"contenders", s.contenders.size()},
                                   {"start_sets", s.startSets.size()},
                                   {"noise", s.noise.size()}})
    if (list == 0) fail(required(view, what), "needs at least one entry");

  s.eps = epsGrid(required(view, "eps"));
  toleranceSteps(view, s);
  s.goalRadius = positive(required(view, "goal_radius"));
  if (const Field* v = view.find("vehicle")) s.vehicle = vehicle(*v);
  limits(view, s);
  if (const Field* a = view.find("arcs")) arcs(*a, s);
  crossChecks(view, s);
  workChecks(view, s);
  nominalNoise(view, s);  // last: the checks above name the listed models by their index
  return s;
}

}  // namespace

SuiteSpec parseSuite(const std::string& text, const std::string& file) {
  const YAML::Node root = parseYaml(text, file);
  try {
    SuiteSpec s = SuiteReader(file).suite(root);
    s.file = file;
    s.text = text;
    return s;
  } catch (const YAML::Exception& e) {
    throw FileError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "(yaml)", e.msg);
  }
}

SuiteSpec loadSuite(const std::string& path) {
  return parseSuite(readTextFile(path), path);
}

}  // namespace hb
