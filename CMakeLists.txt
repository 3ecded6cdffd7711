cmake_minimum_required(VERSION 3.16)
project(synvis VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(SYNVIS_WITH_OSMESA "OSMesa context provider" ON)
option(SYNVIS_WITH_GLFW "GLFW window context provider" ON)
option(SYNVIS_WITH_GLX "GLX pbuffer context provider (X11; Debian: libx11-dev libglx-dev)" ON)
option(SYNVIS_WITH_EMBREE "Embree ray-casting ground truth and peer" ON)
option(SYNVIS_BUILD_TESTS "doctest unit and end-to-end tests" ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(CLI11 REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
if(SYNVIS_WITH_OSMESA)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
endif()
if(SYNVIS_WITH_GLFW)
  find_package(glfw3 3.3 REQUIRED)
endif()
if(SYNVIS_WITH_GLX)
  pkg_check_modules(X11 REQUIRED IMPORTED_TARGET x11)
  pkg_check_modules(GLX REQUIRED IMPORTED_TARGET glx)
endif()
if(SYNVIS_WITH_EMBREE)
  find_package(embree 3 REQUIRED)
endif()

set(SYNVIS_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)

# Shaders are files in shaders/, turned into string constants at build time so the library
# works from any directory.
file(GLOB SYNVIS_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.glsl)
set(SYNVIS_SHADER_CPP ${CMAKE_BINARY_DIR}/generated/shader_sources.cpp)
add_custom_command(
  OUTPUT ${SYNVIS_SHADER_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${SYNVIS_SHADER_CPP} -DSHADER_DIR=${CMAKE_SOURCE_DIR}/shaders
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${SYNVIS_SHADER_FILES} ${CMAKE_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders")

file(GLOB SYNVIS_CORE_SOURCES CONFIGURE_DEPENDS core/*.cpp)
file(GLOB SYNVIS_GL_SOURCES CONFIGURE_DEPENDS backends/gl/*.cpp)
file(GLOB SYNVIS_BACKEND_SOURCES CONFIGURE_DEPENDS backends/*.cpp backends/fbo_mrt/*.cpp backends/rtt_copy/*.cpp
  backends/cpu_readback/*.cpp)
set(SYNVIS_CONTEXT_SOURCES
  backends/context/context_registry.cpp
  backends/context/egl_common.cpp
  backends/context/egl_surfaceless_context.cpp
  backends/context/egl_device_context.cpp
  legacy/egl_pbuffer_context.cpp)
if(SYNVIS_WITH_OSMESA)
  list(APPEND SYNVIS_CONTEXT_SOURCES backends/context/osmesa_context.cpp)
endif()
if(SYNVIS_WITH_GLFW)
  list(APPEND SYNVIS_CONTEXT_SOURCES backends/context/glfw_context.cpp)
endif()
if(SYNVIS_WITH_GLX)
  list(APPEND SYNVIS_CONTEXT_SOURCES legacy/glx_pbuffer_context.cpp)
endif()

# The ray-casting peer (Embree): line-of-sight rays and rays per pixel, beside synthetic vision.
set(SYNVIS_RAYCAST_SOURCES "")
if(SYNVIS_WITH_EMBREE)
  file(GLOB SYNVIS_RAYCAST_SOURCES CONFIGURE_DEPENDS raycast/*.cpp)
endif()

add_library(synvis STATIC
  ${SYNVIS_CORE_SOURCES} ${SYNVIS_GL_SOURCES} ${SYNVIS_BACKEND_SOURCES} ${SYNVIS_CONTEXT_SOURCES}
  ${SYNVIS_RAYCAST_SOURCES} ${SYNVIS_SHADER_CPP})
target_include_directories(synvis PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_options(synvis PRIVATE ${SYNVIS_WARNINGS})
target_compile_definitions(synvis PUBLIC
  $<$<BOOL:${SYNVIS_WITH_OSMESA}>:SYNVIS_WITH_OSMESA=1>
  $<$<BOOL:${SYNVIS_WITH_GLFW}>:SYNVIS_WITH_GLFW=1>
  $<$<BOOL:${SYNVIS_WITH_GLX}>:SYNVIS_WITH_GLX=1>
  $<$<BOOL:${SYNVIS_WITH_EMBREE}>:SYNVIS_WITH_EMBREE=1>
  GLM_FORCE_CTOR_INIT)
# No libGL: every GL entry point comes from the context's own getProcAddress (see backends/gl).
target_link_libraries(synvis PUBLIC glm::glm PRIVATE PkgConfig::EGL nlohmann_json::nlohmann_json
  tinyobjloader::tinyobjloader PkgConfig::STB ${CMAKE_DL_LIBS})
if(SYNVIS_WITH_OSMESA)
  target_link_libraries(synvis PRIVATE PkgConfig::OSMESA)
endif()
if(SYNVIS_WITH_GLFW)
  target_link_libraries(synvis PRIVATE glfw)
endif()
if(SYNVIS_WITH_EMBREE)
  target_link_libraries(synvis PRIVATE embree)
endif()
if(SYNVIS_WITH_GLX)
  # libGLX (glvnd) and libX11 only: GLX entry points, not libGL's gl* symbols.
  target_link_libraries(synvis PRIVATE PkgConfig::GLX PkgConfig::X11)
endif()

file(GLOB SYNVIS_CLI_SOURCES CONFIGURE_DEPENDS examples/synvis/*.cpp)
add_executable(synvis_cli ${SYNVIS_CLI_SOURCES})
set_target_properties(synvis_cli PROPERTIES OUTPUT_NAME synvis)
target_compile_options(synvis_cli PRIVATE ${SYNVIS_WARNINGS})
target_link_libraries(synvis_cli PRIVATE synvis CLI11::CLI11 nlohmann_json::nlohmann_json)

if(SYNVIS_BUILD_TESTS)
  find_package(doctest REQUIRED)
  enable_testing()
  file(GLOB SYNVIS_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp tests/truth/*.cpp)
  if(NOT SYNVIS_WITH_EMBREE)
    list(FILTER SYNVIS_TEST_SOURCES EXCLUDE REGEX "embree")
  endif()
  add_executable(synvis_tests ${SYNVIS_TEST_SOURCES})
  target_compile_options(synvis_tests PRIVATE ${SYNVIS_WARNINGS})
  target_link_libraries(synvis_tests PRIVATE synvis doctest::doctest nlohmann_json::nlohmann_json)
  target_compile_definitions(synvis_tests PRIVATE
    SYNVIS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SYNVIS_CLI_PATH="$<TARGET_FILE:synvis_cli>")
  if(SYNVIS_WITH_EMBREE)
    target_link_libraries(synvis_tests PRIVATE embree)
  endif()
  add_dependencies(synvis_tests synvis_cli)
  include(${CMAKE_SOURCE_DIR}/cmake/test_registration.cmake)
  include(${CMAKE_SOURCE_DIR}/cmake/planner_tests.cmake)
  include(${CMAKE_SOURCE_DIR}/cmake/hazy_tests.cmake)
  include(${CMAKE_SOURCE_DIR}/cmake/reduction_tests.cmake)
  include(${CMAKE_SOURCE_DIR}/cmake/bench_tests.cmake)
  include(${CMAKE_SOURCE_DIR}/cmake/raycast_tests.cmake)
  add_test(NAME core COMMAND synvis_tests --test-suite=core --no-intro)
  # No test reads the developer's own calibration cache: `auto` takes the documented default table
  # unless a test writes a calibration of its own.
  get_property(SYNVIS_ALL_TESTS DIRECTORY PROPERTY TESTS)
  foreach(test ${SYNVIS_ALL_TESTS})
    get_test_property(${test} ENVIRONMENT test_environment)
    if(NOT test_environment MATCHES "SYNVIS_CALIBRATION=")
      set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT
                   "SYNVIS_CALIBRATION=${CMAKE_BINARY_DIR}/no-calibration-for-tests.json")
    endif()
  endforeach()
endif()

add_executable(synvis_minimal_example examples/minimal/minimal_example.cpp)
target_compile_options(synvis_minimal_example PRIVATE ${SYNVIS_WARNINGS})
target_link_libraries(synvis_minimal_example PRIVATE synvis)
