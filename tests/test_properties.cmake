# Read by ctest (TEST_INCLUDE_FILES, after gtest_discover_tests' lists of the tests of hb_tests
# and hb_allocation_tests): labels and scheduling costs per test, which gtest_discover_tests can only give
# per executable. Every TEST is `unit` but for the sweeps below.
#
# `sweep`: a long test that repeats code the unit tests already run, over every shipped map, many
# seeds, starts or random maps, or once more through the executable (the smoke suite again with
# one thread, in shards, killed and resumed). The README's test command runs them (GCC Release);
# CI's sanitizer step does not: tests/README.md, "CI budget", has the line coverage per library
# under the sanitizers with and without them. A pattern that matches no test stops ctest, so a
# renamed test cannot slip back into the sanitizer step unnoticed.
set(hb_sweeps
  "^TrapSearch\\.TheExecutableRefusesTheTrapInOneLine$"
  "^TrapSearch\\.EveryShippedMapPasses$"
  "^SmokeSuite\\.(TwoShardsMergedGiveTheSameFiles|AKilledRunResumesWithoutLosingOrDuplicatingTrials)$"
  "^SmokeSuite\\.(OneThreadGivesTheSameFiles|ASecondRunOnTheSameDirectoryIsRefusedWhileTheFirstRuns)$"
  "^SmokeSuite\\.(ThePlotStepDrawsItsFiguresAndReport|TheOmplLogBecomesADatabaseWithOneRowPerTrial)$"
  "^CliEnv\\.CheckEnvAcceptsThePaperMapAndRefusesTheTrapForTheHybrid$"
  "^ToleranceTargets\\.HybridSurvivesTheAdversariesUpToItsMargins$"
  "^SupportPairs\\.SameAsEveryPairOnRandomMaps$"
  "^AcceptedEdges\\.CheckEnvFinishesOnDegenerateButValidInput$"
  "^Replanning\\.HomotopySwitchesFromTheSaddleStarts$"
  "^BladeHybrid\\.RunsOnEveryShippedMap$"
  "^PotentialFieldTrap\\.StartGridSucceedsOnlyInPartAndFailuresEndAtTheMinimum$"
  "^PlannerPaths\\.(RRTConnectPathsAreCollisionFreeOnEveryMap|EveryPlannerGivesValidPathsOnPaperAndForest)$"
  "^PlanAndTrack\\.ZeroNoiseReachesTheTargetOnEveryShippedMap$"
  "^CbfQpMaps\\.NeverCollidesOnClutterAndForest$"
  "^ReisEquilibrium\\.EveryNoiseModelOnTheStartGrid$"
  "^OwnBoundaries\\.TheCoarseSearchFindsTheFineSearchsSaddles$"
  "^OwnBoundaries3d\\.TheSeededSearchFindsTheFineSearchsSaddles$"
  # whole suites through the executable; the smoke and result-directory suites run the same
  # nominal scoring under the sanitizers
  "^ToleranceRun\\..*$"
  # the same closed-form check for other (mu, lambda): the first instance stays a unit test
  "^MuLambda/Example51Margins\\.MatchApolloniusCircles/[1-9][0-9]*$"
)

# COST: ctest -j starts the tests of highest cost first. A fresh tree (CI) has no
# Testing/Temporary/CTestCostData.txt, so without these the longest tests would start in name
# order, some of them alone at the end. The values are about the test's seconds under the
# sanitizers (tests/README.md, "CI budget"); the sweeps, longest in the Release build, go first.
set(hb_costs
  "^TrapSearch\\.FindsTheNotchTrapWithoutACriticalPoint$=75"
  "^SmokeSuite\\.EveryContenderFamilyAndNoiseModelRan$=55"
  "^InputIdentityTest\\.(MergeRefusesShards|OnChangeRestart|RecordsTheSuite)=40"
  "^PlannerDeterminism\\.SameSeedSamePathSequentialAndConcurrent$=40"
  "^CliEnv\\.CheckEnvReportsPerObstacleWidthsOnlyWhereObstaclesAreClose$=35"
  "^Suite3d\\.OneAndTwoThreadsWriteTheSameTrials$=35"
  "^PlannerPaths\\.ClearanceObjectiveGivesValidPaths$=30"
  "^NavigationFunction\\.(Below|Above)TheThreshold=30"
  "^Cli\\.MarginsJson$=30"
  "^SuitePlanLimits\\.TheShippedSuitesAreWithinTheLimits$=45"
)

