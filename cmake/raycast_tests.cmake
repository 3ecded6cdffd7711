# ctest entry for the ray-casting peer (raycast/ and `synvis bench accuracy --quick`); needs Embree.
if(SYNVIS_WITH_EMBREE)
  add_test(NAME raycast COMMAND synvis_tests --test-suite=raycast --no-intro)
  set_tests_properties(raycast PROPERTIES SKIP_RETURN_CODE 77)
endif()
