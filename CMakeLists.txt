cmake_minimum_required(VERSION 3.25)
project(wfsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(WFSIM_WERROR "Treat warnings as errors" OFF)
option(WFSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# One translation unit per test suite and a few for the command: a build from scratch (CI) parses
# GoogleTest and CLI11 a few times instead of sixty; edit-compile cycles are quicker without it.
option(WFSIM_UNITY_BUILD "Compile the test suites and the command as unity builds" OFF)

add_compile_options(-Wall -Wextra)
if(WFSIM_WERROR)
  add_compile_options(-Werror)
endif()
if(WFSIM_SANITIZE)
  # -O1 with line tables only: the second build of the CI run stays quick, traces still name lines.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
                      -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(box2d REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)

add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(tools)

enable_testing()
add_subdirectory(tests)
