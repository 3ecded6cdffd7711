# A project that uses synvis, as docs/guide/library.md tells one to: the README's example, built either against
# an installed synvis (find_package) or with synvis's source tree as a sub-directory.
cmake_minimum_required(VERSION 3.22)
project(synvis_consumer LANGUAGES CXX)

set(SYNVIS_SOURCE "" CACHE PATH "synvis's source tree to add as a sub-directory; empty: find the installed package")
if(SYNVIS_SOURCE)
  add_subdirectory(${SYNVIS_SOURCE} synvis)
else()
  find_package(synvis CONFIG REQUIRED)
endif()

add_executable(first_query ${CMAKE_CURRENT_LIST_DIR}/../../examples/first_query/first_query.cpp)
target_link_libraries(first_query PRIVATE synvis::synvis)
