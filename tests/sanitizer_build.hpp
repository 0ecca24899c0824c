// Whether this test executable is built with AddressSanitizer and UndefinedBehaviorSanitizer
// (HB_SANITIZE, CI's clang tree build-asan: tests/CMakeLists.txt defines HB_SANITIZE_BUILD=1).
// There the heaviest sweeps, which repeat the same code on more maps, starts or seeds, run on a
// representative subset: the sanitizers find nothing new in the repetitions, which cost 2 to 4
// times their Release time there. The plain build (the README's test command) always runs the
// full sweeps, so every assertion still runs on every input there. tests/README.md lists the
// reduced tests and why.
#pragma once

#include <algorithm>
#include <cstdio>
#include <initializer_list>
#include <string>

#ifndef HB_SANITIZE_BUILD
#define HB_SANITIZE_BUILD 0
#endif

namespace hb::testing {

inline constexpr bool kSanitizeBuild = HB_SANITIZE_BUILD != 0;

// Whether a sweep over named inputs visits `name`: always in the plain build, and under the
// sanitizers only when it is one of `subset`.
inline bool sweptHere(const std::string& name, std::initializer_list<const char*> subset) {
  return !kSanitizeBuild ||
         std::any_of(subset.begin(), subset.end(), [&](const char* s) { return name == s; });
}

// `full` in the plain build, `reduced` under the sanitizers (a count of seeds, starts, points).
template <class T>
T sweepSize(T full, T reduced) {
  return kSanitizeBuild ? reduced : full;
}

// One line in the test's output saying that the sweep was reduced, so a log never hides it.
inline void noteReducedSweep(const char* what) {
  if (kSanitizeBuild) std::printf("sanitizer build: reduced sweep: %s (tests/README.md)\n", what);
}

}  // namespace hb::testing
