# The compiled part of bt_pour (bt_pour._native) and, in a wheel, the data folders.
cmake_minimum_required(VERSION 3.18)
project(bt_pour_native LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Python 3.11 COMPONENTS Interpreter Development.Module REQUIRED)
execute_process(
  COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
  OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT)
find_package(nanobind CONFIG REQUIRED)

nanobind_add_module(_native NB_STATIC native/checker.cpp)
target_compile_options(_native PRIVATE -O2)
install(TARGETS _native LIBRARY DESTINATION bt_pour)

# A wheel carries the top-level data folders inside the package; an editable install reads them
# from the checkout (bt_pour.resources looks in both places).
if(NOT SKBUILD_STATE STREQUAL "editable")
  foreach(kind skills trees agent scenes)
    install(DIRECTORY "${CMAKE_SOURCE_DIR}/${kind}/" DESTINATION "bt_pour/_data/${kind}")
  endforeach()
endif()
