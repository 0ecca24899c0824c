#include "suite/ompl_log.hpp"
#include "tests/test_support.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hb {
namespace {

namespace fs = std::filesystem;

OmplLogExperiment tiny() {
  OmplLogExperiment x;
  x.name = "tiny";
  x.version = "OMPL 1.6.0";
  x.host = "box";
  x.startTime = "2026-12-16 04:50:00";
  x.setup = "map paper_ex52";
  x.seed = 42;
  x.timeLimit = 20;
  x.totalTime = 0.25;
  x.runsPerPlanner = 1;
  x.properties = {{"eps max", "REAL", "0.2"}};
  x.enums = {{"outcome", {"reached", "timeout"}}};
  x.planners = {{"hybrid",
                 {{"mu", "1.1"}},
                 {{"solved", "BOOLEAN"}, {"outcome", "ENUM"}, {"time", "REAL"}},
                 {{"1", "timeout", ""}}}};
  return x;
}

TEST(OmplLog, FormatsATinyExperimentExactly) {
  // Written by hand from the layout readBenchmarkLog reads: ENUM "timeout" becomes its index 1,
  // every value is followed by "; ", the empty time stays empty (NULL).
  const std::string expected =
      "OMPL version 1.6.0\n"
      "Experiment tiny\n"
      "1 experiment properties\n"
      "eps max REAL = 0.2\n"
      "Running on box\n"
      "Starting at 2026-12-16 04:50:00\n"
      "<<<|\n"
      "map paper_ex52\n"
      "|>>>\n"
      "<<<|\n"
      "|>>>\n"
      "42 is the random seed\n"
      "20 seconds per run\n"
      "0 MB per run\n"
      "1 runs per planner\n"
      "0.25 seconds spent to collect the data\n"
      "1 enum type\n"
      "outcome|reached|timeout\n"
      "1 planners\n"
      "hybrid\n"
      "1 common properties\n"
      "mu = 1.1\n"
      "3 properties for each run\n"
      "solved BOOLEAN\n"
      "outcome ENUM\n"
      "time REAL\n"
      "1 runs\n"
      "1; 1; ; \n"
      ".\n";
  EXPECT_EQ(formatOmplLog(tiny()), expected);
}

TEST(OmplLog, OmitsTheVersionLineWhenThereIsNone) {
  OmplLogExperiment x = tiny();
  x.version.clear();
  EXPECT_EQ(formatOmplLog(x).rfind("Experiment tiny\n1 experiment properties\n", 0), 0u);
}

TEST(OmplLog, RealsAreShortestRoundTripAndNonFiniteIsNull) {
  EXPECT_EQ(formatOmplReal(1.66), "1.66");
  EXPECT_EQ(formatOmplReal(20.0), "20");
  EXPECT_EQ(formatOmplReal(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(formatOmplReal(1e-5), "1e-05");
  EXPECT_EQ(formatOmplReal(-0.5), "-0.5");
  EXPECT_EQ(formatOmplReal(std::nan("")), "");
  EXPECT_EQ(formatOmplReal(-INFINITY), "");
}

struct BadLog {
  const char* label;
  std::function<void(OmplLogExperiment&)> mutate;
  const char* message;  // a part of the exception's text
};

class OmplLogValidation : public ::testing::TestWithParam<BadLog> {};

TEST_P(OmplLogValidation, ThrowsNamingTheProblem) {
  OmplLogExperiment x = tiny();
  GetParam().mutate(x);
  try {
    formatOmplLog(x);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().message), std::string::npos) << e.what();
  }
}

OmplLogPlanner& planner(OmplLogExperiment& x) {
  return x.planners[0];
}
std::string& value(OmplLogExperiment& x, std::size_t k) {
  return x.planners[0].runs[0][k];
}

const BadLog kBadLogs[] = {
    {"NameTwoWords", [](auto& x) { x.name = "two words"; }, "experiment name: must be one word"},
    {"NameEmpty", [](auto& x) { x.name = ""; }, "experiment name: must be one word"},
    {"NameVersion",
     [](auto& x) {
       x.version = "";
       x.name = "version";
     },
     "experiment name: 'version'"},
    {"VersionNoLibrary", [](auto& x) { x.version = "1.6.0"; }, "version: must be"},
    {"HostSpace", [](auto& x) { x.host = "my box"; }, "host: must be one word"},
    {"StartTimeIso", [](auto& x) { x.startTime = "2026-12-16T04:50:00"; }, "start time"},
    {"SetupEndMarker", [](auto& x) { x.setup = "a\n|>>> b"; }, "setup: a line starts with |>>>"},
    {"CpuEndMarker", [](auto& x) { x.cpuInfo = "|>>>"; }, "cpu info: a line starts with |>>>"},
    {"TimeLimitNan", [](auto& x) { x.timeLimit = std::nan(""); }, "time limit: must be finite"},
    {"TotalTimeNegative", [](auto& x) { x.totalTime = -1; }, "total time: must be finite"},
    {"RunsPerPlannerNegative", [](auto& x) { x.runsPerPlanner = -1; }, "runs per planner"},
    {"ExpPropertyEmptyName", [](auto& x) { std::get<0>(x.properties[0]) = ""; }, "empty name"},
    {"ExpPropertyExistingColumn", [](auto& x) { std::get<0>(x.properties[0]) = "seed"; },
     "column of the experiments table"},
    {"ExpPropertyBadType", [](auto& x) { std::get<1>(x.properties[0]) = "FLOAT"; },
     "unknown type 'FLOAT'"},
    {"ExpPropertyEmptyValue", [](auto& x) { std::get<2>(x.properties[0]) = ""; }, "empty value"},
    {"ExpPropertyEqualsInValue", [](auto& x) { std::get<2>(x.properties[0]) = "a = b"; }, "' = '"},
    {"ExpPropertyNotANumber", [](auto& x) { std::get<2>(x.properties[0]) = "0,2"; },
     "'0,2' is not a C-locale number"},
    {"ExpPropertyEnumMissing",
     [](auto& x) {
       x.properties[0] = {"noise", "ENUM", "0"};
     },
     "experiment property 'noise': no enum of that name"},
    {"EnumNamedLikeItsColumn",
     [](auto& x) {
       x.enums.push_back({"name", {"a"}});
     },
     "enum 'name': name is a column of the enums table"},
    {"EnumTwice",
     [](auto& x) {
       x.enums.push_back({"Outcome", {"a"}});
     },
     "enum 'Outcome': declared twice"},
    {"EnumValueBar", [](auto& x) { x.enums[0].values[1] = "time|out"; }, "contains '|'"},
    {"EnumValueRepeats", [](auto& x) { x.enums[0].values[1] = "reached"; }, "repeats"},
    {"EnumNoValues", [](auto& x) { x.enums[0].values.clear(); }, "no values"},
    {"PlannerEmptyName", [](auto& x) { planner(x).name = ""; }, "planner '': empty"},
    {"PlannerNameLineBreak", [](auto& x) { planner(x).name = "a\nb"; }, "line break"},
    {"PlannerTwice", [](auto& x) { x.planners.push_back(x.planners[0]); },
     "planner 'hybrid': appears twice"},
    {"CommonEmptyKey", [](auto& x) { planner(x).common[0].first = ""; }, "common property"},
    {"PropertyEmptyName", [](auto& x) { planner(x).runProperties[0].name = ""; },
     "property '': empty name"},
    {"PropertySemicolon", [](auto& x) { planner(x).runProperties[0].name = "a;b"; },
     "letters, digits and '_'"},
    {"PropertyNewline", [](auto& x) { planner(x).runProperties[0].name = "a\nb"; },
     "letters, digits and '_'"},
    {"PropertyDoubleSpace", [](auto& x) { planner(x).runProperties[0].name = "path  length"; },
     "single spaces"},
    {"PropertyKeyword", [](auto& x) { planner(x).runProperties[0].name = "order"; }, "SQL keyword"},
    {"PropertyRunsColumn", [](auto& x) { planner(x).runProperties[0].name = "plannerid"; },
     "column of the runs table"},
    {"PropertyBadType", [](auto& x) { planner(x).runProperties[0].type = "bool"; },
     "unknown type 'bool'"},
    {"PropertyTwiceCaseBlind", [](auto& x) { planner(x).runProperties[0].name = "Time"; },
     "property 'time': declared twice"},
    {"PropertyEnumMissing", [](auto& x) { planner(x).runProperties[1].name = "result"; },
     "property 'result': no enum of that name"},
    {"PropertyTypeDiffersAcrossPlanners",
     [](auto& x) {
       x.planners.push_back(x.planners[0]);
       x.planners[1].name = "switching";
       x.planners[1].runProperties[2].type = "INTEGER";
     },
     "another planner has column 'time' of type REAL"},
    {"RunTooFewValues", [](auto& x) { planner(x).runs[0].pop_back(); },
     "run 0: 2 values for 3 properties"},
    {"ValueSemicolon", [](auto& x) { value(x, 2) = "1;2"; }, "contains ';'"},
    {"ValueNewline", [](auto& x) { value(x, 2) = "1\n"; }, "line break"},
    {"BooleanTwo", [](auto& x) { value(x, 0) = "2"; }, "BOOLEAN must be 0 or 1"},
    {"IntegerFraction",
     [](auto& x) {
       planner(x).runProperties[2].type = "INTEGER";
       value(x, 2) = "1.5";
     },
     "'1.5' is not an integer"},
    {"RealText", [](auto& x) { value(x, 2) = "fast"; }, "'fast' is not a C-locale number"},
    {"RealDecimalComma", [](auto& x) { value(x, 2) = "1,5"; }, "not a C-locale number"},
    {"RealMinusInf", [](auto& x) { value(x, 2) = "-inf"; }, "keeps -inf as text"},
    {"EnumIndexOutOfRange", [](auto& x) { value(x, 1) = "2"; },
     "'2' is neither an index nor a value of enum 'outcome'"},
    {"EnumUnknownName", [](auto& x) { value(x, 1) = "crashed"; }, "neither an index nor a value"},
};

INSTANTIATE_TEST_SUITE_P(Each, OmplLogValidation, ::testing::ValuesIn(kBadLogs),
                         [](const auto& info) { return std::string(info.param.label); });

TEST(OmplLog, AcceptsWhatTheParserReadsBack) {
  OmplLogExperiment x = tiny();
  value(x, 2) = "nan";  // the parser stores nan and inf as NULL
  EXPECT_NO_THROW(formatOmplLog(x));
  value(x, 2) = "inf";
  value(x, 1) = "0";  // an index
  EXPECT_NO_THROW(formatOmplLog(x));
}

// --- the real parser -------------------------------------------------------------------------

constexpr const char* kParser = "/usr/bin/ompl_benchmark_statistics";
constexpr const char* kSqlite = "/usr/bin/sqlite3";

class OmplLogParsed : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kParser) || !fs::exists(kSqlite))
      GTEST_SKIP() << kParser << " (package ompl-demos) or " << kSqlite << " missing";
    dir_ = hb::testing::tempDir("ompl_log");
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  // Writes the log, runs the parser on it; true when the parser succeeded.
  bool parse(const OmplLogExperiment& x) {
    std::ofstream(dir_ / "suite.log") << formatOmplLog(x);
    const std::string cmd = command({"/usr/bin/python3", kParser, path("suite.log"), "-d",
                                     path("suite.db"), ">", path("parser.out"), "2>&1"});
    return std::system(cmd.c_str()) == 0;
  }

  // The rows of a query as the sqlite3 CLI prints them ('|' between columns, NULL as "").
  std::string query(const std::string& sql) {
    std::ofstream(dir_ / "query.sql") << sql << ";\n";
    const std::string cmd = command({kSqlite, "-batch", path("suite.db"), "<", path("query.sql"),
                                     ">", path("query.out"), "2>&1"});
    EXPECT_EQ(std::system(cmd.c_str()), 0) << sql;
    return hb::testing::readFile(dir_ / "query.out");
  }

  std::string path(const char* file) const { return (dir_ / file).string(); }
  // mkdtemp's directory names need no shell quoting.
  static std::string command(std::initializer_list<std::string> words) {
    std::string cmd;
    for (const std::string& w : words) {
      cmd += w;
      cmd += ' ';
    }
    return cmd;
  }

  fs::path dir_;
};

