cmake_minimum_required(VERSION 3.22)
project(hybridbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HB_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(HB_WERROR "Treat warnings as errors" OFF)
# libFuzzer harnesses (tests/fuzz): clang only; implies HB_SANITIZE. Every project target gets
# coverage instrumentation (-fsanitize=fuzzer-no-link); the harnesses link libFuzzer's main.
option(HB_FUZZ "Build the libFuzzer harnesses in tests/fuzz (clang; implies HB_SANITIZE)" OFF)
if(HB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HB_FUZZ=ON needs clang: configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(HB_SANITIZE ON)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)

# Warnings for the project's own targets only (third-party headers are included as SYSTEM).
add_library(hb_warnings INTERFACE)
target_compile_options(hb_warnings INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 reports -Wrestrict on plain std::string concatenations ("a" + s + "b") at -O3, a false
# positive in libstdc++'s inlined memcpy (GCC bug 105329); it is off for GCC 12 only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(hb_warnings INTERFACE -Wno-restrict)
endif()
if(HB_WERROR)
  target_compile_options(hb_warnings INTERFACE -Werror)
endif()
if(HB_SANITIZE)
  target_compile_options(hb_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                               -fno-sanitize-recover=undefined)
  target_link_options(hb_warnings INTERFACE -fsanitize=address,undefined)
  # UBSan's checks are left out of third-party headers (tests/ubsan_ignorelist.txt): in Eigen's
  # one-line evaluators they stopped clang from inlining, which made the sanitizer tests 10 to 30
  # times slower than Release. ASan still instruments that code.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    target_compile_options(hb_warnings INTERFACE
      -fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/tests/ubsan_ignorelist.txt)
  endif()
endif()
# clang source-based coverage (tests/coverage: the per-library table of tests/README.md).
option(HB_COVERAGE "Instrument for clang source-based coverage (-fprofile-instr-generate)" OFF)
if(HB_COVERAGE)
  target_compile_options(hb_warnings INTERFACE -fprofile-instr-generate -fcoverage-mapping)
  target_link_options(hb_warnings INTERFACE -fprofile-instr-generate)
endif()
if(HB_FUZZ)
  target_compile_options(hb_warnings INTERFACE -fsanitize=fuzzer-no-link
    -fsanitize-coverage-ignorelist=${PROJECT_SOURCE_DIR}/tests/fuzz/coverage_ignorelist.txt)
endif()

# Precompiled headers: nearly every unit includes Eigen and the standard library (100 000 to
# 230 000 preprocessed lines a unit), the CLI units CLI11, the planners OMPL, the tests
# GoogleTest; with them each target parses these once (tests/README.md, "CI budget"). On by
# default for clang only: GCC 12 checks libstdc++ code inlined from a precompiled header as if it
# were not a system header and reports std::string false positives (-Wstringop-overflow,
# -Warray-bounds; GCC bugs 105329, 105651) that -Werror turns into errors. HB_PCH=OFF builds
# without, which also checks that every file includes what it uses.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  option(HB_PCH "Precompile the heavy third-party headers" ON)
else()
  option(HB_PCH "Precompile the heavy third-party headers" OFF)
endif()
set(HB_PCH_COMMON <algorithm> <cmath> <cstdint> <filesystem> <functional> <limits> <map> <memory>
                  <optional> <stdexcept> <string> <utility> <vector> <Eigen/Core> <Eigen/Geometry>)
function(hb_precompile target)
  if(HB_PCH)
    target_precompile_headers(${target} PRIVATE ${HB_PCH_COMMON} ${ARGN})
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(plants)
add_subdirectory(environments)
add_subdirectory(controllers)
add_subdirectory(analysis)
add_subdirectory(planners)
add_subdirectory(construction)
add_subdirectory(contenders)
add_subdirectory(experiment)
add_subdirectory(suite)
add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
