// The worst YAML inputs of each kind, up to the 16 MiB file limit, as a map (`check-env`) and as a
// suite (`run`): each is refused in one line with exit 2, nothing is written, and in the Release
// build the refusal peaks under 100 MB (environments/README.md, "Limits"). Before the checks of
// parseYaml, 16 MiB of '[' took 3.9 GB and 15 s, a 16 MiB list of numbers 2 GB.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "environments/yaml_fields.hpp"
#include "sanitizer_build.hpp"
#include "tests/test_support.hpp"
#include "yaml_inputs.hpp"

namespace hb {
namespace {

namespace fs = std::filesystem;

// Under the sanitizers the inputs are 1 MiB (the same code paths; memory is not measured there).
const std::size_t kBytes = testing::sweepSize<std::size_t>(kMaxFileBytes, 1u << 20);
constexpr long kPeakLimitKb = 100 * 1024;

// `unit` repeated until the text is `bytes` long (cut at a whole unit).
std::string fill(const std::string& head, const std::string& unit, std::size_t bytes) {
  std::string s = head;
  s.reserve(bytes);
  while (s.size() + unit.size() <= bytes) s += unit;
  return s;
}

std::string indentedMaps(std::size_t bytes) {
  std::string s;
  for (std::size_t depth = 0; s.size() + depth + 3 <= bytes && depth < 4000; ++depth)
    s += std::string(depth, ' ') + "a:\n";
  return s;
}

// Just under the node limit: accepted by the YAML checks, refused by the loader after the tree
// was built, the most memory a refusal takes.
std::string keysUnderTheNodeLimit() {
  std::string s;
  for (std::size_t k = 0; 2 * k + 2 < kMaxYamlNodes; ++k) s += "k" + std::to_string(k) + ": 1\n";
  return s;
}

struct WorstInput {
  const char* kind;
  std::function<std::string()> text;
  const char* reason;  // part of the one-line refusal
};

const std::vector<WorstInput>& worstInputs() {
  static const std::vector<WorstInput> inputs = {
      {"open brackets", [] { return std::string(kBytes, '['); }, "'[' and '{' in one file"},
      {"open braces", [] { return std::string(kBytes, '{'); }, "'[' and '{' in one file"},
      {"nested block lists", [] { return fill("", "- ", kBytes); }, "nested deeper than 64"},
      {"nested block maps", [] { return indentedMaps(kBytes); }, "nested deeper than 64"},
      {"flow list of numbers", [] { return fill("x: [", "1,", kBytes); }, "values, lists and maps"},
      {"block list of numbers", [] { return fill("x:\n", "- 1\n", kBytes); },
       "values, lists and maps"},
      {"alias chain", [] { return testing::aliasChain(9); }, "aliases counted in full"},
      {"one long value", [] { return fill("name: ", "x", kBytes); }, "a value longer than"},
      {"one long folded value", [] { return fill("name: x\n", "  xxxxxxxxxxxxxxxx\n", kBytes); },
       "a value longer than"},
      {"control bytes", [] { return std::string(kBytes, '\0'); }, "control character 0x00"},
      {"CR line ends", [] { return fill("", "x: 1\r", kBytes); }, "CR alone"},
      {"keys under the node limit", keysUnderTheNodeLimit, "unknown key"},
      {"comments only", [] { return fill("", "# a comment\n", kBytes); }, "(root): must be a map"},
  };
  return inputs;
}

class InputLimits : public ::testing::TestWithParam<std::size_t> {
 protected:
  void SetUp() override {
    dir_ = hb::testing::tempDir("input_limits", std::to_string(GetParam()));
    file_ = dir_ / "input.yaml";
    const std::string text = worstInputs()[GetParam()].text();
    ASSERT_LE(text.size(), kMaxFileBytes);
    std::ofstream(file_, std::ios::binary) << text;
  }
  void TearDown() override { fs::remove_all(dir_); }

  void expectRefusal(const testing::MeasuredRun& r, const std::string& command) {
    const WorstInput& w = worstInputs()[GetParam()];
    EXPECT_EQ(r.code, 2) << w.kind << ": " << r.out;
    EXPECT_EQ(r.out.rfind("hybridbench " + command + ": error: " + file_.string() + ":", 0), 0u)
        << w.kind << ": " << r.out;
    EXPECT_NE(r.out.find(w.reason), std::string::npos) << w.kind << ": " << r.out;
    EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << w.kind << ": " << r.out;
    if (!testing::kSanitizeBuild) {
      EXPECT_LT(r.peakKb, kPeakLimitKb) << w.kind;
    }
    std::printf("%s (%s): peak %ld KiB\n", w.kind, command.c_str(), r.peakKb);
  }

  fs::path dir_, file_;
};

TEST_P(InputLimits, AsAMapIsRefusedInOneLineWithBoundedMemory) {
  expectRefusal(testing::runMeasured({"check-env", file_.string()}), "check-env");
}

TEST_P(InputLimits, AsASuiteIsRefusedInOneLineWithBoundedMemoryAndNothingWritten) {
  const fs::path out = dir_ / "out";
  expectRefusal(testing::runMeasured({"run", file_.string(), "--out", out.string()}), "run");
  EXPECT_FALSE(fs::exists(out));
}

INSTANTIATE_TEST_SUITE_P(Worst, InputLimits, ::testing::Range<std::size_t>(0, 13));

TEST(InputLimitsCatalogue, EveryKindIsInstantiated) {
  EXPECT_EQ(worstInputs().size(), 13u);
}

}  // namespace
}  // namespace hb
