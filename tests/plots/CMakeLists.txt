# The report's plot scripts (scripts/plot_*.py): the minimum-run rule of the bands, the runs set
# apart, and plot_report.py drawing several figures in one interpreter. Debian's python3 (with
# python3-matplotlib and python3-numpy), as `tacsim report` uses it.
find_program(TACSIM_PLOT_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT TACSIM_PLOT_PYTHON)
  find_program(TACSIM_PLOT_PYTHON NAMES python3)
endif()
add_test(NAME plots.plot_scripts_unit
  COMMAND ${TACSIM_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_scripts.py
          ${PROJECT_SOURCE_DIR}/scripts ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(plots.plot_scripts_unit PROPERTIES LABELS unit TIMEOUT 120)
