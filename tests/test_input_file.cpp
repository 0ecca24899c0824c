// readInputFile, the one reader of every file the program is given: regular files only, within
// the limit, never blocking, also through a symlink, and a file that grows while it is read.
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/input_file.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

namespace fs = std::filesystem;
using hb::testing::tempDir;

std::string reason(const std::string& path, std::size_t maxBytes = 1000) {
  try {
    readInputFile(path, maxBytes);
  } catch (const InputFileError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": " + e.reason());
    return e.reason();
  }
  return "accepted";
}

TEST(InputFile, ReadsARegularFileExactlyAndUpToItsLimit) {
  const fs::path d = tempDir("input_file");
  const std::string bytes("a\0b\r\n\xff", 6);
  std::ofstream(d / "f", std::ios::binary) << bytes;
  EXPECT_EQ(readInputFile((d / "f").string(), 6), bytes);
  EXPECT_EQ(reason((d / "f").string(), 5), "larger than 5 bytes (the limit for this file)");
  std::ofstream(d / "empty", std::ios::binary).flush();
  EXPECT_EQ(readInputFile((d / "empty").string(), 0), "");
  fs::remove_all(d);
}

TEST(InputFile, RefusesEverythingButRegularFilesWithoutBlocking) {
  const fs::path d = tempDir("input_file");
  ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0600), 0);
  fs::create_symlink(d / "fifo", d / "link_to_fifo");
  EXPECT_EQ(reason((d / "fifo").string()), "not a regular file (a FIFO)");
  EXPECT_EQ(reason((d / "link_to_fifo").string()), "not a regular file (a FIFO)");
  EXPECT_EQ(reason(d.string()), "not a regular file (a directory)");
  EXPECT_EQ(reason("/dev/zero"), "not a regular file (a character device)");
  // A Unix socket cannot be opened at all: refused, not waited on.
  const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(s, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  const std::string sock = (d / "sock").string();
  std::strncpy(addr.sun_path, sock.c_str(), sizeof addr.sun_path - 1);
  ASSERT_EQ(::bind(s, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), 0);
  EXPECT_EQ(reason(sock).rfind("cannot open", 0), 0u) << reason(sock);
  ::close(s);
  fs::remove_all(d);
}

TEST(InputFile, RefusesMissingPathsAndTheEmptyPath) {
  EXPECT_EQ(reason("/nonexistent/hb"), "cannot open: No such file or directory");
  fs::create_directories(tempDir("input_file"));
  fs::create_symlink("/nonexistent/hb", tempDir("input_file") / "dangling");
  EXPECT_EQ(reason((tempDir("input_file") / "dangling").string()),
            "cannot open: No such file or directory");
  EXPECT_EQ(reason(""), "empty path");
  fs::remove_all(tempDir("input_file"));
}

TEST(InputFile, AFileThatClaimsNoSizeIsStillBoundedByWhatIsRead) {
  // /proc files report size 0 and have content: the limit holds on the bytes read.
  EXPECT_NE(readInputFile("/proc/self/status", 1 << 20).find("Pid:"), std::string::npos);
  EXPECT_EQ(reason("/proc/self/status", 10), "larger than 10 bytes (the limit for this file)");
}

TEST(InputFile, IsRegularFileFollowsSymlinks) {
  const fs::path d = tempDir("input_file");
  std::ofstream(d / "f") << "x";
  fs::create_symlink(d / "f", d / "l");
  EXPECT_TRUE(isRegularFile((d / "l").string()));
  EXPECT_FALSE(isRegularFile(d.string()));
  EXPECT_FALSE(isRegularFile((d / "missing").string()));
  fs::remove_all(d);
}

}  // namespace
}  // namespace hb
