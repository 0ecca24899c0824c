// The catalogue of bad inputs: command lines, map files and suite files that must each be refused
// the same way - exit code 2, exactly one line of output under 200 characters that names the
// option (or the file and field), and nothing written (no file or directory appears in the
// working directory the command ran in). Every reported case of odd input is here, with the
// common mistakes a new user makes.
//
// Each case runs `hybridbench` in a fresh directory holding only the case's files, as an argument
// vector (fork + exec: no shell), so arguments with quotes, control bytes or binary garbage reach
// the program exactly.
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/test_support.hpp"
#include "yaml_inputs.hpp"

// GCC says __SANITIZE_ADDRESS__, clang __has_feature(address_sanitizer).
#if defined(__SANITIZE_ADDRESS__)
#define HB_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HB_UNDER_ASAN 1
#endif
#endif

namespace hb {
namespace {

namespace fs = std::filesystem;

struct BadInput {
  std::string name;                          // the test's name
  std::vector<std::string> args;             // after the program name
  std::map<std::string, std::string> files;  // written into the case's directory first
  std::string mentions;                      // the message must contain this (option or field)
  std::vector<std::string> fifos = {};       // FIFOs made in the case's directory first
};

// gtest prints a failing case by its name, not as bytes.
void PrintTo(const BadInput& b, std::ostream* os) {
  *os << b.name;
}

struct Result {
  int code = -1;
  std::string out;  // stdout and stderr together
};

Result runIn(const fs::path& dir, const std::vector<std::string>& args) {
  int pipefd[2];
  if (::pipe(pipefd) != 0) return {};
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(pipefd[1], 1);
    ::dup2(pipefd[1], 2);
    ::close(pipefd[0]);
    ::close(pipefd[1]);
    const int devnull = ::open("/dev/null", O_RDONLY);
    ::dup2(devnull, 0);
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    // A refusal is immediate: a case still running after a minute, or growing past 2 GB, has
    // been accepted (SIGALRM and the limit survive exec). Sanitizer builds reserve terabytes of
    // address space for their shadow memory, so they run without the memory limit.
    ::alarm(60);
#if !defined(HB_UNDER_ASAN)
    const rlimit mem{2UL << 30, 2UL << 30};
    ::setrlimit(RLIMIT_AS, &mem);
#endif
    std::vector<std::string> all = {HB_BINARY};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(HB_BINARY, argv.data());
    ::_exit(127);
  }
  ::close(pipefd[1]);
  Result r;
  char buf[4096];
  for (ssize_t n; (n = ::read(pipefd[0], buf, sizeof buf)) > 0;)
    r.out.append(buf, static_cast<std::size_t>(n));
  ::close(pipefd[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    names.insert(fs::relative(e.path(), dir).string());
  return names;
}

// ---- the inputs ------------------------------------------------------------------------------

const std::string kMap = R"(name: m
bounds: {lo: [-1, -1.5], hi: [4, 1.5]}
target: [3, 0]
obstacles:
  - {name: d, type: circle, center: [1, 0], radius: 0.1}
starts:
  - {name: s, position: [0, 0.2]}
)";

// `s` with `from` replaced by `to` (a text that says what is missing, if it is).
std::string edited(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  if (at == std::string::npos) return "no " + from + " to replace";
  return s.replace(at, from.size(), to);
}

// kMap with `from` replaced by `to`.
std::string map(const std::string& from, const std::string& to) {
  return edited(kMap, from, to);
}

const std::string kSuite = R"(name: s
seed: 1
environments:
  - {name: m, file: map.yaml}
contenders:
  - {name: single, controller: single-barrier}
start_sets:
  - {name: pts, kind: points, points: [[0, 0.3]]}
noise:
  - {kind: separatrix}
eps: [0.01, 0.02]
goal_radius: 0.05
)";

std::string suite(const std::string& from, const std::string& to) {
  return edited(kSuite, from, to);
}

// A case that runs `check-env map.yaml` on kMap edited.
BadInput badMap(const std::string& name, const std::string& from, const std::string& to,
                const std::string& mentions) {
  return {name, {"check-env", "map.yaml"}, {{"map.yaml", map(from, to)}}, mentions};
}
BadInput badMapText(const std::string& name, const std::string& text, const std::string& mentions) {
  return {name, {"check-env", "map.yaml"}, {{"map.yaml", text}}, mentions};
}
// A case that runs the suite (kSuite edited) on kMap into out/.
BadInput badSuite(const std::string& name, const std::string& from, const std::string& to,
                  const std::string& mentions) {
  return {name,
          {"run", "suite.yaml", "--out", "out", "--no-progress"},
          {{"suite.yaml", suite(from, to)}, {"map.yaml", kMap}},
          mentions};
}
// A 3-D map: Example 5.2 lifted to a ball; `extra` obstacles appended.
std::string map3d(const std::string& extra = "") {
  return "name: b\ndimension: 3\nbounds: {lo: [-1, -1.5, -1.5], hi: [4, 1.5, 1.5]}\n"
         "target: [3, 0, 0]\nobstacles:\n  - {name: ball, type: sphere, center: [1, 0, 0], "
         "radius: 0.3}\n" +
         extra;
}
BadInput badMap3d(const std::string& name, const std::string& extra,
                  std::map<std::string, std::string> files, const std::string& mentions) {
  files["map.yaml"] = map3d(extra);
  return {name, {"check-env", "map.yaml"}, std::move(files), mentions};
}
const std::string kOpenCube =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n";  // no y = 1 sides
const std::string kMeshObstacle =
    "  - {name: rock, type: mesh, file: rock.obj, center: [2, 1, 0]}\n";

// Two shard directories a/ and b/ of kSuite as a run leaves them (their inputs.json lists no
// files: the merge cases below are refused before the inputs are compared), with `extra` files.
BadInput badMerge(const std::string& name, const std::string& out,
                  std::map<std::string, std::string> extra, const std::string& mentions) {
  for (const std::string d : {"a", "b"}) {
    extra[d + "/suite.yaml"] = kSuite;
    extra[d + "/source.txt"] = "suite.yaml\n";
    extra[d + "/shard.txt"] = d == "a" ? "0/2\n" : "1/2\n";
    extra[d + "/inputs.json"] = "{\"commit\": \"x\", \"inputs\": []}\n";
    extra[d + "/journal.csv"] = "";
  }
  return {name, {"merge", "a", "b", "--out", out}, std::move(extra), mentions};
}

// simulate on Example 5.1 with extra options.
BadInput badSimulate(const std::string& name, std::vector<std::string> extra,
                     const std::string& mentions) {
  std::vector<std::string> args = {"simulate", "--example", "5.1", "--out", "out"};
  args.insert(args.end(), extra.begin(), extra.end());
  return {name, args, {}, mentions};
}

std::string replacedAll(std::string s, char from, char to) {
  std::replace(s.begin(), s.end(), from, to);
  return s;
}

std::string nestedMaps(int depth) {
  std::string s;
  for (int i = 0; i < depth; ++i) s += std::string(static_cast<std::size_t>(i), ' ') + "a:\n";
  return s;
}

// A suite run on kMap with extra options after `run suite.yaml --out out`.
BadInput badRun(const std::string& name, std::vector<std::string> extra,
                const std::string& mentions) {
  std::vector<std::string> args = {"run", "suite.yaml", "--out", "out", "--no-progress"};
  args.insert(args.end(), extra.begin(), extra.end());
  return {name, args, {{"suite.yaml", kSuite}, {"map.yaml", kMap}}, mentions};
}

// The families of the input probe: files that are not regular files, YAML that would exhaust
// memory, values that parse but mean nothing, and command-line values that are empty or not text.
std::vector<BadInput> probeCases() {
  const std::string nul("name: m\0x", 9);
  return {
      // ---- files that are not regular files ----
      {"MapFileIsAFifo",
       {"check-env", "map.yaml"},
       {},
       "not a regular file (a FIFO)",
       {"map.yaml"}},
      {"MapFileIsADirectory", {"check-env", "."}, {}, "not a regular file (a directory)"},
      {"SuiteFileIsAFifo", {"run", "suite.yaml", "--out", "out"}, {}, "(a FIFO)", {"suite.yaml"}},
      {"SuiteMapIsAFifo",
       {"run", "suite.yaml", "--out", "out", "--no-progress"},
       {{"suite.yaml", kSuite}},
       "environments[0].file: not a regular file",
       {"map.yaml"}},
      [] {
        BadInput b = badMap3d("MeshFileIsAFifo", kMeshObstacle, {}, "(a FIFO)");
        b.fifos = {"rock.obj"};
        return b;
      }(),
      {"RunJournalIsAFifo",
       {"run", "suite.yaml", "--out", "out", "--no-progress"},
       {{"suite.yaml", kSuite}, {"map.yaml", kMap}, {"out/keep", ""}},
       "journal.csv: not a regular file",
       {"out/journal.csv"}},
      // ---- YAML that would hold the machine ----
      badMapText("MapNulByte", edited(kMap, "name: m", nul), "control character 0x00"),
      badMapText("MapCrOnlyLineEnds", replacedAll(kMap, '\n', '\r'), "CR alone"),
      badMapText("MapSecondDocument", kMap + "---\nname: x\n", "second YAML document"),
      badMapText("MapNotUtf8", edited(kMap, "name: m", "name: m\xff"), "not valid UTF-8"),
      badMapText("MapDeepFlowNesting", kMap + "x: " + std::string(70, '[') + std::string(70, ']'),
                 "nested deeper than 64"),
      badMapText("MapDeepBlockNesting", nestedMaps(70), "nested deeper than 64"),
      badMapText("MapAliasChain", kMap + testing::aliasChain(7), "aliases counted in full"),
      badMapText("MapTooManyBrackets", kMap + "x: " + std::string(100001, '['), "'[' and '{'"),
      badMapText("MapValueTooLong", edited(kMap, "name: m", "name: " + std::string(70000, 'm')),
                 "a value longer than 65536 bytes"),
      badMap("MapCountInHex", "starts:\n  - {name: s, position: [0, 0.2]}",
             "start_regions:\n  - {name: r, lo: [0, 0.2], hi: [0.1, 0.3], count: 0x10}",
             "count: must be an integer"),
      // ---- suites: values the run would refuse ----
      badSuite("SuiteSeedAbove2To53", "seed: 1", "seed: 9007199254740993", "seed"),
      badSuite("SuiteSeedInHex", "seed: 1", "seed: 0x10", "seed"),
      badSuite("SuiteSeedFraction", "seed: 1", "seed: 1.5", "seed"),
      badSuite("SuiteEpsPrintAlike", "eps: [0.01, 0.02]", "eps: [0.01, 0.010000000001]",
               "prints as 0.01"),
      badSuite("SuiteNulByte", "name: s", nul, "control character 0x00"),
      badSuite("SuiteMapPathNotUtf8", "file: map.yaml", "file: \"map\xff.yaml\"",
               "not valid UTF-8"),
      badSuite("SuiteSecondDocument", "goal_radius: 0.05", "goal_radius: 0.05\n---\nname: t",
               "second YAML document"),
      badSuite("SuiteAliasChain", "goal_radius: 0.05",
               "goal_radius: 0.05\n" + testing::aliasChain(7), "aliases counted in full"),
      // ---- command-line values ----
      badSimulate("SimulateEpsEmpty", {"--eps", ""}, "--eps: empty value"),
      badSimulate("SimulateMaxSpeedEmpty", {"--max-speed", ""}, "--max-speed: empty value"),
      badSimulate("SimulateSigmaEmpty", {"--sigma", ""}, "--sigma: empty value"),
      badSimulate("SimulateEnvEmpty", {"--env", ""}, "--env: empty value"),
      badSimulate("SimulateTauEmpty", {"--tau", ""}, "--tau: empty value"),
      badSimulate("SimulateStartTrailingComma", {"--start", "1,2,"}, "--start: an empty item"),
      badSimulate("SimulateStartEmptyItem", {"--start", "1,,2"}, "--start: an empty item"),
      badSimulate("SimulateParamTwice", {"--param", "speed=1", "--param", "speed=2"},
                  "--param: speed is given twice"),
      badSimulate("SimulateOutNotUtf8", {"--out", "o\xff"}, "--out: not valid UTF-8"),
      badSimulate("SimulateOutWithNewline", {"--out", "a\nb"}, "--out: holds a control character"),
      badSimulate("SimulateStartBeyondCoordinateBound", {"--start", "1e300,1e300"}, "--start"),
      badRun("RunThreadsEmpty", {"--threads", ""}, "--threads: empty value"),
      {"RunOutNotWritable",
       {"run", "suite.yaml", "--out", "/proc/self", "--no-progress"},
       {{"suite.yaml", kSuite}, {"map.yaml", kMap}},
       "--out: cannot write in /proc/self"},
      {"RunSuitePathNotUtf8", {"run", "s\xff.yaml", "--out", "out"}, {}, "not valid UTF-8"},
      {"SlurmTimeEmpty",
       {"slurm", "suite.yaml", "--out", "out", "--shards", "2", "--time", ""},
       {{"suite.yaml", kSuite}, {"map.yaml", kMap}},
       "--time: empty value"},
      {"SlurmOutEmpty",
       {"slurm", "suite.yaml", "--out", "", "--shards", "2"},
       {{"suite.yaml", kSuite}, {"map.yaml", kMap}},
       "--out: empty value"},
      {"MarginsOutEmpty", {"margins", "--out", ""}, {}, "--out: empty value"},
      {"ToleranceControllerListEmptyItem",
       {"tolerance", "--example", "5.1", "--controller", "hybrid,", "--out", "out"},
       {},
       "--controller: an empty item"},
  };
}

std::vector<BadInput> catalogue() {
  std::vector<BadInput> c = {
      // ---- the command line ----
      {"UnknownSubcommand", {"rnu", "suite.yaml"}, {}, "rnu"},
      {"UnknownOption", {"margins", "--bogus", "3"}, {}, "--bogus"},
      badSimulate("MaxSpeedNegative", {"--max-speed", "-1"}, "--max-speed"),
      badSimulate("MaxSpeedNaN", {"--max-speed", "nan"}, "--max-speed"),
      badSimulate("MaxSpeedInfinite", {"--max-speed", "inf"}, "--max-speed"),
      badMap("MapVehicleSpeedNegative", "target: [3, 0]",
             "target: [3, 0]\nvehicle: {max_speed: -1}", ":4: vehicle.max_speed"),
      badMap("MapVehicleSpeedNaN", "target: [3, 0]", "target: [3, 0]\nvehicle: {max_speed: .nan}",
             ":4: vehicle.max_speed"),
      badMap("MapVehicleSpeedHuge", "target: [3, 0]", "target: [3, 0]\nvehicle: {max_speed: 1e300}",
             ":4: vehicle.max_speed"),
      badMap("MapVehicleUnknownKey", "target: [3, 0]", "target: [3, 0]\nvehicle: {speed: 1}",
             ":4: vehicle.speed"),
      badSuite("SuiteVehicleSpeedZero", "goal_radius: 0.05",
               "goal_radius: 0.05\nvehicle: {max_speed: 0}", ":13: vehicle.max_speed"),
      badSuite("SuiteVehicleSpeedInfinite", "file: map.yaml}",
               "file: map.yaml, vehicle: {max_speed: .inf}}",
               ":4: environments[0].vehicle.max_speed"),
      badSuite("ContenderFasterThanVehicle", "controller: single-barrier}",
               "controller: single-barrier, max_speed: 3}\nvehicle: {max_speed: 1}",
               "contenders[0].max_speed"),
      badSuite("SpeedOnAHybridContender", "controller: single-barrier}",
               "controller: hybrid, max_speed: 1}", "contenders[0].max_speed"),
      badSimulate("HorizonTooLong", {"--horizon", "1e9"}, "--horizon"),
      badSimulate("HoldTimeTiny", {"--noise", "uniform", "--eps", "0.01", "--tau", "1e-9"},
                  "--tau"),
      badSimulate("HoldTimeDenormal", {"--noise", "uniform", "--eps", "0.01", "--tau", "5e-324"},
                  "--tau"),
      badSimulate("StepTiny", {"--step", "1e-300"}, "--step"),
      badSimulate("HorizonNaN", {"--horizon", "nan"}, "--horizon"),
      badSimulate("HorizonNegative", {"--horizon", "-1"}, "--horizon"),
      badSimulate("SeedNegative", {"--seed", "-1"}, "--seed"),
      badSimulate("SeedTooLarge", {"--seed", "99999999999999999999999"}, "--seed"),
      badSimulate("SigmaNegative", {"--noise", "gaussian", "--eps", "0.01", "--sigma", "-1"},
                  "--sigma"),
      badSimulate("EpsNegative", {"--noise", "uniform", "--eps", "-0.1"}, "--eps"),
      badSimulate("EpsInfinite", {"--noise", "uniform", "--eps", "inf"}, "--eps"),
      badSimulate("GoalRadiusNotAboveEps",
                  {"--noise", "uniform", "--eps", "0.1", "--goal-radius", "0.05"}, "--goal-radius"),
      badSimulate("MuNotAboveOne", {"--mu", "1"}, "--mu"),
      badSimulate("LambdaZero", {"--lambda", "0"}, "--lambda"),
      badSimulate("MuMinusLambdaNotAboveOne", {"--mu", "1.5", "--lambda", "0.6"}, "lambda"),
      badSimulate("GammaNaN", {"--gamma", "nan"}, "--gamma"),
      badSimulate("StartOneComponent", {"--start", "1"}, "--start"),
      badSimulate("StartNotANumber", {"--start", "a,b"}, "--start"),
      badSimulate("StartNaN", {"--start", "nan,0"}, "--start"),
      badSimulate("UnknownController", {"--controller", "nope"}, "--controller"),
      badSimulate("UnknownNoise", {"--noise", "nope"}, "--noise"),
      badSimulate("UnknownIntegrator", {"--integrator", "euler"}, "--integrator"),
      badSimulate("ModeOutOfRange", {"--mode", "7"}, "--mode"),
      badSimulate("RecordEveryZero", {"--record-every", "0"}, "--record-every"),
      badSimulate("ControlBytesInAnOption", {"--controller", "a\x1b[2J\x07z"}, "--controller"),
      badSimulate("BinaryGarbage", {"--noise", std::string(3000, '\xff')}, "--noise"),
      {"SetsSpacingTiny",
       {"sets", "--example", "5.1", "--spacing", "1e-6", "--out", "sets.csv"},
       {},
       "--spacing"},
      {"SetsOutIsADirectory",
       {"sets", "--example", "5.1", "--out", "adir"},
       {{"adir/keep", "x"}},
       "--out"},
      {"MarginsNoFlag", {"margins", "--example", "9.9"}, {}, "--example"},
      {"PlanBenchNegativeTime",
       {"plan-bench", "--env", "map.yaml", "--planners", "RRTConnect", "--runs", "1", "--time",
        "-1", "--out", "out"},
       {{"map.yaml", kMap}},
       "--time"},
      {"CheckEnvMissingFile", {"check-env", "missing.yaml"}, {}, "missing.yaml"},
      {"RunOutIsAFile",
       {"run", "suite.yaml", "--out", "afile", "--no-progress"},
       {{"suite.yaml", kSuite}, {"map.yaml", kMap}, {"afile", "x"}},
       "--out"},
      {"RunThreadsNegative",
       {"run", "suite.yaml", "--out", "out", "--threads", "-1"},
       {{"suite.yaml", kSuite}, {"map.yaml", kMap}},
       "--threads"},
      {"RunShardOutOfRange",
       {"run", "suite.yaml", "--out", "out", "--shard", "3/2"},
       {{"suite.yaml", kSuite}, {"map.yaml", kMap}},
       "--shard"},
      {"RunShardOverflow",
       {"run", "suite.yaml", "--out", "out", "--shard", "0/99999999999999999999"},
       {{"suite.yaml", kSuite}, {"map.yaml", kMap}},
       "--shard"},
      {"RunShardSigned",
       {"run", "suite.yaml", "--out", "out", "--shard", "+0/2"},
       {{"suite.yaml", kSuite}, {"map.yaml", kMap}},
       "--shard"},
      {"RunThreadsHuge",
       {"run", "suite.yaml", "--out", "out", "--threads", "100000"},
       {{"suite.yaml", kSuite}, {"map.yaml", kMap}},
       "--threads"},
      {"PlotDpiNegative", {"plot", ".", "--dpi", "-5"}, {{"trials.csv", "x\n"}}, "--dpi"},
      {"MergeOutIsAFile",
       {"merge", "a", "--out", "afile"},
       {{"afile", "x"}},
       "a: not a suite result"},
      {"SlurmShardsZero",
       {"slurm", "suite.yaml", "--out", "out", "--shards", "0"},
       {{"suite.yaml", kSuite}, {"map.yaml", kMap}},
       "--shards"},
      {"SlurmBadTime",
       {"slurm", "suite.yaml", "--out", "out", "--shards", "1", "--time", "soon"},
       {{"suite.yaml", kSuite}, {"map.yaml", kMap}},
       "--time"},
      {"RunOnChangeUnknown",
       {"run", "suite.yaml", "--out", "out", "--on-change", "maybe"},
       {{"suite.yaml", kSuite}, {"map.yaml", kMap}},
       "--on-change"},
      {"RunSuiteMissing", {"run", "nope.yaml", "--out", "out"}, {}, "nope.yaml"},
      {"MergeMissingShards", {"merge", "a", "b", "--out", "merged"}, {}, "a: not a suite result"},
      badMerge("MergeOutIsAShard", "b", {}, "--out: b is the shard directory b"),
      badMerge("MergeOutIsAShardSpelledOtherwise", "./a/../a/", {}, "is the shard directory a"),
      badMerge("MergeOutInsideAShard", "a/merged", {}, "--out: a/merged is inside the shard"),
      badMerge("MergeOutIsARunDirectory", "c", {{"c/shard.txt", "0/1\n"}, {"c/journal.csv", ""}},
               "--out: c holds shard 0/1"),
      badMerge("MergeOutHoldsAJournal", "c", {{"c/journal.csv", "x\n"}},
               "--out: c holds the journal of another run"),
      badMerge("MergeOutNotEmpty", "c", {{"c/notes.txt", "mine\n"}}, "--out: c is not empty"),
      {"PlotNotAResultDirectory", {"plot", "."}, {}, "trials.csv"},

      // ---- map files ----
      badMap("MapHugeCoordinate", "center: [1, 0]", "center: [1e200, 0]", "center"),
      badMap("MapObstacleOutsideTheWorkspace", "center: [1, 0]", "center: [100, 0]", "d"),
      badMapText("MapPolygonNear1e200",
                 map("{name: d, type: circle, center: [1, 0], radius: 0.1}",
                     "{name: p, type: polygon, vertices: [[1e200, 0], [1.0000001e200, 0], "
                     "[1e200, 1e200]]}"),
                 "map.yaml:"),
      badMap("MapNegativeRadius", "radius: 0.1", "radius: -0.1", "radius"),
      badMap("MapRadiusNaN", "radius: 0.1", "radius: .nan", "radius"),
      badMap("MapRadiusTiny", "radius: 0.1", "radius: 1e-300", "radius"),
      badMap("MapUnknownKey", "target: [3, 0]", "target: [3, 0]\ntargte: [3, 0]", "targte"),
      badMap("MapTargetInsideObstacle", "target: [3, 0]", "target: [1, 0]", "target"),
      badMap("MapStartInsideObstacle", "position: [0, 0.2]", "position: [1, 0.05]", "s"),
      badMap("MapEmptyBounds", "hi: [4, 1.5]", "hi: [-1, 1.5]", "bounds"),
      badMap("MapHugeBarrierWidth",
             "starts:", "controller: {barrier_width: 4294967296}\nstarts:", "barrier_width"),
      badMap("MapMuNotAboveOne", "starts:", "controller: {mu: 0.5}\nstarts:", "mu"),
      badMap("MapNameDotDot", "name: m", "name: ..", "name"),
      badMap("MapNameWithSlash", "name: m", "name: a/b", "name"),
      badMap("MapObstacleNameDotDot", "{name: d,", "{name: ..,", "name"),
      badMapText("MapSelfIntersectingPolygon",
                 map("{name: d, type: circle, center: [1, 0], radius: 0.1}",
                     "{name: p, type: polygon, vertices: [[0, 0], [1, 1], [1, 0], [0, 1]]}"),
                 "vertices"),
      badMapText("MapPolygonTwoVertices",
                 map("{name: d, type: circle, center: [1, 0], radius: 0.1}",
                     "{name: p, type: polygon, vertices: [[0, 0], [1, 1]]}"),
                 "vertices"),
      badMap("MapUnknownObstacleType", "type: circle", "type: blob", "type"),
      badMap("MapCenterThreeComponents", "center: [1, 0]", "center: [1, 0, 0]", "center"),
      badMap("MapTargetNotANumber", "target: [3, 0]", "target: [x, 0]", "target"),
      badMapText("MapNotYaml", "{{{{ [[[ :::", "map.yaml"),
      badMapText("MapEmpty", "", "map.yaml"),
      badMapText("MapBinaryGarbage",
                 std::string("\x7f"
                             "ELF\x02\x01\x01\0\0\0",
                             10) +
                     std::string(500, '\x90'),
                 "map.yaml"),

      // ---- 3-D maps ----
      badMap3d("Map3dWithACircle", "  - {name: c, type: circle, center: [2, 1], radius: 0.1}\n", {},
               "circle"),
      badMap3d("Map3dPlanarPoint", "  - {name: s, type: sphere, center: [2, 1], radius: 0.1}\n", {},
               "center"),
      badMap3d("Map3dMeshMissing", kMeshObstacle, {}, "rock.obj"),
      badMap3d("Map3dMeshEmpty", kMeshObstacle, {{"rock.obj", ""}}, "rock.obj"),
      badMap3d("Map3dMeshNotClosed", kMeshObstacle, {{"rock.obj", kOpenCube}}, "closed"),
      badMap3d("Map3dMeshNaNVertex", kMeshObstacle,
               {{"rock.obj",
                 "v 0 0 0\nv 1 0 0\nv nan 1 0\nv 0 0 1\n"
                 "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n"}},
               "rock.obj"),
      badMap3d("Map3dZeroRotationAxis",
               "  - {name: bx, type: box, center: [2, 1, 0], half_extents: [0.1, 0.1, 0.1], "
               "rotation: {axis: [0, 0, 0], angle: 1}}\n",
               {}, "axis"),
      {"Map3dPlanarStart",
       {"simulate", "--env", "map.yaml", "--start", "0,0.5", "--out", "out"},
       {{"map.yaml", map3d()}},
       "--start"},
      {"Map3dSetsRefused",
       {"sets", "--env", "map.yaml", "--out", "out"},
       {{"map.yaml", map3d()}},
       "--env"},
      badSuite("SuiteSpatialPointOnAPlanarMap", "points: [[0, 0.3]]", "points: [[0, 0.3, 0]]",
               "points[0]"),

      // ---- suite files ----
      badSuite("SuiteRandomCountOverflow", "{name: pts, kind: points, points: [[0, 0.3]]}",
               "{name: pts, kind: random, count: 3000000}", "count"),
      {"SuiteRandomStartsWithNoRoom",  // the goal ball covers the map: found by fuzz_suite
       {"run", "suite.yaml", "--out", "out", "--no-progress"},
       {{"suite.yaml", edited(suite("goal_radius: 0.05", "goal_radius: 5.05"),
                              "{name: pts, kind: points, points: [[0, 0.3]]}",
                              "{name: pts, kind: random, count: 10000}")},
        {"map.yaml", kMap}},
       "count"},
      badSuite("SuiteTrialsHuge", "goal_radius: 0.05", "goal_radius: 0.05\ntrials: 2000000000",
               "trials"),
      badSuite("SuiteGridHuge", "{name: pts, kind: points, points: [[0, 0.3]]}",
               "{name: pts, kind: grid, size: [100000, 100000]}", "size"),
      badSuite("SuiteHorizonHuge", "goal_radius: 0.05", "goal_radius: 0.05\nhorizon: 2147483647",
               "horizon"),
      badSuite("SuiteEpsRangeTinyStep", "eps: [0.01, 0.02]",
               "eps: {start: 0.001, stop: 0.02, step: 1e-12}", "eps"),
      badSuite("SuiteContenderNameDotDot", "{name: single,", "{name: ..,", "name"),
      badSuite("SuiteStartSetNameWithSlash", "{name: pts,", "{name: ../x,", "name"),
      badSuite("SuiteGoalRadiusNotAboveEps", "goal_radius: 0.05", "goal_radius: 0.01",
               "goal_radius"),
      badSuite("SuiteEpsEmpty", "eps: [0.01, 0.02]", "eps: []", "eps"),
      badSuite("SuiteEpsNegative", "eps: [0.01, 0.02]", "eps: [-0.01, 0.02]", "eps"),
      badSuite("SuiteSeedNegative", "seed: 1", "seed: -1", "seed"),
      badSuite("SuiteUnknownKey", "seed: 1", "seed: 1\nsed: 2", "sed"),
      badSuite("SuiteMapMissing", "file: map.yaml", "file: nope.yaml", "nope.yaml"),
      badSuite("SuiteNameMissing", "name: s\n", "", "name"),
      badSuite("SuiteDuplicateContender", "  - {name: single, controller: single-barrier}",
               "  - {name: single, controller: single-barrier}\n"
               "  - {name: single, controller: single-barrier}",
               "single"),
      badSuite("SuiteUnknownController", "controller: single-barrier", "controller: nope",
               "controller"),
      badSuite("SuiteUnknownNoise", "kind: separatrix", "kind: nope", "kind"),
      badSuite("SuitePlannerWithoutIterations", "controller: single-barrier",
               "controller: \"ompl:RRTConnect\"", "plan_iterations"),
      badSuite("SuiteRepeatedEps", "eps: [0.01, 0.02]", "eps: [0.02, 0.01, 0.02]", "eps"),
      {"SuiteOnABadMap",
       {"run", "suite.yaml", "--out", "out", "--no-progress"},
       {{"suite.yaml", kSuite}, {"map.yaml", map("center: [1, 0]", "center: [1e200, 0]")}},
       "center"},
  };
  for (BadInput& b : probeCases()) c.push_back(std::move(b));
  return c;
}

class BadInputCatalogue : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputCatalogue, IsRefusedInOneLineWithExitCode2AndNothingWritten) {
  const BadInput& in = GetParam();
  const fs::path dir = hb::testing::tempDir("bad_input_catalogue", in.name);
  for (const auto& [name, text] : in.files) {
    fs::create_directories((dir / name).parent_path());
    std::ofstream(dir / name, std::ios::binary) << text;
  }
  for (const std::string& name : in.fifos) ASSERT_EQ(::mkfifo((dir / name).c_str(), 0600), 0);
  const std::set<std::string> before = listing(dir);
  const Result r = runIn(dir, in.args);
  EXPECT_EQ(r.code, 2) << r.out;
  ASSERT_FALSE(r.out.empty());
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << "not one line: " << r.out;
  EXPECT_LT(r.out.size() - 1, 200u) << r.out;  // the line, under 200 characters
  for (unsigned char ch : r.out.substr(0, r.out.size() - 1))
    EXPECT_TRUE(ch >= 0x20 && ch < 0x7f) << "unprintable byte " << int(ch) << " in " << r.out;
  EXPECT_NE(r.out.find(in.mentions), std::string::npos)
      << "does not name " << in.mentions << ": " << r.out;
  EXPECT_EQ(listing(dir), before) << "something was written";
  for (const auto& [name, text] : in.files) {
    EXPECT_EQ(hb::testing::readFile(dir / name), text) << name << " was changed";
  }
  fs::remove_all(dir);
}

TEST(BadInputCatalogueSize, HoldsAtLeastHundredCases) {
  EXPECT_GE(catalogue().size(), 100u);
}

INSTANTIATE_TEST_SUITE_P(All, BadInputCatalogue, ::testing::ValuesIn(catalogue()),
                         [](const ::testing::TestParamInfo<BadInput>& i) { return i.param.name; });

}  // namespace
}  // namespace hb
