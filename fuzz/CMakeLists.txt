# libFuzzer targets for what reads untrusted bytes: the scene file, OBJ meshes, images. Each links only
# the scene-loading sources (no GL, no context), rebuilt here with coverage so libFuzzer can steer.
# tinyobjloader and stb are compiled in from their headers (fuzz_third_party.cpp) rather than linked
# from Debian's libraries, so their parsers are instrumented and sanitized too.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SYNVIS_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "-DCMAKE_C_COMPILER=clang; this build uses ${CMAKE_CXX_COMPILER_ID}")
endif()

set(SYNVIS_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

add_library(synvis_fuzz_scene_loading STATIC
  ${PROJECT_SOURCE_DIR}/core/scene/scene_file.cpp
  ${PROJECT_SOURCE_DIR}/core/scene/guarded_json.cpp
  ${PROJECT_SOURCE_DIR}/core/scene/gltf_reader.cpp
  ${PROJECT_SOURCE_DIR}/core/scene/gltf_uri.cpp
  ${PROJECT_SOURCE_DIR}/core/scene/heightfield.cpp
  ${PROJECT_SOURCE_DIR}/core/scene/obj_loader.cpp
  ${PROJECT_SOURCE_DIR}/core/scene/obj_numbers.cpp
  ${PROJECT_SOURCE_DIR}/core/scene/image_io.cpp
  ${PROJECT_SOURCE_DIR}/core/scene/image_guards.cpp
  ${PROJECT_SOURCE_DIR}/core/scene/input_limits.cpp
  ${PROJECT_SOURCE_DIR}/core/scene/mesh_primitives.cpp
  ${PROJECT_SOURCE_DIR}/core/scene/scene.cpp
  ${PROJECT_SOURCE_DIR}/core/util/json_reader.cpp
  ${PROJECT_SOURCE_DIR}/core/util/status.cpp
  ${PROJECT_SOURCE_DIR}/core/detection/detection_json.cpp
  ${PROJECT_SOURCE_DIR}/core/detection/sensor_table.cpp
  fuzz_third_party.cpp)
target_compile_features(synvis_fuzz_scene_loading PUBLIC cxx_std_17)
target_include_directories(synvis_fuzz_scene_loading
  PUBLIC ${PROJECT_SOURCE_DIR}/core/include ${SYNVIS_GENERATED_DIR}/include ${PROJECT_SOURCE_DIR}
         /usr/include/stb)
target_compile_definitions(synvis_fuzz_scene_loading PUBLIC GLM_FORCE_CTOR_INIT)
target_compile_options(synvis_fuzz_scene_loading PUBLIC -fsanitize=fuzzer-no-link ${SYNVIS_FUZZ_SANITIZERS})
target_link_options(synvis_fuzz_scene_loading PUBLIC ${SYNVIS_FUZZ_SANITIZERS})
# Headers only: the implementations come from fuzz_third_party.cpp.
get_target_property(SYNVIS_TINYOBJ_INCLUDES tinyobjloader::tinyobjloader INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(synvis_fuzz_scene_loading PUBLIC ${SYNVIS_TINYOBJ_INCLUDES})
target_link_libraries(synvis_fuzz_scene_loading PUBLIC glm::glm nlohmann_json::nlohmann_json)

# stb 2.27 calls memcpy(NULL, src, 0) for a PNG's empty first IDAT chunk (regression-png-empty-idat.png):
# undefined by the letter of the C standard, harmless in every libc, and not synvis's to fix.
set_source_files_properties(fuzz_third_party.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=nonnull-attribute)

foreach(fuzzer scene obj image)
  add_executable(fuzz_${fuzzer} fuzz_${fuzzer}.cpp)
  target_compile_options(fuzz_${fuzzer} PRIVATE ${SYNVIS_WARNINGS})
  target_link_libraries(fuzz_${fuzzer} PRIVATE synvis_fuzz_scene_loading)
  target_link_options(fuzz_${fuzzer} PRIVATE -fsanitize=fuzzer)
endforeach()
target_compile_definitions(fuzz_scene PRIVATE SYNVIS_FUZZ_FILES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus/scene")
