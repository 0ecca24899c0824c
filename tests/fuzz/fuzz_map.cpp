// libFuzzer harness: the map loader with the validation `hybridbench check-env` does before its
// report - parseEnvironment (YAML shape, fields, polygon geometry), buildMapFields (the FCL
// distance fields, the single-barrier V's critical points, the blocking blades at each saddle)
// and checkFreeSpace (target and starts outside the obstacles). The hybrid construction's trap
// search (checkHybridConstruction: the critical points of both V_q and the meeting supports) runs
// too; see tests/fuzz/README.md for its cost per input.
//
// A refusal is a FileError or UsageError (the one-line `FILE:LINE: FIELD: reason` of check-env,
// exit 2). Any other exception escapes and libFuzzer reports it: check-env would print it as a
// raw "hybridbench: error: ..." with exit 1, which the project's standards forbid for any input.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/errors.hpp"
#include "environments/environment_loader.hpp"
#include "environments/obstacle_field.hpp"
#include "experiment/env_problem.hpp"
#include "tests/fuzz/fuzz_seeds.hpp"

// A coarse critical-point search (see hb::setCriticalSearchSeeds): the same code as the real one,
// milliseconds instead of seconds per map under the sanitizers.
namespace {
bool verbose = false;  // HB_FUZZ_VERBOSE=1: one line per accepted map (what the search found)
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* v = std::getenv("HB_FUZZ_VERBOSE");
  verbose = v && std::string(v) == "1";
  hb::setCriticalSearchSeeds(hb::kFuzzGridPerAxis, hb::kFuzzRandomSeeds);
  return 0;
}

// A `dimension: 3` map: the loader's 3-D validation (shapes, rotations, mesh
// files, which do not exist in the sandbox and are refused) and the FCL field at the target and
// the starts. The 3-D critical-point search is left out: seconds per map, not milliseconds.
static void fuzz3d(const hb::EnvironmentSpec& env) {
  const hb::ObstacleField field(env.solids, env.vehicleRadius);
  double d = field.clearance(env.target).distance;
  for (const hb::NamedStart& s : env.starts) d = std::min(d, field.clearance(s.position).distance);
  if (verbose) std::fprintf(stderr, "fuzz_map: 3-D %s: least clearance %g\n", env.name.c_str(), d);
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const hb::EnvironmentSpec env = hb::parseEnvironment(text, "fuzz.yaml");
    if (env.dimension() == 3) {
      fuzz3d(env);
      return 0;
    }
    const hb::MapFields fields = hb::buildMapFields(env);
    hb::checkFreeSpace(env, fields);
    const hb::HybridValidity h = hb::checkHybridConstruction(env, fields);
    if (verbose)
      std::fprintf(stderr, "fuzz_map: %s: %zu critical point(s), %zu blade pair(s), hybrid %s\n",
                   env.name.c_str(), fields.singleBarrierCritical.size(), fields.wedges[0].size(),
                   h.valid ? "valid" : "refused");
  } catch (const hb::FileError&) {
  } catch (const hb::UsageError&) {
  }
  return 0;
}
