# The Python tools of the reproduction (tools/tunerpy, tools/plot, tools/reproduce). They need a
# python3 with SciPy and matplotlib: Debian's (tools/setup.sh installs python3-scipy and
# python3-matplotlib); a python3 earlier on PATH (pyenv, venv) may lack them.
find_program(TUNER_REPRO_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT TUNER_REPRO_PYTHON)
  find_program(TUNER_REPRO_PYTHON NAMES python3)
endif()
if(TUNER_REPRO_PYTHON)
  execute_process(COMMAND ${TUNER_REPRO_PYTHON} -c "import scipy, matplotlib"
                  RESULT_VARIABLE repro_imports OUTPUT_QUIET ERROR_QUIET)
endif()
if(NOT TUNER_REPRO_PYTHON OR NOT repro_imports EQUAL 0)
  message(WARNING "tests/repro: no python3 with scipy and matplotlib (run tools/setup.sh); "
                  "the repro tests will fail")
endif()

add_test(NAME repro_stats
  COMMAND ${TUNER_REPRO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/stats_test.py -v)
add_test(NAME repro_plot
  COMMAND ${TUNER_REPRO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/plot_test.py -v
          --tuner $<TARGET_FILE:tuner> --work-dir ${CMAKE_CURRENT_BINARY_DIR}/plot_test)
set_tests_properties(repro_stats PROPERTIES TIMEOUT 120)
# repro_plot starts about 20 Python processes that import SciPy and matplotlib, and tunes small
# reports: 70 s alone on a loaded 2-core machine, over 120 s beside the rest of the suite at -j2.
set_tests_properties(repro_plot PROPERTIES TIMEOUT 300)
add_test(NAME repro_docs
  COMMAND ${TUNER_REPRO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs_test.py -v)
set_tests_properties(repro_docs PROPERTIES TIMEOUT 60)
# Figures that say what they show (issue 17, point 3), on the figures' matplotlib objects.
add_test(NAME repro_plot_marks
  COMMAND ${TUNER_REPRO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/plot_marks_test.py -v
          --tuner $<TARGET_FILE:tuner> --work-dir ${CMAKE_CURRENT_BINARY_DIR}/plot_marks_test)
set_tests_properties(repro_plot_marks PROPERTIES TIMEOUT 300)

# Figures fit for a paper (issue 29, part 1): per-report limits in each report's colour, the
# settings caption, readable log ticks, clipping, campaign input, options, bad input.
add_test(NAME repro_plot_paper
  COMMAND ${TUNER_REPRO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/plot_paper_test.py -v
          --tuner $<TARGET_FILE:tuner> --work-dir ${CMAKE_CURRENT_BINARY_DIR}/plot_paper_test)
set_tests_properties(repro_plot_paper PROPERTIES TIMEOUT 400)
