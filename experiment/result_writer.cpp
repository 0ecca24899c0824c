// Result files (see result_writer.hpp).
#include "experiment/result_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace hb {

namespace {

// write(2) all of `content` to fd, retrying short writes and EINTR; false on an error (errno).
bool writeAll(int fd, const std::string& content) {
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// fsync of a directory, so a rename in it survives a power loss, not only a kill.
void syncDirectory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // best effort: some file systems do not open directories
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

// The temporary file is written, fsync'ed, renamed over `path` and the directory fsync'ed: a
// reader sees the old file or the new one, after a kill or a power loss alike. On any failure the
// temporary is removed and the error names `path`.
void writeFileAtomically(const std::filesystem::path& path, const std::string& content) {
  std::string tmpName = ".";
  tmpName += path.filename().string();
  tmpName += ".tmp.";
  tmpName += std::to_string(::getpid());
  const std::filesystem::path tmp = path.parent_path() / tmpName;
  const auto fail = [&](const std::string& what, int err) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error(path.string() + ": " + what + ": " + std::strerror(err));
  };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail("cannot write", EISDIR);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(path.string() + ": cannot write: " + std::strerror(errno));
  if (!writeAll(fd, content) || ::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail("cannot write", err);
  }
  if (::close(fd) != 0) fail("cannot write", errno);
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot replace", errno);
  syncDirectory(path.parent_path());
}

namespace {
void appendNumber(std::string& s, double v) {
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%.12g", v);
  s.append(buf, static_cast<std::size_t>(n));
}
}  // namespace

std::string arcCsv(const HybridArc& arc, const Plant& plant) {
  const int n = plant.stateDim(), np = plant.positionDim();
  std::string s = "t,j";
  for (int i = 0; i < n; ++i) s += "," + plant.componentName(i);
  s += ",q";
  for (const char* v : {"y", "e"})
    for (int i = 0; i < n; ++i)
      s += "," + (i < np ? v + std::to_string(i + 1) : v + ("_" + plant.componentName(i)));
  s += '\n';
  s.reserve(arc.samples().size() * (16 * (3 * n + 2)));
  for (const ArcSample& a : arc.samples()) {
    appendNumber(s, a.t);
    s += ',';
    s += std::to_string(a.j);
    for (int i = 0; i < n; ++i) s += ',', appendNumber(s, a.x[i]);
    s += ',';
    s += std::to_string(a.q + 1);
    for (int i = 0; i < n; ++i) s += ',', appendNumber(s, a.y[i]);
    for (int i = 0; i < n; ++i) s += ',', appendNumber(s, a.e[i]);
    s += '\n';
  }
  return s;
}

nlohmann::json summaryJson(const std::string& name, const std::string& controller,
                           const TrialSpec& spec, const TrialResult& r) {
  const SimulationResult& s = r.sim;
  nlohmann::json j;
  j["name"] = name;
  j["controller"] = controller;
  j["noise"] = spec.noise.kind;
  j["eps"] = spec.noise.eps;
  j["tau"] = spec.noise.tau;
  j["seed"] = spec.seed;
  j["start"] = vecJson(spec.start);
  j["initial_mode"] = r.initialMode + 1;
  j["goal_radius"] = r.goalRadius;
  j["horizon"] = spec.simulation.horizon;
  j["outcome"] = std::string(toString(s.outcome));
  j["time"] = s.t;
  j["jumps"] = s.j;
  j["final_state"] = vecJson(s.x);
  j["final_measurement"] = vecJson(s.y);
  j["final_mode"] = s.q + 1;
  j["min_goal_distance"] = s.minTerminalValue.empty() ? 0.0 : s.minTerminalValue[0] + r.goalRadius;
  if (s.minTerminalValue.size() > 1) j["min_clearance"] = s.minTerminalValue[1];
  j["jump_times"] = s.arc.jumpTimes();
  j["flow_lengths"] = s.arc.flowLengths(s.t);
  j["noise_switches"] = s.stats.noiseSwitches;
  j["steps"] = s.stats.steps;
  j["rhs_evaluations"] = s.stats.rhsEvaluations;
  j["events_located"] = s.stats.eventsLocated;
  j["restarts"] = s.stats.restarts;
  if (r.plan) {
    j["path_length"] = s.stats.pathLength;
    j["plan"] = planJson(*r.plan);
  }
  return j;
}

nlohmann::json planJson(const PlanRecord& p) {
  nlohmann::json j = {{"status", p.status},
                      {"failure", p.failure},
                      {"planning_time", p.planningTime},
                      {"simplification_time", p.simplificationTime},
                      {"path_length", p.pathLength},
                      {"min_clearance", p.minClearance},
                      {"start_repair", p.startRepair},
                      {"num_states", p.numStates},
                      {"replans", p.replans},
                      {"failed_replans", p.failedReplans},
                      {"homotopy_switches", p.homotopySwitches},
                      {"time_cap_hit", p.timeCapHit},
                      {"seed", p.seed}};
  nlohmann::json plans = nlohmann::json::array();
  for (const PlanSummary& s : p.plans) {
    nlohmann::json path = nlohmann::json::array();
    for (const Vec& q : s.result.path) path.push_back(vecJson(q));
    plans.push_back({{"time", s.time},
                     {"start", vecJson(s.start)},
                     {"status", toString(s.result.status)},
                     {"path_length", s.result.pathLength},
                     {"min_clearance", s.result.minClearance},
                     {"start_repair", s.result.startRepair},
                     {"num_states", s.result.numStates},
                     {"switched", s.switched},
                     {"seed", s.result.seed},
                     {"path", path}});
  }
  j["plans"] = plans;
  return j;
}

}  // namespace hb
