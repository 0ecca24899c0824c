# hb_suite: benchmark suites - suite files, the plan, the runner (threads, resume, shards),
# merging, result files and the OMPL benchmark log; used by the `run`, `merge` and `plot`
# commands of the executable.
find_package(fcl REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of the inputs (input_identity)
find_package(Git QUIET)
# The commit the manifest names, re-read at every build (suite/git_commit.cmake).
set(HB_GIT_COMMIT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/hb_git_commit.hpp)
add_custom_target(hb_git_commit
                  COMMAND ${CMAKE_COMMAND} -DGIT=${GIT_EXECUTABLE} -DSRC=${PROJECT_SOURCE_DIR}
                          -DOUT=${HB_GIT_COMMIT_HEADER} -P ${CMAKE_CURRENT_SOURCE_DIR}/git_commit.cmake
                  BYPRODUCTS ${HB_GIT_COMMIT_HEADER}
                  COMMENT "" VERBATIM)
file(GLOB HB_SUITE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hb_suite ${HB_SUITE_SOURCES})
target_link_libraries(hb_suite PUBLIC hb_experiment PRIVATE fcl OpenSSL::Crypto hb_warnings)
hb_precompile(hb_suite <nlohmann/json.hpp>)
add_dependencies(hb_suite hb_git_commit)
target_include_directories(hb_suite PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(hb_suite PRIVATE HB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
