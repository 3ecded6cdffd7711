# The Python module's pytest suites (tests/python), each file its own ctest entry labelled gl and
# python, run with the module from the build tree (python/CMakeLists.txt lays the package out there)
# and the command line to compare with. Where the module is not built, or the interpreter lacks
# pytest or numpy, each entry is a skip (exit 77) that says why.
#
# python-pip builds the module again through `pip install --no-build-isolation` into a virtual
# environment under the build directory: a full Release build of the library, so it has its own
# long timeout and the extra label pip (`ctest -LE pip` leaves it out).
set(SYNVIS_PYTHON_TEST_FILES api counts world images errors examples dask)

if(TARGET _synvis)
  set(SYNVIS_PYTHON_TEST_INTERPRETER ${SYNVIS_PYTHON_EXECUTABLE})
else()
  set(SYNVIS_PYTHON_TEST_INTERPRETER "")
  if(NOT SYNVIS_BUILD_PYTHON)
    set(SYNVIS_PYTHON_SKIP_REASON "SYNVIS_BUILD_PYTHON is OFF")
  elseif(SYNVIS_PYTHON_NOT_BUILT_REASON)
    set(SYNVIS_PYTHON_SKIP_REASON "${SYNVIS_PYTHON_NOT_BUILT_REASON}")
  else()
    set(SYNVIS_PYTHON_SKIP_REASON "the Python module is not built (python/CMakeLists.txt missing)")
  endif()
endif()

foreach(name ${SYNVIS_PYTHON_TEST_FILES} pip)
  if(SYNVIS_PYTHON_TEST_INTERPRETER)
    add_test(NAME python-${name}
             COMMAND ${SYNVIS_PYTHON_TEST_INTERPRETER} ${CMAKE_CURRENT_SOURCE_DIR}/python/run_pytest.py
                     --package-dir $<TARGET_FILE_DIR:_synvis>/..
                     --cli $<TARGET_FILE:synvis_cli>
                     --source-dir ${PROJECT_SOURCE_DIR}
                     --work-dir ${CMAKE_CURRENT_BINARY_DIR}/python-work/${name}
                     ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${name}.py)
  else()
    add_test(NAME python-${name}
             COMMAND sh -c "echo \"python-${name} skipped: $1\"; exit 77" sh "${SYNVIS_PYTHON_SKIP_REASON}")
  endif()
  set_tests_properties(python-${name} PROPERTIES LABELS "gl;python" SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
set_tests_properties(python-pip PROPERTIES LABELS "gl;python;pip" TIMEOUT 1200)
