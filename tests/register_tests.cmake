# One ctest entry per doctest test suite, so a failure names its area and suites run apart. Every
# entry has a label saying its tier (docs/design.md, "Tests in two tiers"):
#   unit  needs no GL context: `ctest -L unit` passes on a machine with no GL at all;
#   gl    needs one: each case skips, naming what is missing, where none can be made here.
# An area with both tiers has two suites, NAME (unit) and NAME-gl. A run whose every case skipped
# exits 77, which SKIP_RETURN_CODE makes a skip in ctest (tests/support/skips.hpp, test_main.cpp).
#   synvis_add_suite(NAME LABEL unit|gl [SUITE doctest-suite] [ENVIRONMENT VAR=VALUE...] [UNSET VAR...]
#                    [ARGS doctest-args...])
# Whatever the developer's shell has set for an UNSET variable is removed first (ENVIRONMENT_MODIFICATION,
# applied after ENVIRONMENT), then the entry's own ENVIRONMENT applies.
function(synvis_add_suite name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "LABEL;SUITE" "ENVIRONMENT;UNSET;ARGS")
  if(NOT ARG_LABEL MATCHES "^(unit|gl)$")
    message(FATAL_ERROR "ctest entry ${name}: LABEL must be unit or gl, not '${ARG_LABEL}'")
  endif()
  if(NOT ARG_SUITE)
    set(ARG_SUITE ${name})
  endif()
  add_test(NAME ${name} COMMAND synvis_tests --test-suite=${ARG_SUITE} --no-intro ${ARG_ARGS})
  set(unset_list "")
  foreach(variable ${ARG_UNSET})
    list(APPEND unset_list "${variable}=unset:")
  endforeach()
  set_tests_properties(${name} PROPERTIES LABELS ${ARG_LABEL} SKIP_RETURN_CODE 77)
  if(ARG_ENVIRONMENT)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${ARG_ENVIRONMENT}")
  endif()
  if(unset_list)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT_MODIFICATION "${unset_list}")
  endif()
endfunction()

# No GL: the scene and its files, the core's encodings, the planner, the ground truths.
synvis_add_suite(scene LABEL unit)
synvis_add_suite(core LABEL unit)
synvis_add_suite(planner LABEL unit)
synvis_add_suite(truth LABEL unit)
synvis_add_suite(library LABEL unit)
# What the fuzz targets found (fuzz/corpus/*/regression-*), and the whole corpus replayed.
synvis_add_suite(fuzz-regressions LABEL unit)

# Context providers: the table and its bad input; each provider's contexts.
synvis_add_suite(contexts LABEL unit)
synvis_add_suite(contexts-gl LABEL gl)

# Every back end, context and reduction against the truths.
synvis_add_suite(backends LABEL gl)
synvis_add_suite(library-gl LABEL gl)
# Reversed Z with 32-bit float depth on fbo-mrt against its 24-bit path.
synvis_add_suite(depth-gl LABEL gl)

# The command line: its renderings and bad input; its runs.
synvis_add_suite(cli LABEL unit)
synvis_add_suite(cli-gl LABEL gl)

# The SynVision demo under an X server (Xvfb where there is no display): its screenshot and counts.
synvis_add_suite(demo LABEL gl)

# The hazy truth's own cases; the hazy algorithm (and shadow planning) on every combination.
synvis_add_suite(hazy LABEL unit)
synvis_add_suite(hazy-gl LABEL gl)

# The reductions' arithmetic; every reduction strategy on a context.
synvis_add_suite(reductions LABEL unit)
synvis_add_suite(reductions-gl LABEL gl)

# The bench suite: auto reduction (default table, calibration), the benchmark scene and commands.
# SYNVIS_CALIBRATION points at a scratch file so that no test reads or writes the user's cache (the
# cases set their own scratch paths as well).
synvis_add_suite(bench LABEL unit ENVIRONMENT "SYNVIS_CALIBRATION=${PROJECT_BINARY_DIR}/bench-test-calibration.json")
synvis_add_suite(bench-gl LABEL gl ENVIRONMENT "SYNVIS_CALIBRATION=${PROJECT_BINARY_DIR}/bench-test-calibration.json")

