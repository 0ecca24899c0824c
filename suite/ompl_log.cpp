#include "suite/ompl_log.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string_view>

namespace hb {
namespace {

// The parser splices column names into ALTER TABLE / SELECT unquoted; these SQLite 3.40 keywords
// (found by trying each of sqlite3_keyword_name's 147 as a column) are a syntax error there.
constexpr std::array<std::string_view, 61> kSqlKeywords = {
    "ADD",      "ALL",        "ALTER",   "AND",     "AS",         "AUTOINCREMENT",
    "BETWEEN",  "CASE",       "CAST",    "CHECK",   "COLLATE",    "COLUMN",
    "COMMIT",   "CONSTRAINT", "CREATE",  "DEFAULT", "DEFERRABLE", "DELETE",
    "DISTINCT", "DROP",       "ELSE",    "ESCAPE",  "EXCEPT",     "EXISTS",
    "FOREIGN",  "FROM",       "GROUP",   "HAVING",  "IN",         "INDEX",
    "INSERT",   "INTERSECT",  "INTO",    "IS",      "ISNULL",     "JOIN",
    "LIMIT",    "NOT",        "NOTHING", "NOTNULL", "NULL",       "ON",
    "OR",       "ORDER",      "PRIMARY", "RAISE",   "REFERENCES", "RETURNING",
    "SELECT",   "SET",        "TABLE",   "THEN",    "TO",         "TRANSACTION",
    "UNION",    "UNIQUE",     "UPDATE",  "USING",   "VALUES",     "WHEN",
    "WHERE"};

constexpr std::array<std::string_view, 3> kRunColumns = {"id", "experimentid", "plannerid"};
constexpr std::array<std::string_view, 12> kExperimentColumns = {
    "id",      "name",     "totaltime", "timelimit", "memorylimit", "runcount",
    "version", "hostname", "cpuinfo",   "date",      "seed",        "setup"};
// The parser looks enums up with `name IS "<enum>"`; SQLite reads a double-quoted column name of
// the enums table as that column, so such an enum would match every row and never be stored.
constexpr std::array<std::string_view, 3> kEnumColumns = {"name", "value", "description"};

void require(bool ok, const std::string& where, const std::string& reason) {
  if (ok) return;
  std::string msg = "ompl log: ";
  msg += where;
  msg += ": ";
  msg += reason;
  throw std::invalid_argument(msg);
}

// Concatenation by += (GCC 12 warns falsely, -Wrestrict, on "literal" + std::string chains).
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  ((s += parts), ...);
  return s;
}

// Not "quoted": std::quoted (found by argument-dependent lookup once <iomanip> is in, as with the
// precompiled headers) takes a non-const string better.
std::string inQuotes(const std::string& s) {
  std::string q = "'";
  q += s;
  q += '\'';
  return q;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

template <std::size_t N>
bool isOneOf(const std::string& key, const std::array<std::string_view, N>& set) {
  return std::find(set.begin(), set.end(), key) != set.end();
}

bool hasLineBreak(const std::string& s) {
  return s.find_first_of("\r\n") != std::string::npos;
}
bool hasSpace(const std::string& s) {
  return s.find_first_of(" \t\r\n\v\f") != std::string::npos;
}
bool isWordChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

bool isIdentifier(const std::string& s) {
  return !s.empty() && !std::isdigit(static_cast<unsigned char>(s[0])) &&
         std::all_of(s.begin(), s.end(), isWordChar);
}

bool isType(const std::string& t) {
  return t == "BOOLEAN" || t == "INTEGER" || t == "REAL" || t == "ENUM" || t == "STRING";
}

// A column the parser can create and query: an identifier that is not an SQL keyword.
void checkColumn(const std::string& column, const std::string& where) {
  require(isIdentifier(column), where,
          "name must be letters, digits and '_' (not first a digit), as an SQL column");
  require(!isOneOf(upper(column), kSqlKeywords), where, "name is an SQL keyword");
}

// Run property names: the parser joins their words with '_' to name the column.
std::string runColumn(const std::string& name, const std::string& where) {
  require(!name.empty(), where, "empty name");
  require(name.front() != ' ' && name.back() != ' ' && name.find("  ") == std::string::npos, where,
          "words must be separated by single spaces");
  std::string column = name;
  std::replace(column.begin(), column.end(), ' ', '_');
  checkColumn(column, where);
  require(!isOneOf(lower(column), kRunColumns), where, "name is a column of the runs table");
  return column;
}

// Experiment property names: the parser drops the spaces and turns '-' into '_'.
std::string experimentColumn(const std::string& name, const std::string& where) {
  require(!name.empty(), where, "empty name");
  std::string column;
  for (char c : name)
    if (c != ' ') column += c == '-' ? '_' : c;
  checkColumn(column, where);
  require(!isOneOf(lower(column), kExperimentColumns), where,
          "name is a column of the experiments table");
  return column;
}

bool isInteger(const std::string& v) {
  if (v.empty()) return false;
  const std::size_t sign = v[0] == '-' ? 1 : 0;
  return v.size() > sign &&
         std::all_of(v.begin() + static_cast<std::ptrdiff_t>(sign), v.end(),
                     [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

bool isFiniteReal(const std::string& v) {
  double d = 0;
  const auto r = std::from_chars(v.data(), v.data() + v.size(), d);
  return r.ec == std::errc() && r.ptr == v.data() + v.size() && std::isfinite(d);
}

// The value as written: ENUM names become their index. "" stays "" (NULL).
std::string checkValue(const std::string& v, const std::string& type, const OmplLogEnum* e,
                       const std::string& where) {
  require(v.find(';') == std::string::npos && !hasLineBreak(v), where,
          cat("value ", inQuotes(v), " contains ';' or a line break"));
  if (v.empty()) return v;
  if (type == "BOOLEAN") require(v == "0" || v == "1", where, "BOOLEAN must be 0 or 1");
  if (type == "INTEGER") require(isInteger(v), where, cat(inQuotes(v), " is not an integer"));
  if (type == "REAL")
    require(
        v == "nan" || v == "inf" || isFiniteReal(v), where,
        cat(inQuotes(v), " is not a C-locale number, nan or inf (the parser keeps -inf as text)"));
  if (type != "ENUM") return v;
  const auto n = static_cast<long long>(e->values.size());
  if (isInteger(v) && v[0] != '-' && v.size() < 18 && std::stoll(v) < n) return v;
  const auto it = std::find(e->values.begin(), e->values.end(), v);
  require(it != e->values.end(), where,
          cat(inQuotes(v), " is neither an index nor a value of enum ", inQuotes(e->name)));
  return std::to_string(it - e->values.begin());
}

const OmplLogEnum* findEnum(const OmplLogExperiment& x, const std::string& name) {
  for (const OmplLogEnum& e : x.enums)
    if (e.name == name) return &e;
  return nullptr;
}

void checkWord(const std::string& s, const std::string& where) {
  require(!s.empty() && !hasSpace(s), where,
          "must be one word (the parser keeps only the last one)");
}

void checkStartTime(const std::string& t) {
  const std::string shape = "dddd-dd-dd dd:dd:dd";
  bool ok = t.size() == shape.size();
  for (std::size_t i = 0; ok && i < t.size(); ++i)
    ok = shape[i] == 'd' ? std::isdigit(static_cast<unsigned char>(t[i])) != 0 : t[i] == shape[i];
  require(ok, "start time", cat(inQuotes(t), " is not YYYY-MM-DD HH:MM:SS"));
}

void checkFreeText(const std::string& text, const std::string& where) {
  // The parser ends a <<<| ... |>>> block at a line starting with |>>>, and loops for ever when
  // it finds none.
  std::size_t start = 0;
  while (start < text.size()) {
    require(text.compare(start, 4, "|>>>") != 0, where, "a line starts with |>>>");
    const std::size_t nl = text.find_first_of("\r\n", start);
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
}

void checkNumber(double v, const std::string& where) {
  require(std::isfinite(v) && v >= 0, where, "must be finite and >= 0");
}

void checkHeader(const OmplLogExperiment& x) {
  checkWord(x.name, "experiment name");
  require(!x.version.empty() || x.name != "version", "experiment name",
          "'version' is read as a version line when there is none");
  if (!x.version.empty()) {
    const std::size_t sp = x.version.find(' ');
    require(sp != std::string::npos && sp > 0 && !hasSpace(x.version.substr(0, sp)) &&
                !x.version.substr(sp + 1).empty() && !hasSpace(x.version.substr(sp + 1)),
            "version", "must be '<library> <version>'");
  }
  checkWord(x.host, "host");
  checkStartTime(x.startTime);
  checkFreeText(x.setup, "setup");
  checkFreeText(x.cpuInfo, "cpu info");
  checkNumber(x.timeLimit, "time limit");
  checkNumber(x.memoryLimit, "memory limit");
  checkNumber(x.totalTime, "total time");
  require(x.runsPerPlanner >= 0, "runs per planner", "must be >= 0");
}

void checkEnums(const OmplLogExperiment& x) {
  std::map<std::string, int> seen;
  for (const OmplLogEnum& e : x.enums) {
    const std::string where = cat("enum ", inQuotes(e.name));
    checkColumn(e.name, where);
    require(!isOneOf(lower(e.name), kEnumColumns), where, "name is a column of the enums table");
    require(seen[lower(e.name)]++ == 0, where, "declared twice");
    require(!e.values.empty(), where, "no values");
    for (const std::string& v : e.values) {
      require(!v.empty() && v.find('|') == std::string::npos && !hasLineBreak(v), where,
              cat("value ", inQuotes(v), " is empty or contains '|' or a line break"));
      require(std::count(e.values.begin(), e.values.end(), v) == 1, where,
              cat("value ", inQuotes(v), " repeats"));
    }
  }
}

// The experiment's properties as written: "name TYPE = value".
std::vector<std::string> experimentPropertyLines(const OmplLogExperiment& x) {
  std::vector<std::string> lines;
  std::map<std::string, int> seen;
  for (const auto& [name, type, value] : x.properties) {
    const std::string where = cat("experiment property ", inQuotes(name));
    const std::string column = experimentColumn(name, where);
    require(seen[lower(column)]++ == 0, where, "declared twice");
    require(isType(type), where, cat("unknown type ", inQuotes(type)));
    const OmplLogEnum* e = type == "ENUM" ? findEnum(x, column) : nullptr;
    require(type != "ENUM" || e, where, "no enum of that name");
    require(!value.empty(), where, "empty value (the parser cannot read it)");
    require(value.front() != ' ' && value.back() != ' ' && value.find(" = ") == std::string::npos,
            where, "value has outer spaces or ' = '");
    std::string line = name;
    line += ' ';
    line += type;
    line += " = ";
    line += checkValue(value, type, e, where);
    lines.push_back(line);
  }
  return lines;
}

void appendLine(std::string& out, std::string_view a, std::string_view b) {
  out += a;
  out += b;
  out += '\n';
}

using ColumnTypes = std::map<std::string, std::pair<std::string, std::string>>;  // lower -> as is

// Every planner adds its columns to one runs table; the parser compares names case-sensitively
// but SQLite does not, and the first planner's type wins. Returns each property's enum (or null).
std::vector<const OmplLogEnum*> checkRunProperties(const OmplLogExperiment& x,
                                                   const OmplLogPlanner& p, ColumnTypes& all,
                                                   const std::string& where) {
  std::vector<const OmplLogEnum*> enums;
  std::map<std::string, int> seen;
  for (const OmplLogProperty& prop : p.runProperties) {
    const std::string w = cat(where, ": property ", inQuotes(prop.name));
    const std::string column = runColumn(prop.name, w);
    require(seen[lower(column)]++ == 0, w, "declared twice");
    require(isType(prop.type), w, cat("unknown type ", inQuotes(prop.type)));
    enums.push_back(prop.type == "ENUM" ? findEnum(x, column) : nullptr);
    require(prop.type != "ENUM" || enums.back(), w, "no enum of that name");
    const auto [it, fresh] = all.emplace(lower(column), std::pair{column, prop.type});
    require(fresh || it->second == std::pair{column, prop.type}, w,
            cat("another planner has column ", inQuotes(it->second.first), " of type ",
                it->second.second));
  }
  return enums;
}

void appendCommon(std::string& out, const OmplLogPlanner& p, const std::string& where) {
  appendLine(out, std::to_string(p.common.size()), " common properties");
  for (const auto& [key, value] : p.common) {
    require(!key.empty() && !hasLineBreak(key) && !hasLineBreak(value), where,
            cat("common property ", inQuotes(key), " is empty or has a line break"));
    out += key;
    appendLine(out, " = ", value);
  }
}

void appendRuns(std::string& out, const OmplLogPlanner& p,
                const std::vector<const OmplLogEnum*>& enums, const std::string& where) {
  appendLine(out, std::to_string(p.runs.size()), " runs");
  for (std::size_t r = 0; r < p.runs.size(); ++r) {
    const std::vector<std::string>& run = p.runs[r];
    const std::string w = cat(where, ": run ", std::to_string(r));
    require(run.size() == p.runProperties.size(), w,
            cat(std::to_string(run.size()), " values for ", std::to_string(p.runProperties.size()),
                " properties"));
    for (std::size_t k = 0; k < run.size(); ++k) {
      const OmplLogProperty& prop = p.runProperties[k];
      out += checkValue(run[k], prop.type, enums[k], cat(w, ": property ", inQuotes(prop.name)));
      out += "; ";
    }
    out += '\n';
  }
}

void appendPlanner(std::string& out, const OmplLogExperiment& x, const OmplLogPlanner& p,
                   ColumnTypes& columns) {
  const std::string where = cat("planner ", inQuotes(p.name));
  require(!p.name.empty() && !hasLineBreak(p.name), where, "empty or has a line break");
  const std::vector<const OmplLogEnum*> enums = checkRunProperties(x, p, columns, where);
  appendLine(out, p.name, "");
  appendCommon(out, p, where);
  appendLine(out, std::to_string(p.runProperties.size()), " properties for each run");
  for (const OmplLogProperty& prop : p.runProperties) {
    out += prop.name;
    appendLine(out, " ", prop.type);
  }
  appendRuns(out, p, enums, where);
  out += ".\n";
}

void appendBlock(std::string& out, const std::string& text) {
  out += "<<<|\n";
  out += text;
  if (!text.empty() && text.back() != '\n') out += '\n';
  out += "|>>>\n";
}

void appendHeader(std::string& out, const OmplLogExperiment& x) {
  if (!x.version.empty()) {
    const std::size_t sp = x.version.find(' ');
    out += x.version.substr(0, sp);
    appendLine(out, " version ", x.version.substr(sp + 1));
  }
  appendLine(out, "Experiment ", x.name);
  const std::vector<std::string> props = experimentPropertyLines(x);
  appendLine(out, std::to_string(props.size()), " experiment properties");
  for (const std::string& line : props) appendLine(out, line, "");
  appendLine(out, "Running on ", x.host);
  appendLine(out, "Starting at ", x.startTime);
  appendBlock(out, x.setup);
  appendBlock(out, x.cpuInfo);
  appendLine(out, std::to_string(x.seed), " is the random seed");
  appendLine(out, formatOmplReal(x.timeLimit), " seconds per run");
  appendLine(out, formatOmplReal(x.memoryLimit), " MB per run");
  appendLine(out, std::to_string(x.runsPerPlanner), " runs per planner");
  appendLine(out, formatOmplReal(x.totalTime), " seconds spent to collect the data");
}

void appendEnums(std::string& out, const OmplLogExperiment& x) {
  appendLine(out, std::to_string(x.enums.size()), " enum type");
  for (const OmplLogEnum& e : x.enums) {
    out += e.name;
    for (const std::string& v : e.values) {
      out += '|';
      out += v;
    }
    out += '\n';
  }
}

}  // namespace

std::string formatOmplReal(double v) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string formatOmplLog(const OmplLogExperiment& x) {
  checkHeader(x);
  checkEnums(x);
  std::string out;
  appendHeader(out, x);
  appendEnums(out, x);
  appendLine(out, std::to_string(x.planners.size()), " planners");
  ColumnTypes columns;
  std::map<std::string, int> names;
  for (const OmplLogPlanner& p : x.planners) {
    // Planners of one name and settings are merged by the parser into one plannerConfigs row.
    require(names[p.name]++ == 0, cat("planner ", inQuotes(p.name)), "appears twice");
    appendPlanner(out, x, p, columns);
  }
  return out;
}

}  // namespace hb