# HB_CTEST_BATCH=1 in ctest's environment (scripts/test.sh, .ci/run): the unit tests without a
# COST run one process per executable and GoogleTest suite, as a test named `<Suite>:batch`
# labelled `unit`, and their one-test entries are labelled `batched` (run ctest with
# -LE batched). A process start costs 0.07 s in the Release build and 0.2 s under the
# sanitizers, more than most unit tests take. Without the variable every TEST stays one ctest test.
set(hb_batch OFF)
if("$ENV{HB_CTEST_BATCH}" STREQUAL "1")
  set(hb_batch ON)
endif()

# The batches that take longer than their test count says (seconds under the sanitizers): a
# fixture that builds shards, or many runs of the executable.
set(hb_batch_costs "ResultDirectory=40" "All/BadInputCatalogue=40" "ObstacleDistance=35"
                   "NarrowGap=26" "DistanceBetweenZeroSets=25" "Example51=22" "CliEnv=20"
                   "Worst/InputLimits=20")

set(hb_unmatched ${hb_sweeps})
foreach(hb_exe IN ITEMS hb_tests hb_allocation_tests)
  set(hb_batch_suites "")
  foreach(hb_test IN LISTS ${hb_exe}_TESTS)
    set(hb_label unit)
    set(hb_costed OFF)
    foreach(hb_pattern IN LISTS hb_sweeps)
      if(hb_test MATCHES "${hb_pattern}")
        set(hb_label sweep)
        set_tests_properties("${hb_test}" PROPERTIES COST 100)
        list(REMOVE_ITEM hb_unmatched "${hb_pattern}")
      endif()
    endforeach()
    foreach(hb_entry IN LISTS hb_costs)
      string(REGEX MATCH "^(.*)=([0-9]+)$" hb_ignored "${hb_entry}")
      if(hb_test MATCHES "${CMAKE_MATCH_1}")
        set_tests_properties("${hb_test}" PROPERTIES COST ${CMAKE_MATCH_2})
        set(hb_costed ON)
      endif()
    endforeach()
    if(hb_batch AND hb_label STREQUAL "unit" AND NOT hb_costed AND NOT hb_test MATCHES "DISABLED_")
      string(REGEX MATCH "^[^.]+" hb_suite "${hb_test}")
      if(NOT DEFINED "hb_batch_${hb_suite}")
        list(APPEND hb_batch_suites "${hb_suite}")
      endif()
      list(APPEND "hb_batch_${hb_suite}" "${hb_test}")
      set(hb_label batched)
    endif()
    set_tests_properties("${hb_test}" PROPERTIES LABELS ${hb_label})
  endforeach()
  foreach(hb_suite IN LISTS hb_batch_suites)
    list(JOIN "hb_batch_${hb_suite}" ":" hb_filter)
    add_test("${hb_suite}:batch" "${${hb_exe}_EXECUTABLE}" "--gtest_filter=${hb_filter}")
    # COST: a fifth of its number of tests (about their seconds under the sanitizers), so that
    # the larger batches start before the small ones and after the long tests costed above.
    list(LENGTH "hb_batch_${hb_suite}" hb_count)
    math(EXPR hb_cost "${hb_count} / 5 + 1")
    foreach(hb_entry IN LISTS hb_batch_costs)
      string(REGEX MATCH "^(.*)=([0-9]+)$" hb_ignored "${hb_entry}")
      if(hb_suite STREQUAL CMAKE_MATCH_1)
        set(hb_cost ${CMAKE_MATCH_2})
      endif()
    endforeach()
    set_tests_properties("${hb_suite}:batch" PROPERTIES LABELS unit TIMEOUT 600 COST ${hb_cost}
                         WORKING_DIRECTORY "${hb_tests_WORKING_DIRECTORY}")
    unset("hb_batch_${hb_suite}")
  endforeach()
endforeach()
if(hb_tests_TESTS AND hb_unmatched)
  message(FATAL_ERROR "tests/test_properties.cmake: no test matches the sweep pattern(s) "
                      "${hb_unmatched}: a test was renamed or removed; update the list")
endif()
