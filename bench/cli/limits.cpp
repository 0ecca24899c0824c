#include "bench/cli/limits.hpp"

#include <cctype>
#include <cstdio>

namespace hb::limits {

std::string text(double limit) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", limit);
  return buf;
}

std::string nameProblem(const std::string& name) {
  if (name.empty()) return "must not be empty";
  if (name.size() > kMaxNameLength)
    return "longer than " + std::to_string(kMaxNameLength) + " characters";
  const auto alnum = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; };
  if (!alnum(name.front())) return "must start with a letter or digit";
  for (char c : name)
    if (!alnum(c) && c != '_' && c != '-' && c != '.')
      return "may hold only letters, digits, '_', '-', '.'";
  return "";
}

}  // namespace hb::limits
