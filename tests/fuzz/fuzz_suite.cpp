// libFuzzer harness: the suite loader and planner, as `hybridbench run` uses them before its
// first trial - parseSuite (YAML shape, fields, names, grids of contenders) and planSuite (loads
// every map the suite names, builds each contender's Problem, expands the start sets, checks
// every start). Nothing is run or written.
//
// The input is the suite file's text, parsed as if it were bench/suites/fuzz.yaml of the source
// tree, so `file: ../../environments/maps/paper_ex52.yaml` (the shipped suites' form) and
// `../../tests/maps/...` resolve to the shipped maps; those are only read.
//
// A refusal is a FileError or UsageError (one line, exit 2 in `run`); anything else escapes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/errors.hpp"
#include "environments/yaml_fields.hpp"
#include "experiment/env_problem.hpp"
#include "suite/suite_plan.hpp"
#include "tests/fuzz/fuzz_seeds.hpp"

#ifndef HB_SOURCE_DIR
#error "HB_SOURCE_DIR must name the source tree"
#endif

// A coarse critical-point search (see hb::setCriticalSearchSeeds): the same code as the real one,
// milliseconds instead of seconds per map under the sanitizers.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  hb::setCriticalSearchSeeds(hb::kFuzzGridPerAxis, hb::kFuzzRandomSeeds);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string file = std::string(HB_SOURCE_DIR) + "/bench/suites/fuzz.yaml";
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const hb::SuiteSpec spec = hb::parseSuite(text, file);
    const hb::SuitePlan plan = hb::planSuite(spec);
  } catch (const hb::FileError&) {
  } catch (const hb::UsageError&) {
  }
  return 0;
}
