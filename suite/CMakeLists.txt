# hb_suite: benchmark suites - suite files, the plan, the runner (threads, resume, shards),
# merging, result files and the OMPL benchmark log; used by the `run`, `merge` and `plot`
# commands of the executable.
find_package(fcl REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of the inputs (input_identity)
find_package(Git QUIET)
set(HB_GIT_COMMIT "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} describe --always --dirty
                  OUTPUT_VARIABLE HB_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
file(GLOB HB_SUITE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hb_suite ${HB_SUITE_SOURCES})
target_link_libraries(hb_suite PUBLIC hb_experiment PRIVATE fcl OpenSSL::Crypto hb_warnings)
hb_precompile(hb_suite <nlohmann/json.hpp>)
target_compile_definitions(hb_suite PRIVATE HB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                            HB_GIT_COMMIT="${HB_GIT_COMMIT}")
