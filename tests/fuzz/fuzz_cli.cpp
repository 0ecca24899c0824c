// libFuzzer harness: the command-line parser and each command's validation, through the same
// entry point as the executable (hb::runCli with the suite commands, as bench/cli/main.cpp).
//
// The input is an argument list, one argument per line ('\n'; a final newline ends the last
// one); argv[0] is "hybridbench". Commands run in validate-only mode (hb::setValidateOnly): each
// stops where its inputs are checked, before it computes, writes or spawns anything (no trial,
// sweep, planner run, plot or result file), so an input costs what a refusal costs. The harness
// works in a throwaway directory that holds copies of the shipped maps and suites under their
// source-tree paths (environments/maps, tests/maps, bench/suites, tests/suites), so the corpus's
// `--env environments/maps/paper_ex52.yaml` and `run bench/suites/smoke.yaml` load real files.
// Inputs with an argument that could name a path outside it (one that starts with '/', holds
// "=/" or "..") are skipped: the only write before validation ends (merge creates --out first)
// then stays inside, and whatever a command leaves there is removed after each input.
//
// Exit codes 0 (validated), 2 (usage error) and 3 are expected. Exit code 1 means a raw
// exception text reached the user ("hybridbench: error: ..."): with HB_FUZZ_STRICT=1 in the
// environment the harness aborts on it so libFuzzer saves the input.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "bench/cli/suite_commands.hpp"
#include "experiment/env_problem.hpp"
#include "tests/fuzz/fuzz_seeds.hpp"

#ifndef HB_SOURCE_DIR
#error "HB_SOURCE_DIR must name the source tree"
#endif

namespace {

namespace fs = std::filesystem;

std::set<fs::path> keep;  // the copies made at start-up; everything else is removed per input
bool strict = false;

void makeSandbox() {
  std::string tmpl = (fs::temp_directory_path() / "hb_fuzz_cli.XXXXXX").string();
  if (!mkdtemp(tmpl.data())) {
    std::perror("fuzz_cli: mkdtemp");
    std::abort();
  }
  const fs::path src(HB_SOURCE_DIR), dir(tmpl);
  for (const char* sub : {"environments/maps", "tests/maps", "bench/suites", "tests/suites"}) {
    if (!fs::is_directory(src / sub)) continue;
    fs::create_directories(dir / sub);
    fs::copy(src / sub, dir / sub, fs::copy_options::recursive);
  }
  fs::current_path(dir);
  for (const auto& e : fs::directory_iterator(dir)) keep.insert(e.path().filename());
  std::fprintf(stderr, "fuzz_cli: working in %s\n", dir.c_str());
}

// Removes what a command created in the sandbox (top-level entries only; the copies stay).
void cleanSandbox() {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::current_path(), ec))
    if (!keep.count(e.path().filename())) fs::remove_all(e.path(), ec);
}

bool mayLeaveSandbox(const std::string& arg) {
  return arg.rfind('/', 0) == 0 || arg.find("=/") != std::string::npos ||
         arg.find("..") != std::string::npos;
}

std::vector<std::string> splitArgs(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args{"hybridbench"};
  std::string cur;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') {
      args.push_back(cur);
      cur.clear();
    } else {
      cur += static_cast<char>(data[i]);
    }
  }
  if (!cur.empty()) args.push_back(cur);
  return args;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  makeSandbox();
  hb::setValidateOnly(true);
  hb::setCriticalSearchSeeds(hb::kFuzzGridPerAxis, hb::kFuzzRandomSeeds);
  const char* s = std::getenv("HB_FUZZ_STRICT");
  strict = s && std::string(s) == "1";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args = splitArgs(data, size);
  for (std::size_t i = 1; i < args.size(); ++i)
    if (mayLeaveSandbox(args[i])) return -1;  // -1: not added to the corpus
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = hb::runCli(static_cast<int>(args.size()), argv.data(), hb::suiteCommands());
  cleanSandbox();
  if (strict && rc != 0 && rc != 2 && rc != 3) {
    std::fprintf(stderr, "fuzz_cli: exit code %d (a raw error reached the user)\n", rc);
    std::abort();
  }
  return 0;
}
