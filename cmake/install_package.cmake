# `cmake --install`: the library, its public headers under include/synvis/, the synvis CLI, and the
# package a consumer finds with find_package(synvis CONFIG) or pkg-config (synvis.pc).
include(CMakePackageConfigHelpers)

install(TARGETS synvis EXPORT synvisTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/include/synvis ${SYNVIS_GENERATED_DIR}/include/synvis
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
if(SYNVIS_BUILD_CLI)
  install(TARGETS synvis_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

set(SYNVIS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/synvis)
install(EXPORT synvisTargets NAMESPACE synvis:: DESTINATION ${SYNVIS_CMAKE_DIR})
get_target_property(SYNVIS_LIBRARY_TYPE synvis TYPE)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/synvisConfig.cmake.in
  ${PROJECT_BINARY_DIR}/synvisConfig.cmake INSTALL_DESTINATION ${SYNVIS_CMAKE_DIR})
# Before 1.0 a minor version may break the API: only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/synvisConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/synvisConfig.cmake ${PROJECT_BINARY_DIR}/synvisConfigVersion.cmake
        DESTINATION ${SYNVIS_CMAKE_DIR})

# pkg-config: a static library lists what it links privately.
set(SYNVIS_PC_REQUIRES_PRIVATE "egl stb")
set(SYNVIS_PC_LIBS_PRIVATE "-ltinyobjloader -lmeshoptimizer ${CMAKE_DL_LIBS}")
if(SYNVIS_WITH_OSMESA)
  string(APPEND SYNVIS_PC_REQUIRES_PRIVATE " osmesa")
endif()
if(SYNVIS_WITH_GLFW)
  string(APPEND SYNVIS_PC_REQUIRES_PRIVATE " glfw3")
endif()
if(SYNVIS_WITH_GLX)
  string(APPEND SYNVIS_PC_REQUIRES_PRIVATE " glx x11")
endif()
if(CMAKE_DL_LIBS)
  set(SYNVIS_PC_LIBS_PRIVATE "-ltinyobjloader -lmeshoptimizer -l${CMAKE_DL_LIBS}")
endif()
if(SYNVIS_WITH_EMBREE)  # the raycast back end; Debian's Embree ships no .pc file
  string(PREPEND SYNVIS_PC_LIBS_PRIVATE "-lembree3 ")
endif()
file(RELATIVE_PATH SYNVIS_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(${PROJECT_SOURCE_DIR}/cmake/synvis.pc.in ${PROJECT_BINARY_DIR}/synvis.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/synvis.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
