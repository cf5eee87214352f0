# The TSan build's canary (tests/tsan/tsan_canary.cpp): it races in pronk_gait's code on
# purpose, and passes only if ThreadSanitizer reports that race with pronk's frame on the
# stack. It proves the tsan stage of scripts/test can fail: the instrumentation reaches
# pronk's libraries and tests/tsan.supp does not hide their races. Without TSan it would
# exit 0 quietly, so only the TSan build registers it.
if(PRONK_TSAN)
  add_executable(tsan_canary tsan/tsan_canary.cpp)
  target_link_libraries(tsan_canary PRIVATE pronk_gait)
  add_test(NAME tsan_canary COMMAND tsan_canary)
  # The report must name the racing pronk function; the exit code (66 under TSan) is not
  # looked at, so a crash without a report fails.
  set_tests_properties(tsan_canary PROPERTIES LABELS "tsan;canary" TIMEOUT 60
    PASS_REGULAR_EXPRESSION "WARNING: ThreadSanitizer: data race.*pronk::gait::ContactStrip::add")
endif()
