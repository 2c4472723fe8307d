# The report pages (report.html) of a small batch, its runs and a sweep, opened in Debian's
# headless chromium (chromium-driver + python3-selenium): no console errors, every image and link
# resolves, the tables' numbers equal summary.json / metrics.json / sweep.csv. Skipped (77) where
# chromium cannot run. Debian's python3, as `tacsim report` uses it.
find_program(TACSIM_REPORT_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT TACSIM_REPORT_PYTHON)
  find_program(TACSIM_REPORT_PYTHON NAMES python3)
endif()
add_test(NAME report.pages_in_chromium
  COMMAND ${TACSIM_REPORT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_report_pages.py
          $<TARGET_FILE:tacsim> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(report.pages_in_chromium PROPERTIES LABELS integration TIMEOUT 240
                     SKIP_RETURN_CODE 77)
