# One ctest entry per doctest test suite, so a failure names its area and suites run apart.
set(SYNVIS_TEST_SUITES scene contexts truth backends cli)
foreach(suite ${SYNVIS_TEST_SUITES})
  add_test(NAME ${suite} COMMAND synvis_tests --test-suite=${suite} --no-intro)
  set_tests_properties(${suite} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

# Suites that need an environment read once per process (Mesa's version overrides at context creation,
# the SYNVIS_DISABLE mask), each in its own ctest entry. Their suites are skipped in a plain
# `synvis_tests` run; the entry passes --no-skip. Whatever the developer's shell has set is removed
# first (ENVIRONMENT_MODIFICATION, applied after ENVIRONMENT), then the entry's own ENVIRONMENT applies.
#   synvis_add_environment_test(NAME SUITE [ENVIRONMENT VAR=VALUE...] [UNSET VAR...] [ARGS doctest-args...])
function(synvis_add_environment_test name suite)
  cmake_parse_arguments(PARSE_ARGV 2 ARG "" "" "ENVIRONMENT;UNSET;ARGS")
  add_test(NAME ${name} COMMAND synvis_tests --test-suite=${suite} --no-skip --no-intro ${ARG_ARGS})
  set(unset_list "")
  foreach(variable ${ARG_UNSET})
    list(APPEND unset_list "${variable}=unset:")
  endforeach()
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "${ARG_ENVIRONMENT}"
                                          ENVIRONMENT_MODIFICATION "${unset_list}")
endfunction()

set(SYNVIS_MESA_OVERRIDES MESA_GL_VERSION_OVERRIDE MESA_GLSL_VERSION_OVERRIDE MESA_EXTENSION_OVERRIDE)
# GL 2.1 + GLSL 1.10 without FBOs or float textures: the rtt-copy era. (Mesa prints "implementation error:
# Invalid GLSL version" once under GLSL 110; harmless, the library takes GL 2.0+ as GLSL 1.10.)
set(SYNVIS_MESA_GL21
  "MESA_GL_VERSION_OVERRIDE=2.1" "MESA_GLSL_VERSION_OVERRIDE=110"
  "MESA_EXTENSION_OVERRIDE=-GL_ARB_framebuffer_object -GL_ARB_texture_float")
# GL 1.5 without any shading language or FBO: fixed function only, the cpu-readback era.
set(SYNVIS_MESA_GL15
  "MESA_GL_VERSION_OVERRIDE=1.5"
  "MESA_EXTENSION_OVERRIDE=-GL_ARB_shading_language_100 -GL_ARB_shader_objects -GL_ARB_vertex_shader -GL_ARB_fragment_shader -GL_ARB_framebuffer_object -GL_EXT_framebuffer_object")

synvis_add_environment_test(legacy-gl21 legacy-gl21 ENVIRONMENT ${SYNVIS_MESA_GL21} UNSET SYNVIS_DISABLE)
synvis_add_environment_test(legacy-gl21-large legacy-gl21-large ENVIRONMENT ${SYNVIS_MESA_GL21} UNSET SYNVIS_DISABLE)
synvis_add_environment_test(legacy-gl15 legacy-gl15 ENVIRONMENT ${SYNVIS_MESA_GL15}
  UNSET MESA_GLSL_VERSION_OVERRIDE SYNVIS_DISABLE)
# The capability mask on the unmodified context: in SessionOptions::disable, then in the environment.
synvis_add_environment_test(capability-mask capability-mask UNSET ${SYNVIS_MESA_OVERRIDES} SYNVIS_DISABLE
  ARGS "--test-case-exclude=SYNVIS_DISABLE*")
synvis_add_environment_test(capability-mask-env capability-mask
  ENVIRONMENT "SYNVIS_DISABLE=framebuffer_object,texture_float" UNSET ${SYNVIS_MESA_OVERRIDES}
  ARGS "--test-case=SYNVIS_DISABLE*")

# The planner, hazy, reduction and bench suites, one ctest entry each.
add_test(NAME planner COMMAND synvis_tests --test-suite=planner --no-intro)
add_test(NAME hazy COMMAND synvis_tests --test-suite=hazy --no-intro)
add_test(NAME reductions COMMAND synvis_tests --test-suite=reductions --no-intro)
set_tests_properties(reductions PROPERTIES SKIP_RETURN_CODE 77)
# The bench suite: auto reduction (default table, calibration), the benchmark scene and commands.
# SYNVIS_CALIBRATION points at a scratch file so that no test reads or writes the user's cache (the
# cases set their own scratch paths as well).
add_test(NAME bench COMMAND synvis_tests --test-suite=bench --no-intro)
set_tests_properties(bench PROPERTIES SKIP_RETURN_CODE 77
  ENVIRONMENT "SYNVIS_CALIBRATION=${PROJECT_BINARY_DIR}/bench-test-calibration.json")
# ctest entry for the ray-casting peer (raycast/ and `synvis bench accuracy --quick`); needs Embree.
if(SYNVIS_WITH_EMBREE)
  add_test(NAME raycast COMMAND synvis_tests --test-suite=raycast --no-intro)
  set_tests_properties(raycast PROPERTIES SKIP_RETURN_CODE 77)
endif()
