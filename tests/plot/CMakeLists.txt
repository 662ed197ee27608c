# tools/plot.py on the fixtures in data/: every figure is written and is a plot (plot.figures), and
# bad input gives one line and exit code 2 (plot.errors). See check_plots.py.
#
# The tests use the first python3 that imports matplotlib and numpy (stringbed_find_python).
stringbed_find_python(stringbed_plot_python "matplotlib, numpy")

foreach(kind figures errors)
  add_test(NAME plot.${kind}
    COMMAND ${stringbed_plot_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_plots.py
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${kind} ${kind})
  set_tests_properties(plot.${kind} PROPERTIES LABELS plot TIMEOUT 600
                       ENVIRONMENT "MPLBACKEND=Agg;MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/mplconfig")
endforeach()
