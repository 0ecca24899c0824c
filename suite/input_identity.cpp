// Input identity of a suite run (see input_identity.hpp).
#include "suite/input_identity.hpp"

#include "environments/environment_loader.hpp"

#include <openssl/evp.h>

#include <array>
#include <cstddef>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "core/input_file.hpp"
#include "environments/yaml_fields.hpp"  // kMaxFileBytes
#include "hb_git_commit.hpp"             // HB_GIT_COMMIT, generated at build time

namespace hb {

namespace {

namespace fs = std::filesystem;

fs::path selfExecutable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("/proc/self/exe: cannot resolve the program: " + ec.message());
  return runningProgramPath(p.string());
}

}  // namespace

std::string runningProgramPath(const std::string& procLink) {
  static const std::string kDeleted = " (deleted)";
  if (procLink.size() > kDeleted.size() &&
      procLink.compare(procLink.size() - kDeleted.size(), kDeleted.size(), kDeleted) == 0)
    return procLink.substr(0, procLink.size() - kDeleted.size());
  return procLink;
}

std::string sha256Hex(const std::string& bytes) {
  std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
  unsigned int n = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), md.data(), &n, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("SHA-256 failed");
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  hex.reserve(2 * n);
  for (unsigned int i = 0; i < n; ++i) {
    hex += kHex[md[i] >> 4];
    hex += kHex[md[i] & 0xf];
  }
  return hex;
}

InputIdentity identifyInputs(const SuiteSpec& spec, const fs::path& program) {
  InputIdentity id;
  id.commit = HB_GIT_COMMIT;
  id.files.push_back({"suite", spec.file, sha256Hex(spec.text)});
  for (const SuiteEnvironment& e : spec.environments) {
    if (e.file.empty()) continue;
    id.files.push_back(
        {"map " + e.name, e.file, sha256Hex(readInputFileOrRefuse(e.file, kMaxFileBytes))});
    // A 3-D map's mesh files are inputs too (a mesh edited between a kill and a resume).
    for (const SolidSpec& o : loadEnvironment(e.file).solids)
      if (o.mesh && !o.mesh->file.empty())
        id.files.push_back({"mesh " + e.name + "/" + o.name, o.mesh->file,
                            sha256Hex(readInputFileOrRefuse(o.mesh->file, kMaxFileBytes))});
  }
  // This process's own bytes are read through /proc/self/exe, which opens the running file even
  // when it was rebuilt (replaced) since the process started: the identity is the program that
  // runs the trials, and a rebuild meanwhile cannot fail the run.
  const fs::path exe = program.empty() ? selfExecutable() : program;
  const fs::path bytes = program.empty() ? fs::path("/proc/self/exe") : program;
  id.files.push_back(
      {"program", exe.string(), sha256Hex(readInputFileOrRefuse(bytes, std::size_t{1} << 31))});
  return id;
}

std::string InputIdentity::toJson() const {
  nlohmann::json files = nlohmann::json::array();
  for (const InputFile& f : this->files)
    files.push_back({{"role", f.role}, {"path", f.path}, {"sha256", f.sha256}});
  return nlohmann::json{{"commit", commit}, {"inputs", files}}.dump(2) + "\n";
}

InputIdentity InputIdentity::fromJson(const std::string& text, const std::string& source) {
  InputIdentity id;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    id.commit = j.at("commit").get<std::string>();
    for (const nlohmann::json& f : j.at("inputs"))
      id.files.push_back({f.at("role").get<std::string>(), f.at("path").get<std::string>(),
                          f.at("sha256").get<std::string>()});
  } catch (const nlohmann::json::exception&) {
    throw UsageError(source + ": not an inputs record of hybridbench (damaged?)");
  }
  return id;
}

std::optional<std::string> InputIdentity::differenceTo(const InputIdentity& current) const {
  for (const InputFile& was : files) {
    const InputFile* now = nullptr;
    for (const InputFile& f : current.files)
      if (f.role == was.role) now = &f;
    if (now == nullptr) return was.role + " (" + was.path + ") is no longer an input";
    if (now->sha256 != was.sha256) {
      std::string what = was.role + " (" + now->path + ") changed";
      if (was.role == "program") what += " (recorded " + commit + ", now " + current.commit + ")";
      return what;
    }
  }
  for (const InputFile& f : current.files) {
    bool known = false;
    for (const InputFile& was : files) known = known || was.role == f.role;
    if (!known) return f.role + " (" + f.path + ") is a new input";
  }
  return std::nullopt;
}

}  // namespace hb
