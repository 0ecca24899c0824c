// Helpers of the tests that drive the `hybridbench` executable (HB_BINARY): run it with stdout
// and stderr captured together, and read a file it wrote.
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <vector>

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

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace hb::testing
