// OmplLogExperiment and formatOmplLog: one experiment written in OMPL's benchmark log format, in
// which every contender (OMPL planners and feedback controllers alike) is a "planner" with one
// run per trial, so that Debian's `ompl_benchmark_statistics LOG -d DB` turns it into an SQLite
// database (one `runs` row per trial) for Planner Arena and other OMPL tools. Times are seconds,
// memory megabytes; numbers are written in the C locale whatever the global locale. Values are
// strings that the caller formats (formatOmplReal helps); the formatter validates them against
// what the parser (`readBenchmarkLog` in /usr/bin/ompl_benchmark_statistics) can read back.
#pragma once

#include <cstdint>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace hb {

// Column types of the parser: BOOLEAN (0/1) | INTEGER | REAL | ENUM (an index into the OmplLogEnum
// of the same name, or one of its value names) | STRING. In the database all but REAL and
// INTEGER get SQLite's NUMERIC affinity: a STRING value such as "1e-3" is stored as a number.
struct OmplLogProperty {
  std::string name;  // words of [A-Za-z0-9_] separated by single spaces; spaces become '_'
  std::string type;
};

struct OmplLogPlanner {
  std::string name;  // kept verbatim by the parser (spaces and ':' survive)
  std::vector<std::pair<std::string, std::string>> common;  // written "key = value"
  std::vector<OmplLogProperty> runProperties;
  std::vector<std::vector<std::string>> runs;  // one value per property; "" = NULL
};

struct OmplLogEnum {
  std::string name;  // the column of the ENUM properties using it (their name, spaces as '_')
  std::vector<std::string> values;  // value i is stored as index i
};

struct OmplLogExperiment {
  std::string name;            // one word: the parser keeps only the last one
  std::string version;         // "<library> <x.y.z>", e.g. "OMPL 1.6.0"; "" = no version line
  std::string host;            // one word
  std::string startTime;       // YYYY-MM-DD HH:MM:SS
  std::string setup, cpuInfo;  // free text
  std::uint64_t seed = 0;
  double timeLimit = 0.0, memoryLimit = 0.0, totalTime = 0.0;
  int runsPerPlanner = 0;
  std::vector<std::tuple<std::string, std::string, std::string>> properties;  // name, TYPE, value
  std::vector<OmplLogEnum> enums;
  std::vector<OmplLogPlanner> planners;
};

// The log text. Throws std::invalid_argument, naming the item and the reason, for anything the
// parser would misread or reject.
std::string formatOmplLog(const OmplLogExperiment& experiment);

// A REAL value in the C locale, shortest round-trip form; "" (NULL) when not finite, because the
// parser turns "nan" and "inf" into NULL but keeps "-inf" as text.
std::string formatOmplReal(double v);

}  // namespace hb
