cmake_minimum_required(VERSION 3.20)
# Debian's VTK config needs the C language as well (see docs/building.md).
project(human VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(HUMAN_WITH_VTK "Build the VTK widgets and the human executable" ON)
option(HUMAN_NATIVE "Optimise for this machine's processor (-march=native)" ON)
option(HUMAN_TESTS "Build the tests and benchmarks" ON)
option(HUMAN_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HUMAN_FUZZ "Build the libFuzzer targets (needs clang and libclang-rt-14-dev)" OFF)

add_compile_options(-Wall -Wextra)
if(HUMAN_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native HUMAN_HAS_MARCH_NATIVE)
  if(HUMAN_HAS_MARCH_NATIVE)
    add_compile_options($<$<CONFIG:Release>:-march=native>)
  endif()
endif()

if(HUMAN_SANITIZE OR HUMAN_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HUMAN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for libFuzzer in all the code
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Debian's OpenSubdivConfig.cmake is broken; cmake/FindOpenSubdiv.cmake finds the files.
find_package(OpenSubdiv 3.5 REQUIRED)

set(HUMAN_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

add_subdirectory(libhuman)
if(HUMAN_WITH_VTK)
  add_subdirectory(widgets)
  add_subdirectory(app)
endif()
if(HUMAN_TESTS)
  enable_testing()
  add_subdirectory(testing)
endif()
