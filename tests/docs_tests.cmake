# The documentation's relative links and anchors resolve, and README.md stays a landing page of at
# most 350 lines (tests/docs/check_links.py; needs only a Python 3 interpreter, no GL).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME docs-links COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/docs/check_links.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs-links PROPERTIES LABELS "unit;docs")
endif()
