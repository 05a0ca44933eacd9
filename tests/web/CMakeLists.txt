# The web manual driven in headless Chromium (run_web_test.sh); skipped where node, Chromium or
# playwright-core are missing. UNBOLT_UPDATE_REFERENCES=1 rewrites its reference screenshots.
add_test(NAME web_manual
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_web_test.sh $<TARGET_FILE:unbolt-cli> ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(web_manual PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 240 LABELS web)
