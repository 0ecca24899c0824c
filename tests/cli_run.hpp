// Helpers of the tests that drive the `hybridbench` executable (HB_BINARY): run it with stdout
// and stderr captured together, and read a file it wrote.
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

namespace hb::testing {

struct CliRun {
  int code;
  std::string out;  // stdout and stderr
};

inline CliRun run(const std::string& args) {
  const std::string cmd = std::string(HB_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = pclose(p);
  return {WEXITSTATUS(status), out};
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace hb::testing
