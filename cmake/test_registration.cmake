# One ctest entry per doctest test suite, so a failure names its area and suites run apart.
set(SYNVIS_TEST_SUITES scene contexts gl truth backends cli)
foreach(suite ${SYNVIS_TEST_SUITES})
  add_test(NAME ${suite} COMMAND synvis_tests --test-suite=${suite} --no-intro)
  set_tests_properties(${suite} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
