# libFuzzer harnesses (see README.md here): built only with -DHB_FUZZ=ON (clang). The project's
# libraries are instrumented by hb_warnings (-fsanitize=fuzzer-no-link plus ASan/UBSan); the
# harnesses link libFuzzer's main with -fsanitize=fuzzer.
set(HB_FUZZ_HARNESSES map suite cli)
foreach(h ${HB_FUZZ_HARNESSES})
  add_executable(fuzz_${h} fuzz_${h}.cpp)
  target_link_libraries(fuzz_${h} PRIVATE hb_cli hb_warnings)
  target_compile_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${h} PRIVATE HB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # Every committed corpus input and reproducer, run once: fixed crashes stay fixed.
  add_test(NAME fuzz_replay_${h}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/replay.sh $<TARGET_FILE:fuzz_${h}>
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h})
  set_tests_properties(fuzz_replay_${h} PROPERTIES
    LABELS fuzz TIMEOUT 600
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp;UBSAN_OPTIONS=print_stacktrace=1")
endforeach()
