// The YAML reader shared by environment and suite files (see yaml_fields.hpp).
#include "environments/yaml_fields.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <istream>
#include <limits>
#include <streambuf>

#include <yaml-cpp/eventhandler.h>

#include "core/input_file.hpp"
#include "core/utf8.hpp"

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

std::string formatPoint(const Vec& p) {
  std::string out = "[";
  for (Eigen::Index k = 0; k < p.size(); ++k) {
    if (k > 0) out += ", ";
    out += formatValue(p[k]);
  }
  out += ']';
  return out;
}

namespace {

FileError syntaxError(const std::string& file, const YAML::Mark& mark, const std::string& what) {
  return FileError(file, mark.line >= 0 ? mark.line + 1 : 0, "(syntax)", what);
}

// The bytes YAML 1.2 does not allow in a text (UTF-8 only; c-printable: no C0 control but tab, LF
// and CR), and a CR that ends a line on its own, which yaml-cpp reads as no line break at all.
// Refused with their line, before yaml-cpp reads them.
void checkCharacters(const std::string& text, const std::string& file) {
  if (const std::size_t bad = firstInvalidUtf8(text); bad != std::string::npos) {
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(bad), '\n');
    throw FileError(file, static_cast<int>(line), "(syntax)",
                    "not valid UTF-8 (YAML text is Unicode; paths and names become JSON)");
  }
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++line;
    } else if (c == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')) {
      throw FileError(file, line, "(syntax)",
                      "a line ends in CR alone (line breaks must be LF or CR LF)");
    } else if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "0x%02x", c);
      throw FileError(file, line, "(syntax)",
                      std::string("control character ") + code + " (YAML text cannot hold one)");
    }
  }
}

// Counts '[' and '{' anywhere in the text (also inside strings and comments: a bound, not a
// parse). yaml-cpp's scanner holds every unclosed one as a pending key before it parses anything:
// 4 MiB of '[' took 1 GB. Under kMaxFlowBrackets that stays under 25 MB.
void checkFlowBrackets(const std::string& text, const std::string& file) {
  std::size_t brackets = 0;
  int line = 1;
  for (const char c : text) {
    if (c == '\n') ++line;
    if ((c == '[' || c == '{') && ++brackets > kMaxFlowBrackets) {
      throw FileError(file, line, "(syntax)",
                      "more than " + std::to_string(kMaxFlowBrackets) +
                          " '[' and '{' in one file (the limit for an input file)");
    }
  }
}

// A first pass over yaml-cpp's parse events, in memory bounded by the text: one document, lists
// and maps nested at most kMaxYamlDepth deep, values of at most kMaxScalarBytes, at most
// kMaxYamlNodes nodes with every alias counted as the whole node it names (so a chain of aliases
// cannot make a tree of 10^9 nodes from a few lines).
class YamlSizeCheck : public YAML::EventHandler {
 public:
  explicit YamlSizeCheck(const std::string& file) : file_(file) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      throw syntaxError(file_, mark, "a second YAML document (a file holds one; remove '---')");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto it = sizes_.find(anchor);
    add(mark, it == sizes_.end() ? 1 : it->second);
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    if (value.size() > kMaxScalarBytes) {
      throw syntaxError(file_, mark,
                        "a value longer than " + std::to_string(kMaxScalarBytes) +
                            " bytes (the limit for one value)");
    }
    leaf(mark, anchor);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  void add(const YAML::Mark& mark, std::size_t n) {
    nodes_ += n;  // n <= kMaxYamlNodes: no overflow before the check
    if (nodes_ > kMaxYamlNodes) {
      throw syntaxError(file_, mark,
                        "more than " + std::to_string(kMaxYamlNodes) +
                            " values, lists and maps (aliases counted in full; the limit for an "
                            "input file)");
    }
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor) {
    add(mark, 1);
    if (anchor != YAML::NullAnchor) sizes_[anchor] = 1;
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor) {
    add(mark, 1);
    if (open_.size() >= kMaxYamlDepth) {
      throw syntaxError(file_, mark,
                        "lists and maps nested deeper than " + std::to_string(kMaxYamlDepth));
    }
    open_.push_back({anchor, nodes_ - 1});
  }
  void close() {
    const Open o = open_.back();
    open_.pop_back();
    if (o.anchor != YAML::NullAnchor) sizes_[o.anchor] = nodes_ - o.nodesBefore;
  }

  struct Open {
    YAML::anchor_t anchor;
    std::size_t nodesBefore;
  };
  const std::string& file_;
  int documents_ = 0;
  std::size_t nodes_ = 0;
  std::vector<Open> open_;
  std::map<YAML::anchor_t, std::size_t> sizes_;
};

// An istream over a string without copying it (the text may be 16 MiB).
class StringViewBuf : public std::streambuf {
 public:
  explicit StringViewBuf(const std::string& s) {
    char* p = const_cast<char*>(s.data());  // read only: the get area is never written
    setg(p, p, p + s.size());
  }
};

}  // namespace

YAML::Node parseYaml(const std::string& text, const std::string& file) {
  // The checks that bound yaml-cpp's memory and time come first; the tree is built only after.
  checkCharacters(text, file);
  checkFlowBrackets(text, file);
  try {
    StringViewBuf buf(text);
    std::istream in(&buf);
    YAML::Parser parser(in);
    YamlSizeCheck check(file);
    while (parser.HandleNextDocument(check)) {
    }
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw syntaxError(file, e.mark, e.msg);
  }
}

std::string readTextFile(const std::string& path, std::size_t maxBytes) {
  try {
    return readInputFile(path, maxBytes);
  } catch (const InputFileError& e) {
    throw FileError(path, 0, "(file)", e.reason());
  }
}

namespace {

// A plain scalar that is a decimal integer as YAML 1.2's core schema reads it: an optional sign
// and digits, leading zeros included (`010` is ten, not yaml-cpp's octal eight). 0x and 0o forms
// are not accepted; nothing else is either.
bool decimalInteger(const YAML::Node& node, long long& v) {
  if (!node.IsScalar() || isQuoted(node)) return false;
  const std::string& s = node.Scalar();
  const std::size_t digits = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
  if (digits == s.size()) return false;
  for (std::size_t i = digits; i < s.size(); ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  const std::size_t from = s[0] == '+' ? 1 : 0;  // from_chars takes '-' but not '+'
  const auto [end, ec] = std::from_chars(s.data() + from, s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size();
}

}  // namespace

int YamlReader::integer(const Field& f) const {
  long long v = 0;
  if (!decimalInteger(f.node, v) || v < std::numeric_limits<int>::min() ||
      v > std::numeric_limits<int>::max()) {
    fail(f, "must be an integer (got " + describe(f.node) + ")");
  }
  return static_cast<int>(v);
}

std::uint64_t YamlReader::unsignedInteger(const Field& f, std::uint64_t max) const {
  long long v = 0;
  if (!decimalInteger(f.node, v) || v < 0 || static_cast<unsigned long long>(v) > max)
    fail(f,
         "must be an integer in [0, " + std::to_string(max) + "] (got " + describe(f.node) + ")");
  return static_cast<std::uint64_t>(v);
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
  const int v = integer(f);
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