// Two contenders, a controller and an OMPL planner, with 3 and 2 trials. "solved" and "time"
// are OMPL's names for success and time: the parser's views (bestPlannerConfigs) read them.
OmplLogExperiment twoContenders() {
  OmplLogExperiment x;
  x.name = "paper_ex52";
  x.host = "ci";
  x.startTime = "2026-12-16 05:00:00";
  x.setup = "hybridbench suite\nmap environments/maps/paper_ex52.yaml\n";
  x.cpuInfo = "2 cores";
  x.seed = 18446744073709551615ull;  // the largest uint64: kept as text, not as an SQL integer
  x.timeLimit = 20;
  x.totalTime = 1.5;
  x.runsPerPlanner = 3;
  x.properties = {{"trials per eps", "INTEGER", "58"}};
  x.enums = {{"outcome", {"reached", "collision", "timeout"}}};
  const std::vector<OmplLogProperty> props = {
      {"solved", "BOOLEAN"}, {"outcome", "ENUM"}, {"time", "REAL"},       {"jumps", "INTEGER"},
      {"eps", "REAL"},       {"noise", "STRING"}, {"path length", "REAL"}};
  x.planners = {{"hybrid",
                 {{"mu", "1.1"}, {"lambda", "0.09"}},
                 props,
                 {{"1", "reached", "4.9", "1", "0.01", "uniform", "5.25"},
                  {"1", "0", "4.6", "0", "0.01", "binary", ""},
                  {"0", "timeout", "20", "3", "0.02", "1e-3", "7"}}},
                {"ompl:RRTConnect replan 0.5 s",
                 {},
                 props,
                 {{"0", "collision", "2.5", "", "0.01", "uniform", "2"},
                  {"1", "0", "3.25", "", "0.01", "uniform", "3.5"}}}};
  return x;
}

