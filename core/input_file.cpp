// readInputFile (see input_file.hpp): open non-blocking, fstat, then read in chunks.
#include "core/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/errors.hpp"

namespace hb {
namespace {

const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

// Closes the descriptor on every path out of readInputFile.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

std::string tooLarge(std::size_t maxBytes) {
  return "larger than " + std::to_string(maxBytes) + " bytes (the limit for this file)";
}

}  // namespace

InputFileError::InputFileError(const std::string& path, std::string reason)
    : std::runtime_error(path + ": " + reason), reason_(std::move(reason)) {}

std::string readInputFile(const std::string& path, std::size_t maxBytes) {
  if (path.empty()) throw InputFileError(path, "empty path");
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer. O_NOCTTY: a
  // terminal device must not become the controlling terminal.
  const Descriptor d{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC)};
  if (d.fd < 0) throw InputFileError(path, std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(d.fd, &st) != 0)
    throw InputFileError(path, std::string("cannot stat: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode))
    throw InputFileError(path, std::string("not a regular file (") + kindOf(st.st_mode) + ")");
  if (static_cast<unsigned long long>(st.st_size) > maxBytes)
    throw InputFileError(path, tooLarge(maxBytes));
  // The size is a hint only (the file may grow while it is read): the limit is checked on what
  // is read.
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char chunk[1 << 16];
  for (;;) {
    const ssize_t n = ::read(d.fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputFileError(path, std::string("read error: ") + std::strerror(errno));
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > maxBytes)
      throw InputFileError(path, tooLarge(maxBytes));
    text.append(chunk, static_cast<std::size_t>(n));
  }
  return text;
}

std::string readInputFileOrRefuse(const std::filesystem::path& path, std::size_t maxBytes) {
  try {
    return readInputFile(path.string(), maxBytes);
  } catch (const InputFileError& e) {
    throw UsageError(e.what());
  }
}

bool isRegularFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

}  // namespace hb
