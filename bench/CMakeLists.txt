# hb_cli: the command-line application's pieces (option parsing, commands), as a library so
# tests can call them; hybridbench: the executable; hb_micro: the micro-benchmarks.
file(GLOB HB_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(FILTER HB_CLI_SOURCES EXCLUDE REGEX "main\\.cpp$")
add_library(hb_cli ${HB_CLI_SOURCES})
target_link_libraries(hb_cli PUBLIC hb_suite CLI11::CLI11 PRIVATE hb_warnings)
hb_precompile(hb_cli <CLI/CLI.hpp> <nlohmann/json.hpp>)
target_compile_definitions(hb_cli PRIVATE HB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(hybridbench cli/main.cpp)
target_link_libraries(hybridbench PRIVATE hb_cli hb_warnings)

if(HB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB HB_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/micro/*.cpp)
  add_executable(hb_micro ${HB_BENCH_SOURCES})
  target_link_libraries(hb_micro PRIVATE hb_suite benchmark::benchmark hb_warnings)
  hb_precompile(hb_micro <benchmark/benchmark.h>)
  target_compile_definitions(hb_micro PRIVATE HB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