TEST_F(OmplLogParsed, OneRunsRowPerTrialAndTheValuesReadBack) {
  ASSERT_TRUE(parse(twoContenders()));
  EXPECT_EQ(query("SELECT COUNT(*) FROM runs"), "5\n");
  // Planner names survive whole, with ':' and spaces.
  EXPECT_EQ(query("SELECT p.name, COUNT(*) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id"
                  " GROUP BY p.id ORDER BY p.id"),
            "hybrid|3\nompl:RRTConnect replan 0.5 s|2\n");
  // The space in "path length" became '_'; "" became NULL; enum names became indices.
  EXPECT_EQ(query("SELECT plannerid, solved, outcome, time, jumps, eps, noise, path_length,"
                  " typeof(path_length) FROM runs ORDER BY id"),
            "1|1|0|4.9|1|0.01|uniform|5.25|real\n"
            "1|1|0|4.6|0|0.01|binary||null\n"
            "1|0|2|20.0|3|0.02|0.001|7.0|real\n"
            "2|0|1|2.5||0.01|uniform|2.0|real\n"
            "2|1|0|3.25||0.01|uniform|3.5|real\n");
  EXPECT_EQ(query("SELECT COUNT(*) FROM runs WHERE jumps IS NULL"), "2\n");
}

TEST_F(OmplLogParsed, StringColumnsHaveNumericAffinity) {
  // A STRING column is declared "STRING", which SQLite gives NUMERIC affinity: "1e-3" is stored
  // as the number 0.001, "uniform" as text. Write noise levels as REAL, names as STRING.
  ASSERT_TRUE(parse(twoContenders()));
  EXPECT_EQ(query("SELECT typeof(noise) FROM runs ORDER BY id"), "text\ntext\nreal\ntext\ntext\n");
}

