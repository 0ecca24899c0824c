include(GoogleTest)

# ctest -j starts the tests of highest COST first. A fresh tree (CI) has no
# Testing/Temporary/CTestCostData.txt yet, so without these the longest tests would start in glob
# order, the last ones alone at the end. Roughly the longest test of the file under ASan, in s
# (tests/README.md); every test of the file gets it.
set(HB_TEST_COST_test_trap_search 170)
set(HB_TEST_COST_test_suite 130)
set(HB_TEST_COST_test_cli 110)
set(HB_TEST_COST_test_map_validation 70)
set(HB_TEST_COST_test_replanning 60)
set(HB_TEST_COST_test_blade_hybrid 60)
set(HB_TEST_COST_test_tolerance_targets 50)
set(HB_TEST_COST_test_input_identity 45)
set(HB_TEST_COST_test_support_pairs 50)
set(HB_TEST_COST_test_potential_field 40)
set(HB_TEST_COST_test_planner 40)

# One test executable per file tests/test_<unit>.cpp, linked against every project library.
# HB_SANITIZE_BUILD (tests/sanitizer_build.hpp): the few sweeps reduced under the sanitizers.
file(GLOB HB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${HB_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE hb_cli GTest::gtest_main GTest::gmock Threads::Threads
                                        hb_warnings)
  target_compile_definitions(${name} PRIVATE
    HB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HB_BINARY="$<TARGET_FILE:hybridbench>"
    HB_SANITIZE_BUILD=$<BOOL:${HB_SANITIZE}>)
  set(cost 0)
  if(DEFINED HB_TEST_COST_${name})
    set(cost ${HB_TEST_COST_${name}})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 COST ${cost})
endforeach()

# The whole Example 5.1 pipeline through the executable and the plotting script.
add_test(NAME example51_pipeline
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/example51_pipeline.sh $<TARGET_FILE:hybridbench>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(example51_pipeline PROPERTIES TIMEOUT 300 COST 35)

# The suite plotting script on a tiny hand-written result directory (figures, report, errors).
add_test(NAME plot_suite_script
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_suite.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(plot_suite_script PROPERTIES TIMEOUT 300)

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
