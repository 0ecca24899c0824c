// The YAML reader shared by environment and suite files (see yaml_fields.hpp).
#include "environments/yaml_fields.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace hb {

// ---- FileError ---------------------------------------------------------------------------

namespace {

// Messages are one line of printable text whatever a name or a yaml-cpp message contains:
// newlines become spaces, other control bytes and DEL are written as \xNN.
std::string oneLine(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n' || c == '\r') {
      out += ' ';
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out;
}

std::string formatMessage(const std::string& file, int line, const std::string& field,
                          const std::string& reason) {
  std::string head = line > 0 ? file + ":" + std::to_string(line) : file;
  return oneLine(head + ": " + field + ": " + reason);
}

}  // namespace

FileError::FileError(std::string file, int line, std::string field, std::string reason)
    : std::runtime_error(formatMessage(file, line, field, reason)),
      file_(std::move(file)),
      line_(line),
      field_(oneLine(field)),
      reason_(oneLine(reason)) {}

std::string joinKeys(const std::vector<std::string>& keys) {
  std::string out;
  for (const std::string& k : keys) {
    if (!out.empty()) out += ", ";
    out += k;
  }
  return out;
}

std::string childPath(const std::string& parent, const std::string& key) {
  if (parent.empty()) return key;
  std::string out = parent;
  out += '.';
  out += key;
  return out;
}

std::string indexPath(const std::string& parent, std::size_t i) {
  std::string out = parent;
  out += '[';
  out += std::to_string(i);
  out += ']';
  return out;
}

// yaml-cpp marks are 0-based; an empty value (`radius:`) is marked at the next token, so a null
// node is blamed on the line of its key instead.
int lineOf(const YAML::Node& node, int fallback) {
  const YAML::Mark mark = node.Mark();
  if (node.IsNull() || mark.line < 0) return fallback;
  return mark.line + 1;
}

bool isQuoted(const YAML::Node& node) {
  return node.Tag() == "!" || node.Tag() == "tag:yaml.org,2002:str";
}

std::string clipped(const std::string& s) {
  constexpr std::size_t kMax = 40;
  return s.size() <= kMax ? s : s.substr(0, kMax) + "...";
}

// How a node looks, for "(got ...)".
std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "null";
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) {
    const std::size_t n = node.size();
    return "a list of " + std::to_string(n) + (n == 1 ? " item" : " items");
  }
  if (isQuoted(node)) return "the string \"" + clipped(node.Scalar()) + "\"";
  return clipped(node.Scalar());
}

std::string formatValue(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string formatPoint(const Point2& p) {
  std::string out = "[";
  out += formatValue(p.x());
  out += ", ";
  out += formatValue(p.y());
  out += ']';
  return out;
}

YAML::Node parseYaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw FileError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "(syntax)", e.msg);
  }
}

std::string readTextFile(const std::string& path, std::size_t maxBytes) {
  // Checked before opening: opening a FIFO blocks until a writer comes, and /dev/stdin can block
  // or never end. Only regular files are input files.
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
    throw FileError(path, 0, "(file)", "not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, 0, "(file)", std::string("cannot open: ") + std::strerror(errno));
  // Read in chunks and stop past the limit, so a huge (or endless, e.g. /dev/zero) input is
  // refused without holding it.
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > maxBytes) {
      throw FileError(
          path, 0, "(file)",
          "larger than " + std::to_string(maxBytes) + " bytes (the limit for this file)");
    }
  }
  if (in.bad()) throw FileError(path, 0, "(file)", "read error");
  return text;
}

int YamlReader::integer(const Field& f) const {
  int v = 0;
  if (!f.node.IsScalar() || isQuoted(f.node) || !YAML::convert<int>::decode(f.node, v)) {
    fail(f, "must be an integer (got " + describe(f.node) + ")");
  }
  return v;
}

bool YamlReader::boolean(const Field& f) const {
  if (f.node.IsScalar() && !isQuoted(f.node)) {
    if (f.node.Scalar() == "true") return true;
    if (f.node.Scalar() == "false") return false;
  }
  fail(f, "must be true or false (got " + describe(f.node) + ")");
}

