// The helpers the test files share, each written once: temporary paths, reading and writing
// files, running the `hybridbench` executable (HB_BINARY) with its output captured, the source
// tree's files (HB_SOURCE_DIR: shipped maps, suites), a contender's problem on a shipped map and
// one trial of it, a suite text's refusal, and small vectors.
// Every test target defines HB_SOURCE_DIR and HB_BINARY (tests/CMakeLists.txt).
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/vec.hpp"
#include "environments/environment_loader.hpp"
#include "environments/yaml_fields.hpp"
#include "suite/suite_spec.hpp"

namespace hb {
struct Problem;
struct TrialResult;
struct VehicleSpec;
}  // namespace hb

namespace hb::testing {

// The executable run through the shell with `args`, stdout and stderr together, or with
// `stderrOnly` its error output alone (stdout discarded: a command's one-line refusal).
struct CliRun {
  int code;
  std::string out;  // stdout and stderr (stderr alone with stderrOnly)
};

inline CliRun run(const std::string& args, bool stderrOnly = false) {
  const std::string cmd =
      std::string(HB_BINARY) + " " + args + (stderrOnly ? " 2>&1 >/dev/null" : " 2>&1");
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  // fread, not fgets: every byte the program wrote, a NUL included (the error tests look).
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int status = pclose(p);
  return {WEXITSTATUS(status), out};
}

// Runs the executable with `args` (no shell) and also reports its peak resident memory in KiB
// (wait4's ru_maxrss: this process alone, whatever other tests ran before in the same process).
struct MeasuredRun {
  int code;
  std::string out;  // stdout and stderr
  long peakKb;
};

inline MeasuredRun runMeasured(const std::vector<std::string>& args) {
  int fds[2];
  if (pipe(fds) != 0) return {-1, "pipe failed", 0};
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], 1);
    dup2(fds[1], 2);
    close(fds[0]);
    close(fds[1]);
    std::vector<char*> argv{const_cast<char*>(HB_BINARY)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(HB_BINARY, argv.data());
    _exit(127);
  }
  close(fds[1]);
  std::string out;
  std::array<char, 4096> buf{};
  for (ssize_t n; (n = read(fds[0], buf.data(), buf.size())) > 0;)
    out.append(buf.data(), static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), out, usage.ru_maxrss};
}

// A path unique to this test process and `scope` (one per test file): <system temp>/hb_test_<pid>/
// <scope>/<name>, removed if it exists, its parent created. For commands that must create their
// output directory themselves (`--out` of a run that refuses a non-empty one).
inline std::filesystem::path tempPath(const std::string& scope, const std::string& name = "") {
  const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                  ("hb_test_" + std::to_string(::getpid())) / scope / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d.parent_path());
  return d;
}

// tempPath(scope, name), created empty.
inline std::filesystem::path tempDir(const std::string& scope, const std::string& name = "") {
  const std::filesystem::path d = tempPath(scope, name);
  std::filesystem::create_directories(d);
  return d;
}

// The whole file, byte for byte ("" when it cannot be read).
inline std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes `text` to p (its directory must exist), replacing what was there.
inline void writeFile(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// A file of the source tree, by its path relative to the repository root.
inline std::string sourcePath(const std::string& relative) {
  return std::string(HB_SOURCE_DIR) + "/" + relative;
}

// The shipped map environments/maps/<name>.yaml, loaded.
inline EnvironmentSpec shippedMap(const std::string& name) {
  return loadEnvironment(sourcePath("environments/maps/" + name + ".yaml"));
}

// A contender with `params` on the shipped map `map` driving `vehicle` (the fields built on the
// map as the contender sees it, inflated by the realiser). Defined in test_support.cpp, so that
// the files that do not need it do not compile the experiment layer's headers.
Problem shippedMapProblem(const std::string& map, const std::string& contender,
                          const std::vector<std::pair<const char*, double>>& params,
                          const VehicleSpec& vehicle);
// The same on a map already loaded (a test map of tests/maps/).
Problem mapProblem(const EnvironmentSpec& env, const std::string& contender,
                   const std::vector<std::pair<const char*, double>>& params,
                   const VehicleSpec& vehicle);

// One trial of `p` from the plant state at rest at decision point z0, under the noise model
// `noise` of bound eps, goal ball 0.25 m, no arc kept.
TrialResult trialFrom(const Problem& p, const Vec& z0, const std::string& noise, double eps,
                      double horizon);
// The same from the full plant state x0.
TrialResult trialFromState(const Problem& p, const Vec& x0, const std::string& noise, double eps,
                           double horizon);

// The one-line refusal of a suite text read as the file `file` ("" when it is accepted).
inline std::string suiteRefusal(const std::string& text, const std::string& file) {
  try {
    parseSuite(text, file);
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

inline Vec v2(double a, double b) {
  Vec v(2);
  v << a, b;
  return v;
}

inline Vec v3(double a, double b, double c) {
  Vec v(3);
  v << a, b, c;
  return v;
}

// An Eigen point (plane or space) as a Vec, the state type.
inline Vec toVec(const Eigen::Vector2d& p) {
  return v2(p.x(), p.y());
}
inline Vec toVec(const Eigen::Vector3d& p) {
  return v3(p.x(), p.y(), p.z());
}

}  // namespace hb::testing
