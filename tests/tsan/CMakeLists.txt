# ThreadSanitizer builds only (the tsan preset): the canary proves that a race in vmsim's code is
# reported despite the suppressions of tests/tsan_suppressions.txt (run with the tsan test preset,
# whose TSAN_OPTIONS name that file). It passes when ThreadSanitizer reports the race in canary.cpp.
add_executable(tsan_canary canary.cpp)
target_link_libraries(tsan_canary PRIVATE vmsim_dds vmsim_warnings)
target_compile_definitions(tsan_canary PRIVATE VMSIM_TEST_DOMAIN_TSAN_CANARY=${VMSIM_TEST_DOMAIN_TSAN_CANARY})
add_test(NAME tsan.canary COMMAND tsan_canary)
set_tests_properties(tsan.canary PROPERTIES LABELS threads TIMEOUT 60
  PASS_REGULAR_EXPRESSION "SUMMARY: ThreadSanitizer: data race [^\n]*tests/tsan/canary.cpp")
vmsim_threads_targets(tsan_canary)
