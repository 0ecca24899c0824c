# hb_app: the command-line application's pieces (option parsing, problem factories, writers),
# as a library so tests can call them; hybridbench: the executable.
file(GLOB HB_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(FILTER HB_APP_SOURCES EXCLUDE REGEX "main\\.cpp$")
add_library(hb_app ${HB_APP_SOURCES})
target_link_libraries(hb_app PUBLIC hb_planners hb_controllers hb_environments hb_core nlohmann_json::nlohmann_json
                             CLI11::CLI11 Threads::Threads PRIVATE hb_warnings)

add_executable(hybridbench cli/main.cpp)
target_link_libraries(hybridbench PRIVATE hb_suite hb_warnings)

if(HB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB HB_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/micro/*.cpp)
  add_executable(hb_micro ${HB_BENCH_SOURCES})
  target_link_libraries(hb_micro PRIVATE hb_suite benchmark::benchmark hb_warnings)
  target_compile_definitions(hb_micro PRIVATE HB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
