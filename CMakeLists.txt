# 3.22: PROJECT_IS_TOP_LEVEL (3.21) and the tests' ENVIRONMENT_MODIFICATION (3.22).
cmake_minimum_required(VERSION 3.22)
project(synvis VERSION 0.2.0 DESCRIPTION "Synthetic vision: which targets an observer sees, from rendered images"
        LANGUAGES C CXX)

# A consumer's build type is its own; only a top-level build without one gets ours.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SYNVIS_WITH_OSMESA "OSMesa context provider" ON)
option(SYNVIS_WITH_GLFW "GLFW window context provider" ON)
option(SYNVIS_WITH_GLX "GLX pbuffer context provider (X11; Debian: libx11-dev libglx-dev)" ON)
# What a project that adds synvis as a sub-directory rarely wants: on only when synvis is the top level.
option(SYNVIS_BUILD_CLI "The synvis command line (needs CLI11)" ${PROJECT_IS_TOP_LEVEL})
option(SYNVIS_WITH_EMBREE "Embree ray-casting ground truth and peer (for the CLI's benches and the tests)"
       ${PROJECT_IS_TOP_LEVEL})
option(SYNVIS_BUILD_TESTS "doctest unit and end-to-end tests" ${PROJECT_IS_TOP_LEVEL})
option(SYNVIS_BUILD_EXAMPLES "The library examples" ${PROJECT_IS_TOP_LEVEL})
option(SYNVIS_INSTALL "Install rules and the CMake package" ${PROJECT_IS_TOP_LEVEL})
option(SYNVIS_BUILD_FUZZERS "libFuzzer targets for the scene, OBJ and image loaders (clang only)" OFF)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
# pkg-config prefixes carry the project's name, so they cannot clash with a consumer's own.
pkg_check_modules(SYNVIS_EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(SYNVIS_STB REQUIRED IMPORTED_TARGET stb)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(meshoptimizer REQUIRED)  # levels of detail (core/lod)
if(SYNVIS_WITH_OSMESA)
  pkg_check_modules(SYNVIS_OSMESA REQUIRED IMPORTED_TARGET osmesa)
endif()
if(SYNVIS_WITH_GLFW)
  find_package(glfw3 3.3 REQUIRED)
endif()
if(SYNVIS_WITH_GLX)
  pkg_check_modules(SYNVIS_X11 REQUIRED IMPORTED_TARGET x11)
  pkg_check_modules(SYNVIS_GLX REQUIRED IMPORTED_TARGET glx)
endif()
if(SYNVIS_WITH_EMBREE)
  find_package(embree 3 REQUIRED)
endif()

set(SYNVIS_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)
set(SYNVIS_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)

# The version, from project() above, for C++ (<synvis/version.hpp>) and `synvis --version`.
configure_file(cmake/version.hpp.in ${SYNVIS_GENERATED_DIR}/include/synvis/version.hpp @ONLY)

# Shaders are files in shaders/, turned into string constants at build time so the library
# works from any directory.
file(GLOB SYNVIS_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
set(SYNVIS_SHADER_CPP ${SYNVIS_GENERATED_DIR}/shader_sources.cpp)
add_custom_command(
  OUTPUT ${SYNVIS_SHADER_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${SYNVIS_SHADER_CPP} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${SYNVIS_SHADER_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders")

file(GLOB_RECURSE SYNVIS_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/*.cpp)
file(GLOB SYNVIS_BACKEND_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/backends/*.cpp ${PROJECT_SOURCE_DIR}/backends/gl/*.cpp
  ${PROJECT_SOURCE_DIR}/backends/fbo_mrt/*.cpp ${PROJECT_SOURCE_DIR}/backends/rtt_copy/*.cpp
  ${PROJECT_SOURCE_DIR}/backends/cpu_readback/*.cpp)
# The raycast back end and the Embree scene building it shares with the ray-casting peer (raycast/)
# are part of the library where Embree is.
if(SYNVIS_WITH_EMBREE)
  file(GLOB SYNVIS_RAYCAST_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/raycast/*.cpp ${PROJECT_SOURCE_DIR}/backends/raycast/*.cpp)
  list(APPEND SYNVIS_BACKEND_SOURCES ${SYNVIS_RAYCAST_SOURCES})
endif()
set(SYNVIS_CONTEXT_SOURCES
  backends/context/context_registry.cpp
  backends/context/no_gl_context.cpp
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

# BUILD_SHARED_LIBS picks static (the default) or shared, as CMake users expect.
add_library(synvis ${SYNVIS_CORE_SOURCES} ${SYNVIS_BACKEND_SOURCES} ${SYNVIS_CONTEXT_SOURCES} ${SYNVIS_SHADER_CPP})
add_library(synvis::synvis ALIAS synvis)
set_target_properties(synvis PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                        POSITION_INDEPENDENT_CODE ON)
target_compile_features(synvis PUBLIC cxx_std_17)
# Consumers see the public headers only (<synvis/...>); the library's own sources also reach core/.
target_include_directories(synvis
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/core/include>
         $<BUILD_INTERFACE:${SYNVIS_GENERATED_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(synvis PRIVATE ${SYNVIS_WARNINGS})
target_compile_definitions(synvis
  PUBLIC GLM_FORCE_CTOR_INIT
  PRIVATE $<$<BOOL:${SYNVIS_WITH_OSMESA}>:SYNVIS_WITH_OSMESA=1>
          $<$<BOOL:${SYNVIS_WITH_GLFW}>:SYNVIS_WITH_GLFW=1>
          $<$<BOOL:${SYNVIS_WITH_GLX}>:SYNVIS_WITH_GLX=1>
          $<$<BOOL:${SYNVIS_WITH_EMBREE}>:SYNVIS_WITH_EMBREE=1>)
# No libGL: every GL entry point comes from the context's own getProcAddress (see backends/gl).
# nlohmann_json is header-only and stays out of the exported interface; Debian's stb is a library.
target_link_libraries(synvis PUBLIC glm::glm
  PRIVATE PkgConfig::SYNVIS_EGL PkgConfig::SYNVIS_STB tinyobjloader::tinyobjloader meshoptimizer::meshoptimizer ${CMAKE_DL_LIBS}
          $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
if(SYNVIS_WITH_OSMESA)
  target_link_libraries(synvis PRIVATE PkgConfig::SYNVIS_OSMESA)
endif()
if(SYNVIS_WITH_GLFW)
  target_link_libraries(synvis PRIVATE glfw)
endif()
if(SYNVIS_WITH_EMBREE)
  target_link_libraries(synvis PRIVATE embree)
endif()
if(SYNVIS_WITH_GLX)
  # libGLX (glvnd) and libX11 only: GLX entry points, not libGL's gl* symbols.
  target_link_libraries(synvis PRIVATE PkgConfig::SYNVIS_GLX PkgConfig::SYNVIS_X11)
endif()

# The library's own tools (CLI, tests, benches) also reach the machinery behind the public headers.
add_library(synvis_internals INTERFACE)
target_include_directories(synvis_internals INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(synvis_internals INTERFACE synvis)
target_compile_definitions(synvis_internals INTERFACE
  $<$<BOOL:${SYNVIS_WITH_OSMESA}>:SYNVIS_WITH_OSMESA=1>
  $<$<BOOL:${SYNVIS_WITH_GLFW}>:SYNVIS_WITH_GLFW=1>
  $<$<BOOL:${SYNVIS_WITH_GLX}>:SYNVIS_WITH_GLX=1>
  $<$<BOOL:${SYNVIS_WITH_EMBREE}>:SYNVIS_WITH_EMBREE=1>)

# The ray-casting peer (Embree): line-of-sight rays and rays per pixel, beside synthetic vision.
# Its sources are in the library (see above); this target gives the tools Embree's headers too.
if(SYNVIS_WITH_EMBREE)
  add_library(synvis_raycast INTERFACE)
  target_link_libraries(synvis_raycast INTERFACE synvis embree)
  target_link_libraries(synvis_internals INTERFACE synvis_raycast)
endif()

if(SYNVIS_BUILD_CLI)
  find_package(CLI11 REQUIRED)
  # The commands in a library of their own, so the tests can check the table and options directly.
  file(GLOB SYNVIS_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/synvis/*.cpp)
  list(REMOVE_ITEM SYNVIS_CLI_SOURCES ${PROJECT_SOURCE_DIR}/examples/synvis/main.cpp)
  add_library(synvis_commands STATIC ${SYNVIS_CLI_SOURCES})
  target_compile_options(synvis_commands PRIVATE ${SYNVIS_WARNINGS})
  target_link_libraries(synvis_commands PUBLIC synvis_internals CLI11::CLI11 nlohmann_json::nlohmann_json)
  add_executable(synvis_cli examples/synvis/main.cpp)
  set_target_properties(synvis_cli PROPERTIES OUTPUT_NAME synvis)
  target_compile_options(synvis_cli PRIVATE ${SYNVIS_WARNINGS})
  target_link_libraries(synvis_cli PRIVATE synvis_commands)
endif()

if(SYNVIS_BUILD_EXAMPLES)
  # The README's library example: the very file that tests/consumer builds against an installed package.
  add_executable(synvis_first_query examples/first_query/first_query.cpp)
  target_compile_options(synvis_first_query PRIVATE ${SYNVIS_WARNINGS})
  target_link_libraries(synvis_first_query PRIVATE synvis::synvis)
endif()

# The SynVision demo window (examples/synvision_demo): public API only, GLFW for its own window.
option(SYNVIS_BUILD_DEMO "The SynVision demo window, where GLFW 3.3 is found" ${SYNVIS_BUILD_EXAMPLES})
if(SYNVIS_BUILD_DEMO AND NOT TARGET glfw)
  find_package(glfw3 3.3 QUIET)
endif()
if(SYNVIS_BUILD_DEMO AND TARGET glfw)
  file(GLOB SYNVIS_DEMO_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/synvision_demo/*.cpp)
  add_executable(synvision-demo ${SYNVIS_DEMO_SOURCES})
  target_compile_options(synvision-demo PRIVATE ${SYNVIS_WARNINGS})
  target_link_libraries(synvision-demo PRIVATE synvis::synvis glfw PkgConfig::SYNVIS_STB PkgConfig::SYNVIS_EGL)
elseif(SYNVIS_BUILD_DEMO)
  message(STATUS "synvision-demo not built: GLFW 3.3 not found")
  set(SYNVIS_BUILD_DEMO OFF)
endif()

if(SYNVIS_INSTALL)
  include(cmake/install_package.cmake)
endif()

# The Python module (python/): built where pybind11 and Python's headers are found, else left out
# with a message; `pip install .` at the root builds it through this same file.
option(SYNVIS_BUILD_PYTHON "The pybind11 module synvis (needs pybind11-dev and python3-dev)" ${PROJECT_IS_TOP_LEVEL})
if(SYNVIS_BUILD_PYTHON AND EXISTS ${PROJECT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()

if(SYNVIS_BUILD_TESTS)
  if(NOT SYNVIS_BUILD_CLI)
    message(FATAL_ERROR "SYNVIS_BUILD_TESTS needs SYNVIS_BUILD_CLI (the tests run the command line)")
  endif()
  enable_testing()
  add_subdirectory(tests)
endif()

if(SYNVIS_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
