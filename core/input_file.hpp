// The one way the program reads a file it is given (maps, suites, meshes, journals, result
// files): only a regular file, at most `maxBytes`, and never blocking. The path is opened with
// O_NONBLOCK and checked with fstat on the open descriptor, so a FIFO, a device, a socket or a
// directory is refused without waiting for a writer, and a file swapped after a check cannot slip
// in (the check and the read see the same file). Reading stops past the limit, so an endless or
// huge input is refused without being held.
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace hb {

// Why a file was not read: `reason()` says it in a few words ("not a regular file (a FIFO)",
// "larger than N bytes ...", "cannot open: No such file or directory"); what() is
// "PATH: reason".
class InputFileError : public std::runtime_error {
 public:
  InputFileError(const std::string& path, std::string reason);
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

// The whole content of the regular file at `path`, of at most maxBytes bytes; InputFileError
// otherwise.
std::string readInputFile(const std::string& path, std::size_t maxBytes);

// The same, a refusal as a UsageError ("PATH: reason", exit 2): for the files a command is given
// or finds in a result directory.
std::string readInputFileOrRefuse(const std::filesystem::path& path, std::size_t maxBytes);

// Whether `path` names a regular file now (stat follows symlinks); false for a missing path.
bool isRegularFile(const std::string& path);

}  // namespace hb
