# The package as another project meets it: the README's example (examples/first_query) built against
# an installed synvis through find_package, and with synvis added as a sub-directory.
foreach(mode installed subdirectory)
  add_test(NAME package-${mode}
           COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
                   -DWORK=${PROJECT_BINARY_DIR}/package-test-${mode}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/build_and_run.cmake)
  set_tests_properties(package-${mode} PROPERTIES LABELS "package;gl" TIMEOUT 1200)
endforeach()
