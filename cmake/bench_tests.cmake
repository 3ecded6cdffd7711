# The bench suite: auto reduction (default table, calibration), the benchmark scene and commands.
# SYNVIS_CALIBRATION points at a scratch file so that no test reads or writes the user's cache (the
# cases set their own scratch paths as well).
add_test(NAME bench COMMAND synvis_tests --test-suite=bench --no-intro)
set_tests_properties(bench PROPERTIES SKIP_RETURN_CODE 77
  ENVIRONMENT "SYNVIS_CALIBRATION=${CMAKE_BINARY_DIR}/bench-test-calibration.json")
