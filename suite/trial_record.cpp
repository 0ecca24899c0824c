// Trial records and the append-only journal (see trial_record.hpp).
#include "suite/trial_record.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/input_file.hpp"
#include "suite/input_identity.hpp"

namespace hb {

namespace {

std::string num(double v, const char* fmt = "%.9g") {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

double parseNum(const std::string& s) {
  if (s.empty()) return std::nan("");
  std::size_t used = 0;
  const double v = std::stod(s, &used);
  if (used != s.size()) throw std::invalid_argument("not a number: " + s);
  return v;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// The journal holds the trials.csv columns followed by the timing columns and the checksum.
const std::string& journalColumns() {
  static const std::string c =
      trialColumns() + ",planning_time,simplification_time,wall_time,checksum";
  return c;
}

// A row's checksum: 16 hex digits (64 bits) of the SHA-256 of its other fields, enough to tell
// any edit from a row as written; `sha256sum` reproduces it, so a reader can check a row by hand.
std::string rowChecksum(const std::string& fields) {
  return sha256Hex(fields).substr(0, 16);
}

// The fields of a complete row (its checksum cut off) once the checksum matches them. `where` is
// FILE:LINE. A changed row is refused rather than parsed: its numbers would silently become
// results.
std::string verifiedFields(const std::string& line, const std::string& where) {
  const std::size_t comma = line.rfind(',');
  if (comma == std::string::npos) throw UsageError(where + ": checksum: missing");
  std::string fields = line.substr(0, comma);
  if (line.compare(comma + 1, std::string::npos, rowChecksum(fields)) != 0)
    throw UsageError(where + ": checksum: does not match the row (changed after it was written)");
  return fields;
}

TrialRecord parseRecord(const std::string& line) {
  const std::vector<std::string> f = split(line);
  if (f.size() != 29)
    throw std::invalid_argument("expected 29 fields, got " + std::to_string(f.size()));
  TrialRecord r;
  r.env = f[0], r.contender = f[1], r.family = f[2], r.startSet = f[3], r.start = f[4];
  r.noise = f[5];
  r.eps = parseNum(f[6]);
  r.index = std::stoi(f[7]);
  r.seed = std::stoull(f[8]);
  r.x0 = parseNum(f[9]), r.y0 = parseNum(f[10]);
  r.outcome = f[11];
  r.success = f[12] == "1";
  r.time = parseNum(f[13]);
  r.jumps = std::stoi(f[14]);
  r.pathLength = parseNum(f[15]);
  r.minClearance = parseNum(f[16]);
  r.planStatus = f[17];
  r.planLength = parseNum(f[18]);
  r.planStates = f[19].empty() ? 0 : std::stoi(f[19]);
  r.replans = f[20].empty() ? 0 : std::stoi(f[20]);
  r.homotopySwitches = f[21].empty() ? 0 : std::stoi(f[21]);
  r.planCapped = f[22] == "1";
  r.plant = f[23], r.startState = f[24], r.finalState = f[25];
  r.planningTime = parseNum(f[26]);
  r.simplificationTime = parseNum(f[27]);
  r.wallTime = parseNum(f[28]);
  return r;
}

// A record's fields in the journal, without the checksum.
std::string journalFields(const TrialRecord& r) {
  return trialRow(r) + "," + timingRow(r);
}

}  // namespace

std::string TrialRecord::key() const {
  return env + "|" + contender + "|" + startSet + "|" + start + "|" + noise + "|" +
         num(eps, "%.10g") + "|" + std::to_string(index);
}

const std::string& trialColumns() {
  static const std::string c =
      "env,contender,family,start_set,start,noise,eps,index,seed,x0_1,x0_2,outcome,success,time,"
      "jumps,path_length,min_clearance,plan_status,plan_length,plan_states,replans,"
      "homotopy_switches,plan_capped,plant,start_state,final_state";
  return c;
}

std::string trialRow(const TrialRecord& r) {
  const bool plan = !r.planStatus.empty();
  std::string s;
  for (const std::string* p : {&r.env, &r.contender, &r.family, &r.startSet, &r.start, &r.noise}) {
    s += *p;
    s += ',';
  }
  s += num(r.eps, "%.10g") + "," + std::to_string(r.index) + "," + std::to_string(r.seed) + ",";
  s += num(r.x0, "%.10g") + "," + num(r.y0, "%.10g") + "," + r.outcome + ",";
  s += (r.success ? "1," : "0,") + num(r.time) + "," + std::to_string(r.jumps) + ",";
  s += num(r.pathLength) + "," + num(r.minClearance) + "," + r.planStatus + ",";
  s += plan ? num(r.planLength) + "," + std::to_string(r.planStates) + "," +
                  std::to_string(r.replans) + "," + std::to_string(r.homotopySwitches) + "," +
                  (r.planCapped ? "1" : "0")
            : std::string(",,,,");
  s += "," + r.plant + "," + r.startState + "," + r.finalState;
  return s;
}

std::string timingRow(const TrialRecord& r) {
  const bool plan = !r.planStatus.empty();
  return (plan ? num(r.planningTime) : "") + "," + (plan ? num(r.simplificationTime) : "") + "," +
         num(r.wallTime);
}

namespace {

// A journal's bytes, read as every input is (core/input_file.hpp: a regular file, never
// blocking); "" when there is none yet.
std::string journalText(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(file, ec))) return "";
  return readInputFileOrRefuse(file, kMaxJournalBytes);
}

}  // namespace

JournalRows TrialJournal::read(const std::filesystem::path& file) {
  JournalRows out;
  const std::string text = journalText(file);
  int lineNo = 0;
  for (std::size_t from = 0; from < text.size();) {
    const std::size_t end = text.find('\n', from);
    if (end == std::string::npos) break;  // no newline after it: a torn last line
    const std::string line = text.substr(from, end - from);
    from = end + 1;
    ++lineNo;
    const std::string where = file.string() + ":" + std::to_string(lineNo);
    if (lineNo == 1) {
      if (line != journalColumns()) throw UsageError(where + ": not a hybridbench trial journal");
      continue;
    }
    const std::string fields = verifiedFields(line, where);
    TrialRecord r;
    try {
      r = parseRecord(fields);
    } catch (const std::exception& e) {
      throw UsageError(where + ": malformed journal line: " + e.what());
    }
    const std::string key = r.key();
    // A run appends each trial once (a torn tail is cut before it runs again): a second row of
    // one key was copied in by hand, and which of the two counts would be a guess.
    if (const auto first = out.lines.find(key); first != out.lines.end()) {
      throw UsageError(where + ": key: the trial of line " + std::to_string(first->second) +
                       " again: " + key);
    }
    out.records.emplace(key, std::move(r));
    out.lines.emplace(key, lineNo);
  }
  return out;
}

bool TrialJournal::isLocked(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return false;  // no journal: nothing can hold its lock
  const bool locked = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // drops the shared lock if it was taken
  return locked;
}

TrialJournal::TrialJournal(const std::filesystem::path& file, bool discard) : file_(file) {
  // O_RDWR | O_NONBLOCK: a FIFO planted as journal.csv opens at once (O_WRONLY would wait for a
  // reader) and is refused by the check below; only a regular file is a journal.
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC | O_NONBLOCK | O_NOCTTY, 0644);
  if (fd_ < 0) throw std::runtime_error(file.string() + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    throw UsageError(file.string() + ": not a regular file");
  }
  // One writer per directory, locked before anything is read or cut: a second run on it would
  // repeat trials and could cut the first one's append as a torn tail.
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw UsageError(file.string() + ": another hybridbench run is writing this directory");
  }
  // Discarded unread: a journal of other inputs may be in an older format (its columns) too.
  if (discard && ::ftruncate(fd_, 0) != 0)
    throw std::runtime_error(file.string() + ": cannot truncate: " + std::strerror(errno));
  JournalRows rows;
  try {
    rows = read(file);
  } catch (...) {  // a refused journal is not held: the destructor does not run
    ::close(fd_);
    fd_ = -1;
    throw;
  }
  records_ = std::move(rows.records);
  lines_ = std::move(rows.lines);
  // Cut a torn tail so the next append starts on a line of its own.
  const std::string text = journalText(file);
  const std::size_t keep = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  if (keep != text.size()) std::filesystem::resize_file(file, keep);
  if (::lseek(fd_, 0, SEEK_END) == 0) append({});  // a new journal starts with its header
}

TrialJournal::~TrialJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void TrialJournal::clear() {
  if (::ftruncate(fd_, 0) != 0)
    throw std::runtime_error(file_.string() + ": cannot truncate: " + std::strerror(errno));
  records_.clear();
  lines_.clear();
  append({});
}

void TrialJournal::append(const std::vector<TrialRecord>& batch) {
  std::string text;
  if (::lseek(fd_, 0, SEEK_END) == 0) text = journalColumns() + "\n";
  // Keep what the file holds (numbers rounded to their printed form), so results made from this
  // run's memory equal results made later from the file (resume, merge).
  for (const TrialRecord& r : batch) {
    const std::string fields = journalFields(r);
    if (records_.emplace(r.key(), parseRecord(fields)).second)
      text += fields + "," + rowChecksum(fields) + "\n";
  }
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error(file_.string() + ": write failed: " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd_) != 0)
    throw std::runtime_error(file_.string() + ": fsync failed: " + std::strerror(errno));
}

}  // namespace hb
