# The JSON Schemas in docs/schema/ held to the readers and writers they describe
# (tests/schema/test_schemas.py; Python 3 with jsonschema >= 4, which has Draft 2020-12):
#   schema     (unit) the schemas are valid 2020-12; every scene file shipped or tested with, and the
#              good documents in tests/schema/good/, validate; the bad ones in tests/schema/bad/ are
#              refused at the JSON path of their one mistake; likewise the frames lines.
#   schema-gl  (gl)   the same, and the real synvis: `synvis run` refuses every bad scene with exit 2
#              naming that path and runs every good one; `synvis batch` likewise for frames lines;
#              the JSON of `synvis run --json` and of `synvis batch` validates against results.schema.json.
# Both exit 77 (a skip) where jsonschema is not importable; schema-gl also where no GL context can be made.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME schema
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/schema/test_schemas.py
                   --source ${PROJECT_SOURCE_DIR})
  set_tests_properties(schema PROPERTIES LABELS "unit;schema" SKIP_RETURN_CODE 77 TIMEOUT 60)
  if(TARGET synvis_cli)
    add_test(NAME schema-gl
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/schema/test_schemas.py
                     --source ${PROJECT_SOURCE_DIR} --synvis $<TARGET_FILE:synvis_cli>)
    set_tests_properties(schema-gl PROPERTIES LABELS "gl;schema" SKIP_RETURN_CODE 77 TIMEOUT 300)
  endif()
else()
  message(STATUS "Python 3 not found: the JSON Schema tests (tests/schema_tests.cmake) are not registered")
endif()
