# The Python module: `import synvis` over this same library (docs/guide/python.md).
#
# Built where Python's headers and pybind11's CMake package are found; elsewhere left out with a
# message (SYNVIS_PYTHON_REQUIRED turns that into an error: setup.py sets it, so `pip install .`
# fails saying why instead of installing a package without its module).
#
# The package is laid out in ${CMAKE_CURRENT_BINARY_DIR}/synvis: the extension _synvis and links to
# the sources in python/synvis/, so PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} imports it without pip
# (tests/python_tests.cmake does that).
option(SYNVIS_PYTHON_REQUIRED "Fail the configure where the Python module cannot be built" OFF)

set(SYNVIS_PYTHON_NOT_BUILT_REASON "" CACHE INTERNAL "Why the Python module is not built (empty: it is)")

function(synvis_python_not_built reason)
  set(SYNVIS_PYTHON_NOT_BUILT_REASON "${reason}" CACHE INTERNAL "Why the Python module is not built (empty: it is)")
  if(SYNVIS_PYTHON_REQUIRED)
    message(FATAL_ERROR "synvis: Python module not built: ${reason}")
  endif()
  message(STATUS "synvis: Python module not built: ${reason}")
endfunction()

# The module needs numpy at run time: where no interpreter is named (Python3_EXECUTABLE), the first
# python3 on PATH that imports numpy is taken (a pyenv or other python3 ahead of the system's often
# lacks it); where none does, FindPython's own choice.
function(synvis_python_has_numpy result candidate)
  execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE failed OUTPUT_QUIET ERROR_QUIET)
  if(failed)
    set(${result} FALSE PARENT_SCOPE)
  endif()
endfunction()
if(NOT DEFINED Python3_EXECUTABLE AND NOT DEFINED CACHE{Python3_EXECUTABLE} AND CMAKE_VERSION VERSION_GREATER_EQUAL 3.25)
  find_program(SYNVIS_PYTHON_WITH_NUMPY NAMES python3 VALIDATOR synvis_python_has_numpy
               DOC "The first python3 on PATH that imports numpy")
  if(SYNVIS_PYTHON_WITH_NUMPY)
    set(Python3_EXECUTABLE ${SYNVIS_PYTHON_WITH_NUMPY})
  endif()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python3_FOUND)
  synvis_python_not_built("no Python 3 interpreter with its headers (Debian: python3-dev); set Python3_EXECUTABLE to choose one")
  return()
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  synvis_python_not_built("pybind11's CMake package not found (Debian: pybind11-dev; or set pybind11_DIR)")
  return()
endif()

file(GLOB SYNVIS_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_synvis ${SYNVIS_PYTHON_SOURCES})
set(SYNVIS_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/synvis)
set_target_properties(_synvis PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SYNVIS_PYTHON_PACKAGE_DIR})
foreach(config ${CMAKE_CONFIGURATION_TYPES})
  string(TOUPPER ${config} config)
  set_target_properties(_synvis PROPERTIES LIBRARY_OUTPUT_DIRECTORY_${config} ${SYNVIS_PYTHON_PACKAGE_DIR})
endforeach()
target_compile_options(_synvis PRIVATE ${SYNVIS_WARNINGS})
# The static library goes into a shared object: it must be position-independent (it is already,
# set here too so the module does not depend on the root's choice).
set_target_properties(synvis PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Public headers, plus three of the library's own for synvis.contexts(), backends() and info()
# (the context providers and back ends have no public listing).
target_include_directories(_synvis PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(_synvis PRIVATE synvis::synvis nlohmann_json::nlohmann_json)

# The pure-Python half of the package beside the extension, as links, so edits show at once.
file(GLOB SYNVIS_PYTHON_PACKAGE_FILES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/synvis/*.py ${CMAKE_CURRENT_SOURCE_DIR}/synvis/*.pyi
     ${CMAKE_CURRENT_SOURCE_DIR}/synvis/py.typed)
file(MAKE_DIRECTORY ${SYNVIS_PYTHON_PACKAGE_DIR})
foreach(file ${SYNVIS_PYTHON_PACKAGE_FILES})
  get_filename_component(name ${file} NAME)
  file(CREATE_LINK ${file} ${SYNVIS_PYTHON_PACKAGE_DIR}/${name} SYMBOLIC COPY_ON_ERROR)
endforeach()

set(SYNVIS_PYTHON_NOT_BUILT_REASON "" CACHE INTERNAL "Why the Python module is not built (empty: it is)")
set(SYNVIS_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "The interpreter the module is built for")
message(STATUS "synvis: Python module _synvis for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")