TEST_F(OmplLogParsed, EnumsExperimentAndPlannerSettingsAreStored) {
  ASSERT_TRUE(parse(twoContenders()));
  EXPECT_EQ(query("SELECT name, value, description FROM enums ORDER BY value"),
            "outcome|0|reached\noutcome|1|collision\noutcome|2|timeout\n");
  // No version line: the parser records "OMPL 0.0.0". "trials per eps" loses its spaces.
  EXPECT_EQ(query("SELECT name, hostname, seed, runcount, timelimit, totaltime, version,"
                  " trialspereps, cpuinfo FROM experiments"),
            "paper_ex52|ci|18446744073709551615|3|20.0|1.5|OMPL 0.0.0|58|2 cores\n\n");
  // Settings are the raw common lines, each with its line break, then ';'.
  EXPECT_EQ(query("SELECT settings FROM plannerConfigs ORDER BY id"),
            "mu = 1.1\n;lambda = 0.09\n;\n\n");
}

TEST_F(OmplLogParsed, TheParsersViewsRankContendersBySolvedAndTime) {
  ASSERT_TRUE(parse(twoContenders()));
  // hybrid: solved 2/3, mean time (4.9 + 4.6 + 20) / 3 = 9.8333; RRTConnect: 1/2, 2.875.
  EXPECT_EQ(query("SELECT plannerid, round(avg_solved, 4), round(avg_total_time, 4)"
                  " FROM bestPlannerConfigs"),
            "1|0.6667|9.8333\n2|0.5|2.875\n");
}

}  // namespace
}  // namespace hb
