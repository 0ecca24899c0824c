// YAML input files (environment maps, suite files): a reader that walks the tree with a path
// string ("obstacles[2].radius") and a 1-based line beside every node, so that any refusal names
// the file, the line, the field and the reason in one line - `FILE:LINE: FIELD: reason`. It checks
// shapes before converting (a quoted "0.5" is a string, not a number; .nan and .inf are refused;
// unknown and duplicate keys are refused), so yaml-cpp's own exceptions are not a path in use.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/vec.hpp"
#include "environments/environment_spec.hpp"

namespace hb {

// Input files (maps, suites) larger than this are refused unread: yaml-cpp holds a tree many
// times the text's size.
inline constexpr std::size_t kMaxFileBytes = 16u << 20;
// Checked by parseYaml before yaml-cpp builds a tree (which takes about 500 bytes a node): at most
// this many values, lists and maps, aliases counted as the whole node they name ...
inline constexpr std::size_t kMaxYamlNodes = 120000;
// ... each value at most this many bytes (a name is at most 64; a description a paragraph) ...
inline constexpr std::size_t kMaxScalarBytes = 65536;
// ... lists and maps nested at most this deep ...
inline constexpr std::size_t kMaxYamlDepth = 64;
// ... and at most this many '[' and '{' characters in the text: yaml-cpp's scanner holds each
// unclosed one before it parses anything.
inline constexpr std::size_t kMaxFlowBrackets = 100000;
// Longest name (map, obstacle, start, contender, ...): names become file names.
inline constexpr std::size_t kMaxNameLength = 64;

// A file that cannot be read or does not say something valid. LINE is 1-based; it is 0 (and left
// out of what()) only when there is no line to blame, e.g. a file that cannot be opened.
class FileError : public std::runtime_error {
 public:
  FileError(std::string file, int line, std::string field, std::string reason);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
  std::string reason_;
};

// A node, the path that names it in messages, and the 1-based line to blame.
struct Field {
  YAML::Node node;
  std::string path;
  int line = 0;
};

// A map node's members by key, with the map itself for "missing field" messages.
struct MapView {
  Field self;
  std::map<std::string, Field> members;
  std::vector<std::string> order;  // keys in file order, for the unknown-key check

  const Field* find(const std::string& key) const {
    auto it = members.find(key);
    return it == members.end() ? nullptr : &it->second;
  }
};

std::string joinKeys(const std::vector<std::string>& keys);
std::string childPath(const std::string& parent, const std::string& key);
std::string indexPath(const std::string& parent, std::size_t i);
// yaml-cpp marks are 0-based; a null node is blamed on `fallback` (the line of its key).
int lineOf(const YAML::Node& node, int fallback);
bool isQuoted(const YAML::Node& node);
// How a node looks, for "(got ...)".
std::string describe(const YAML::Node& node);
std::string formatValue(double v);      // %.10g
std::string formatPoint(const Vec& p);  // [x, y] or [x, y, z], each %.10g

// Parses YAML text; a syntax error becomes FileError(file, line, "(syntax)", message). Refused
// first, in memory bounded whatever the text: control characters (YAML 1.2 allows tab, LF and CR
// only) and lines ending in CR alone, more than kMaxFlowBrackets brackets, a second document,
// nesting deeper than kMaxYamlDepth, more than kMaxYamlNodes nodes, a value longer than
// kMaxScalarBytes.
YAML::Node parseYaml(const std::string& text, const std::string& file);
// Reads a whole file; failure to open or read, a path that is not a regular file (a directory,
// FIFO or device: /dev/stdin would block), or a file longer than maxBytes, becomes
// FileError(path, 0, "(file)", reason).
std::string readTextFile(const std::string& path, std::size_t maxBytes = kMaxFileBytes);
// At most 40 characters of s ("..." appended when cut), for echoing input in messages.
std::string clipped(const std::string& s);

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const Field& f, const std::string& reason) const {
    throw FileError(file_, f.line, f.path, reason);
  }
  MapView map(const Field& f) const;
  void checkKeys(const MapView& view, const std::vector<std::string>& allowed,
                 const std::string& what) const;
  Field required(const MapView& view, const std::string& key) const;
  // A list; an empty value (`obstacles:`) reads as an empty list.
  std::vector<Field> list(const Field& f) const;
  double number(const Field& f) const;
  double positive(const Field& f) const;
  double nonNegative(const Field& f) const;
  int count(const Field& f) const;  // integer >= 1
  // A decimal integer in [0, max], read exactly (not through a double).
  std::uint64_t unsignedInteger(const Field& f, std::uint64_t max) const;
  int integer(const Field& f) const;   // any integer
  bool boolean(const Field& f) const;  // true | false
  std::string text(const Field& f) const;
  // Names end up in file names, CSV columns and command-line options, so keep them plain:
  // 1..kMaxNameLength letters, digits, '_', '-', '.', starting with a letter or digit (so never "."
  // or
  // "..", never a hidden file, never a path).
  std::string name(const Field& f) const;
  Point2 point(const Field& f) const;

 private:
  std::string file_;
};

}  // namespace hb
