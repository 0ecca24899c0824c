// readTextFile, the one way map and suite files are read: only regular files, at most
// kMaxTextFileBytes, every refusal a one-line FileError naming the path. A suite's
// `file: /dev/zero` used to grow without bound and `file: /dev/stdin` (or a FIFO) to block.
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "environments/yaml_fields.hpp"

namespace hb {
namespace {

namespace fs = std::filesystem;

fs::path tempDir() {
  const fs::path d =
      fs::temp_directory_path() / ("hb_test_yaml_fields_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string refusal(const std::string& path) {
  try {
    readTextFile(path);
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
  const fs::path d = tempDir();
  const std::string bytes("a: 1\n\0b\r\n\xff", 10);
  std::ofstream(d / "f.yaml", std::ios::binary) << bytes;
  EXPECT_EQ(readTextFile((d / "f.yaml").string()), bytes);
  fs::remove_all(d);
}

TEST(ReadTextFile, RefusesMissingFile) {
  EXPECT_NE(refusal("/nonexistent/hb.yaml").find("cannot open"), std::string::npos);
}

TEST(ReadTextFile, RefusesDirectoriesDevicesAndFifosWithoutBlocking) {
  const fs::path d = tempDir();
  ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0600), 0);
  EXPECT_EQ(refusal((d / "fifo").string()), "not a regular file");  // open() would block here
  EXPECT_EQ(refusal(d.string()), "not a regular file");
  EXPECT_EQ(refusal("/dev/zero"), "not a regular file");  // would never reach end of file
  EXPECT_EQ(refusal("/dev/null"), "not a regular file");
  fs::remove_all(d);
}

TEST(ReadTextFile, RefusesFilesOverTheLimit) {
  const fs::path d = tempDir();
  {
    std::ofstream out(d / "limit.yaml", std::ios::binary);
    out << std::string(kMaxTextFileBytes, '#');
  }
  EXPECT_EQ(readTextFile((d / "limit.yaml").string()).size(), kMaxTextFileBytes);
  {
    std::ofstream out(d / "big.yaml", std::ios::binary);
    out << std::string(kMaxTextFileBytes + 1, '#');
  }
  EXPECT_EQ(refusal((d / "big.yaml").string()), "larger than 4 MiB");
  fs::remove_all(d);
}

}  // namespace
}  // namespace hb
