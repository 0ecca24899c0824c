// readTextFile, the one way map and suite files are read: only regular files, at most maxBytes,
// every refusal a one-line FileError naming the path. A suite's `file: /dev/stdin` (or a FIFO)
// used to block in open(), and `file: /dev/zero` to grow without bound.
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "environments/yaml_fields.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

namespace fs = std::filesystem;
using hb::testing::tempDir;

std::string refusal(const std::string& path, std::size_t maxBytes = kMaxFileBytes) {
  try {
    readTextFile(path, maxBytes);
  } catch (const FileError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.field(), "(file)");
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    return e.reason();
  }
  return "accepted";
}

TEST(ReadTextFile, ReadsBytesExactly) {
  const fs::path d = tempDir("yaml_fields");
  const std::string bytes("a: 1\n\0b\r\n\xff", 10);
  std::ofstream(d / "f.yaml", std::ios::binary) << bytes;
  EXPECT_EQ(readTextFile((d / "f.yaml").string()), bytes);
  fs::remove_all(d);
}

TEST(ReadTextFile, RefusesMissingFile) {
  EXPECT_NE(refusal("/nonexistent/hb.yaml").find("cannot open"), std::string::npos);
}

TEST(ReadTextFile, RefusesDirectoriesDevicesAndFifosWithoutBlocking) {
  const fs::path d = tempDir("yaml_fields");
  ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0600), 0);
  // a blocking open() would wait here for a writer
  EXPECT_EQ(refusal((d / "fifo").string()), "not a regular file (a FIFO)");
  EXPECT_EQ(refusal(d.string()), "not a regular file (a directory)");
  // would never reach end of file
  EXPECT_EQ(refusal("/dev/zero"), "not a regular file (a character device)");
  EXPECT_EQ(refusal("/dev/null"), "not a regular file (a character device)");
  fs::remove_all(d);
}

TEST(ReadTextFile, RefusesFilesOverTheLimit) {
  const fs::path d = tempDir("yaml_fields");
  std::ofstream(d / "limit.yaml", std::ios::binary) << std::string(1000, '#');
  EXPECT_EQ(readTextFile((d / "limit.yaml").string(), 1000).size(), 1000u);
  EXPECT_NE(refusal((d / "limit.yaml").string(), 999).find("larger than 999 bytes"),
            std::string::npos);
  fs::remove_all(d);
}

}  // namespace
}  // namespace hb
