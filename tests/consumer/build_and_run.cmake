# Builds tests/consumer one way and runs its program:
#   cmake -DMODE=installed|subdirectory -DSOURCE=<synvis source> -DBUILD=<synvis build> -DWORK=<scratch> -P build_and_run.cmake
# installed:    `cmake --install` of BUILD into WORK/prefix, then find_package against that prefix;
# subdirectory: add_subdirectory(SOURCE) from the consumer's own build.
foreach(variable MODE SOURCE BUILD WORK)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "build_and_run.cmake: -D${variable}=... is missing")
  endif()
endforeach()

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
set(consumer_build ${WORK}/build)
if(MODE STREQUAL "installed")
  run_step("cmake --install" ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix)
  foreach(installed include/synvis/synvis.hpp include/synvis/version.hpp lib/cmake/synvis/synvisConfig.cmake
                    lib/cmake/synvis/synvisConfigVersion.cmake lib/pkgconfig/synvis.pc bin/synvis)
    if(NOT EXISTS ${WORK}/prefix/${installed})
      message(FATAL_ERROR "cmake --install did not install ${installed}")
    endif()
  endforeach()
  # Nothing internal is installed: the public headers include only <synvis/...>, GLM and the standard library.
  file(GLOB headers ${WORK}/prefix/include/synvis/*.hpp)
  foreach(header ${headers})
    file(STRINGS ${header} internal REGEX "#include \"(core|backends|legacy)/")
    if(internal)
      message(FATAL_ERROR "${header} includes an internal header: ${internal}")
    endif()
  endforeach()
  set(configure_args -DCMAKE_PREFIX_PATH=${WORK}/prefix)
  # pkg-config's way too: synvis.pc alone must be enough to compile and link the example.
  find_program(PKG_CONFIG_EXECUTABLE pkg-config REQUIRED)
  run_step("pkg-config synvis" ${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${WORK}/prefix/lib/pkgconfig
           ${PKG_CONFIG_EXECUTABLE} --cflags --libs --static synvis)
  separate_arguments(pc_flags UNIX_COMMAND "${step_output}")
  find_program(CXX_COMPILER NAMES c++ g++ clang++ REQUIRED)
  file(MAKE_DIRECTORY ${WORK}/pkg-config)
  run_step("compiling first_query with pkg-config's flags" ${CXX_COMPILER} -std=c++17
           ${SOURCE}/examples/first_query/first_query.cpp -o ${WORK}/pkg-config/first_query ${pc_flags})
  run_step("running the pkg-config build of first_query" ${WORK}/pkg-config/first_query)
  if(NOT step_output MATCHES "figure: [0-9]+ of [0-9]+ pixels visible")
    message(FATAL_ERROR "first_query (pkg-config) printed no count:\n${step_output}")
  endif()
elseif(MODE STREQUAL "subdirectory")
  set(configure_args -DSYNVIS_SOURCE=${SOURCE})
else()
  message(FATAL_ERROR "MODE must be installed or subdirectory, not '${MODE}'")
endif()

run_step("configuring the consumer" ${CMAKE_COMMAND} -S ${SOURCE}/tests/consumer -B ${consumer_build}
         -DCMAKE_BUILD_TYPE=Release ${configure_args})
include(ProcessorCount)
ProcessorCount(jobs)
run_step("building the consumer" ${CMAKE_COMMAND} --build ${consumer_build} -j ${jobs})
run_step("running the consumer's first_query" ${consumer_build}/first_query)
message(STATUS "first_query (${MODE}):\n${step_output}")
if(NOT step_output MATCHES "figure: [0-9]+ of [0-9]+ pixels visible")
  message(FATAL_ERROR "first_query printed no count:\n${step_output}")
endif()
