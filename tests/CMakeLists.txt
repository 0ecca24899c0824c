include(GoogleTest)

# Two test executables hold every tests/test_<unit>.cpp (one file per unit): hb_allocation_tests
# the files that assert "no heap allocation", linked with the counting operator new of
# allocation_counter.cpp; hb_tests all others, which keep the sanitizers' operator new and its
# new/delete mismatch checks. Two links instead of one per unit file: in the sanitizer tree each
# link of the whole stack cost about as much as compiling a unit (tests/README.md, "CI budget").
# HB_SANITIZE_BUILD (tests/sanitizer_build.hpp): the few sweeps reduced under the sanitizers.
set(HB_ALLOCATION_TEST_SOURCES test_allocation.cpp test_avoidance_hybrid.cpp test_cbf_qp.cpp
                               test_obstacle_field.cpp)
file(GLOB HB_TEST_SOURCES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} test_*.cpp)
list(REMOVE_ITEM HB_TEST_SOURCES ${HB_ALLOCATION_TEST_SOURCES})
add_executable(hb_tests ${HB_TEST_SOURCES})
add_executable(hb_allocation_tests ${HB_ALLOCATION_TEST_SOURCES} allocation_counter.cpp)
foreach(t hb_tests hb_allocation_tests)
  target_link_libraries(${t} PRIVATE hb_cli GTest::gtest_main GTest::gmock Threads::Threads
                                     hb_warnings)
  target_compile_definitions(${t} PRIVATE
    HB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HB_BINARY="$<TARGET_FILE:hybridbench>"
    HB_SANITIZE_BUILD=$<BOOL:${HB_SANITIZE}>)
  hb_precompile(${t} <gtest/gtest.h> <gmock/gmock.h>)
  # The test units build at their tree's optimisation level: at -O0 they halved the sanitizer
  # tree's test compile time, but the inline functions and templates of the library headers they
  # instantiate are then -O0 copies, which the linker may keep for the library too (a 3-D
  # construction test ran 9x slower); tests/README.md, "CI budget".
  # Every TEST is one ctest test; test_properties.cmake labels each `unit` or `sweep` and gives
  # the long tests a COST, reading the discovered lists ${t}_TESTS.
  # NO_PRETTY_VALUES: parameterised tests keep their gtest names (pointers in a printed value
  # would rename them from build to build).
  gtest_discover_tests(${t} TEST_LIST ${t}_TESTS DISCOVERY_TIMEOUT 120 NO_PRETTY_VALUES
                       PROPERTIES TIMEOUT 600)
endforeach()
# test_properties.cmake also needs the executables and their working directory (its batches).
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_executables.cmake CONTENT
"set(hb_tests_EXECUTABLE [==[$<TARGET_FILE:hb_tests>]==])
set(hb_allocation_tests_EXECUTABLE [==[$<TARGET_FILE:hb_allocation_tests>]==])
set(hb_tests_WORKING_DIRECTORY [==[${CMAKE_CURRENT_BINARY_DIR}]==])
")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
             ${CMAKE_CURRENT_BINARY_DIR}/test_executables.cmake
             ${CMAKE_CURRENT_SOURCE_DIR}/test_properties.cmake)

# The whole Example 5.1 pipeline through the executable and the plotting script.
add_test(NAME example51_pipeline
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/example51_pipeline.sh $<TARGET_FILE:hybridbench>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(example51_pipeline PROPERTIES TIMEOUT 300 COST 35 LABELS e2e)

# The suite plotting script on a tiny hand-written result directory (figures, report, errors).
add_test(NAME dimension_twins
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_dimension_twins.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(dimension_twins PROPERTIES TIMEOUT 60 LABELS unit)

# Every repository path a Markdown document names in backquotes exists.
add_test(NAME doc_paths COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_doc_paths.py
                                ${PROJECT_SOURCE_DIR})
set_tests_properties(doc_paths PROPERTIES TIMEOUT 60 LABELS unit)

add_test(NAME plot_suite_script
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_suite.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(plot_suite_script PROPERTIES TIMEOUT 300 LABELS e2e)

# A real one-node SLURM cluster (Debian's slurm-wlm and munge, started and stopped by the
# script): the smoke suite as 3 array tasks plus the merge job, byte-identical to a local run.
add_test(NAME slurm_cluster
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_cluster.sh $<TARGET_FILE:hybridbench>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_cluster PROPERTIES TIMEOUT 1800 LABELS cluster COST 130)

# The libFuzzer harnesses and their corpus/regression replay (clang builds with -DHB_FUZZ=ON).
if(HB_FUZZ)
  add_subdirectory(fuzz)
endif()