MapView YamlReader::map(const Field& f) const {
  if (!f.node.IsMap()) fail(f, "must be a map (got " + describe(f.node) + ")");
  MapView view{f, {}, {}};
  for (auto it = f.node.begin(); it != f.node.end(); ++it) {
    const int keyLine = lineOf(it->first, f.line);
    Field keyField{it->first, f.path.empty() ? "(root)" : f.path, keyLine};
    if (!it->first.IsScalar())
      fail(keyField, "keys must be plain words (got " + describe(it->first) + ")");
    const std::string key = it->first.Scalar();
    // The key goes into messages: clipped, so a binary key cannot make a 2 KB "one line".
    Field child{it->second, childPath(f.path, clipped(key)), lineOf(it->second, keyLine)};
    // yaml-cpp keeps both copies of a repeated key and lookups see the first; refuse instead.
    if (view.members.count(key)) {
      fail(Field{it->first, child.path, keyLine},
           "duplicate key (first at line " + std::to_string(view.members[key].line) + ")");
    }
    view.members.emplace(key, child);
    view.order.push_back(key);
  }
  return view;
}

void YamlReader::checkKeys(const MapView& view, const std::vector<std::string>& allowed,
                           const std::string& what) const {
  for (const std::string& key : view.order) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    const Field& f = view.members.at(key);
    fail(f, "unknown key (allowed" + what + ": " + joinKeys(allowed) + ")");
  }
}

Field YamlReader::required(const MapView& view, const std::string& key) const {
  if (const Field* f = view.find(key)) return *f;
  fail(Field{view.self.node, childPath(view.self.path, key), view.self.line},
       "missing required field");
}

// A list; an empty value (`obstacles:`) reads as an empty list.
std::vector<Field> YamlReader::list(const Field& f) const {
  if (f.node.IsNull()) return {};
  if (!f.node.IsSequence()) fail(f, "must be a list (got " + describe(f.node) + ")");
  std::vector<Field> items;
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    items.push_back(Field{f.node[i], indexPath(f.path, i), lineOf(f.node[i], f.line)});
  }
  return items;
}

double YamlReader::number(const Field& f) const {
  double v = 0;
  if (!f.node.IsScalar() || isQuoted(f.node) || !YAML::convert<double>::decode(f.node, v)) {
    fail(f, "must be a number (got " + describe(f.node) + ")");
  }
  if (!std::isfinite(v)) fail(f, "must be a finite number (got " + f.node.Scalar() + ")");
  return v;
}

double YamlReader::positive(const Field& f) const {
  const double v = number(f);
  if (v <= 0) fail(f, "must be > 0 (got " + f.node.Scalar() + ")");
  return v;
}

double YamlReader::nonNegative(const Field& f) const {
  const double v = number(f);
  if (v < 0) fail(f, "must be >= 0 (got " + f.node.Scalar() + ")");
  return v;
}

int YamlReader::count(const Field& f) const {
  int v = 0;
  if (!f.node.IsScalar() || isQuoted(f.node) || !YAML::convert<int>::decode(f.node, v)) {
    fail(f, "must be an integer (got " + describe(f.node) + ")");
  }
  if (v < 1) fail(f, "must be >= 1 (got " + f.node.Scalar() + ")");
  return v;
}

std::string YamlReader::text(const Field& f) const {
  if (!f.node.IsScalar()) fail(f, "must be a string (got " + describe(f.node) + ")");
  return f.node.Scalar();
}

// Names end up in file and directory names, CSV columns and command-line options, so keep them
// plain: no '/', no "." or "..", nothing hidden, nothing longer than a file name should be.
std::string YamlReader::name(const Field& f) const {
  const std::string s = text(f);
  const bool plain = !s.empty() && s.size() <= kMaxNameLength &&
                     std::isalnum(static_cast<unsigned char>(s.front())) &&
                     std::all_of(s.begin(), s.end(), [](unsigned char c) {
                       return std::isalnum(c) || c == '_' || c == '-' || c == '.';
                     });
  if (!plain) {
    fail(f, "must be a name of 1-" + std::to_string(kMaxNameLength) +
                " letters, digits, '_', '-', '.', starting with a letter or digit (got \"" +
                clipped(s) + "\")");
  }
  return s;
}

Point2 YamlReader::point(const Field& f) const {
  if (!f.node.IsSequence() || f.node.size() != 2) {
    // A 3-element point in a 2-D file: say which dimension is expected.
    const bool threeD = f.node.IsSequence() && f.node.size() == 3;
    fail(f, "must be a point [x, y] (got " + describe(f.node) +
                (threeD ? "; 3-D points need a map with dimension: 3)" : ")"));
  }
  const std::vector<Field> xy = list(f);
  return Point2(number(xy[0]), number(xy[1]));
}

}  // namespace hb
