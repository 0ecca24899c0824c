// YAML texts shared by the tests of the input limits (test_input_limits.cpp, the bad-input
// catalogue): inputs that are small as text and huge as a tree.
#pragma once

#include <string>

namespace hb::testing {

// n nested anchors, each a list of ten aliases of the one before: 10^n nodes from n lines.
inline std::string aliasChain(int n) {
  std::string s = "a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int i = 1; i < n; ++i) {
    s += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) s += (k ? ", *a" : "*a") + std::to_string(i - 1);
    s += "]\n";
  }
  return s;
}

}  // namespace hb::testing