# The ray-casting peer (raycast/ and `synvis bench accuracy --quick`); needs Embree.
if(SYNVIS_WITH_EMBREE)
  synvis_add_suite(raycast LABEL unit)
  synvis_add_suite(raycast-gl LABEL gl)
endif()

# Suites that need an environment read once per process (Mesa's version overrides at context creation,
# the SYNVIS_DISABLE mask), each in its own ctest entry. Their suites are skipped in a plain
# `synvis_tests` run; the entry passes --no-skip.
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

synvis_add_suite(legacy-gl21 LABEL gl ENVIRONMENT ${SYNVIS_MESA_GL21} UNSET SYNVIS_DISABLE ARGS --no-skip)
synvis_add_suite(legacy-gl21-large LABEL gl ENVIRONMENT ${SYNVIS_MESA_GL21} UNSET SYNVIS_DISABLE ARGS --no-skip)
synvis_add_suite(legacy-gl15 LABEL gl ENVIRONMENT ${SYNVIS_MESA_GL15}
  UNSET MESA_GLSL_VERSION_OVERRIDE SYNVIS_DISABLE ARGS --no-skip)
# The capability mask on the unmodified context: in SessionOptions::disable, then in the environment.
synvis_add_suite(capability-mask LABEL gl UNSET ${SYNVIS_MESA_OVERRIDES} SYNVIS_DISABLE
  ARGS --no-skip "--test-case-exclude=SYNVIS_DISABLE*")
synvis_add_suite(capability-mask-env LABEL gl SUITE capability-mask
  ENVIRONMENT "SYNVIS_DISABLE=framebuffer_object,texture_float" UNSET ${SYNVIS_MESA_OVERRIDES}
  ARGS --no-skip "--test-case=SYNVIS_DISABLE*")

# Leaks and growth a long-running host relies on: GL objects and memory over many frames and many
# sessions made and destroyed (each back end on a context it runs on). The unmodified context.
synvis_add_suite(growth LABEL gl UNSET ${SYNVIS_MESA_OVERRIDES} SYNVIS_DISABLE)

# Batched frames: the packer (unit); batched counts against one at a time and the truth, the world (gl).
synvis_add_suite(frame LABEL unit)
synvis_add_suite(frame-gl LABEL gl)

# Detection levels: the model, the sensor table and the scene file's parameters (unit); apparent
# contrast and levels measured on a context, the world's thread rule (gl); `synvis batch`: its
# --shard parsing and option errors (unit), its runs (gl).
synvis_add_suite(detection LABEL unit)
synvis_add_suite(detection-gl LABEL gl)
synvis_add_suite(batch LABEL unit)
synvis_add_suite(batch-cli LABEL gl)

# Levels of detail: simplification, measured errors and the level choice (unit); counts within the
# silhouette band the bound allows, bound 0 exact, batched equal to one at a time (gl).
synvis_add_suite(lod LABEL unit)
synvis_add_suite(lod-gl LABEL gl)

# Supersampling (--samples N): the grids, sample rectangles in pixels, the CLI's refusal (unit); counts
# in samples against grid points inside a projected box on every back end, one sample equal to the
# default, batched equal to one at a time, the JSON key, the size limit (gl).
synvis_add_suite(samples LABEL unit)
synvis_add_suite(samples-gl LABEL gl)

# Back end raycast (Embree rays, no GL context): counts against the analytic, hazy and Embree truths,
# batched frames, samples, levels of detail, threads (unit: it needs no GL); against fbo-mrt at edge
# pixels, and the CLI where no EGL can load (gl).
synvis_add_suite(raycast-backend LABEL unit)
synvis_add_suite(raycast-backend-gl LABEL gl)

# glTF 2.0 in the scene file (imports and the "gltf" mesh kind) and heightfield terrain: what the
# readers make of tests/data/gltf and tests/data/heightfield against hand-computed truths, and hostile
# files refused (unit); counts against the same scenes written with boxes and OBJ files (gl).
synvis_add_suite(gltf LABEL unit)
synvis_add_suite(gltf-gl LABEL gl)
synvis_add_suite(heightfield LABEL unit)
synvis_add_suite(heightfield-gl LABEL gl)
