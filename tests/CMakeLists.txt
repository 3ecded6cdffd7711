# The doctest suites in one binary, each suite its own ctest entry labelled with its tier, unit or gl
# (register_tests.cmake), and the package tests: the README's example built against an installed
# synvis and as a sub-directory.
find_package(doctest REQUIRED)
file(GLOB SYNVIS_TEST_SOURCES CONFIGURE_DEPENDS *.cpp truth/*.cpp)
if(NOT SYNVIS_WITH_EMBREE)
  list(FILTER SYNVIS_TEST_SOURCES EXCLUDE REGEX "embree")
endif()
add_executable(synvis_tests ${SYNVIS_TEST_SOURCES})
target_compile_options(synvis_tests PRIVATE ${SYNVIS_WARNINGS})
target_include_directories(synvis_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(synvis_tests PRIVATE synvis_commands doctest::doctest nlohmann_json::nlohmann_json)
target_compile_definitions(synvis_tests PRIVATE
  SYNVIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SYNVIS_CLI_PATH="$<TARGET_FILE:synvis_cli>")
add_dependencies(synvis_tests synvis_cli)
# The demo's screenshot test runs the built demo and reads its overlay back with the demo's own font.
if(TARGET synvision-demo)
  target_sources(synvis_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples/synvision_demo/bitmap_font.cpp)
  target_compile_definitions(synvis_tests PRIVATE SYNVIS_DEMO_PATH="$<TARGET_FILE:synvision-demo>")
  add_dependencies(synvis_tests synvision-demo)
endif()

include(register_tests.cmake)
include(package_tests.cmake)
# Entries beyond the doctest binary, each in its own file: the guide's links, the JSON Schemas
# against the reader and real output, and a real single-node Slurm run of the job-array script examples/slurm/synvis-array.sbatch (docs/guide/command-line.md).
include(docs_tests.cmake OPTIONAL)
include(schema_tests.cmake OPTIONAL)
include(slurm_tests.cmake OPTIONAL)
include(python_tests.cmake OPTIONAL)

# No test reads the developer's own calibration cache: `auto` takes the documented default table
# unless a test writes a calibration of its own.
# Every entry says its tier, unit or gl (register_tests.cmake), and a run that only skipped is a skip.
get_property(SYNVIS_ALL_TESTS DIRECTORY PROPERTY TESTS)
foreach(test ${SYNVIS_ALL_TESTS})
  get_test_property(${test} ENVIRONMENT test_environment)
  if(NOT test_environment MATCHES "SYNVIS_CALIBRATION=")
    set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT
                 "SYNVIS_CALIBRATION=${PROJECT_BINARY_DIR}/no-calibration-for-tests.json")
  endif()
  get_test_property(${test} LABELS test_labels)
  if(NOT "unit" IN_LIST test_labels AND NOT "gl" IN_LIST test_labels)
    message(FATAL_ERROR "ctest entry ${test} has neither label unit nor gl (labels: ${test_labels})")
  endif()
  get_test_property(${test} SKIP_RETURN_CODE test_skip_code)
  if(NOT test_skip_code)
    set_tests_properties(${test} PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endforeach()
