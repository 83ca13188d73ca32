# libFuzzer targets for the readers, built with clang on their own:
#   cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 && cmake --build build-fuzz
# Only the sources the readers need are compiled, with ASan and UBSan, so that this tree stays
# small. tests/fuzz/run runs every target (tools/setup --test for a short while).
cmake_minimum_required(VERSION 3.20)
project(wfsim_fuzz CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
endif()

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

set(root ${CMAKE_CURRENT_SOURCE_DIR}/../..)
set(sanitize -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# The readers, their writers and what they call.
add_library(fuzz_readers STATIC
  ${root}/planner/src/model/grid_map.cpp
  ${root}/planner/src/io/input_file.cpp
  ${root}/planner/src/io/scenario.cpp
  ${root}/planner/src/io/output_file.cpp
  ${root}/planner/src/io/lorr.cpp
  ${root}/planner/src/io/unit_steps.cpp
  ${root}/planner/src/io/plan.cpp
  ${root}/planner/src/io/schedule_lines.cpp
  ${root}/planner/src/io/sim_result.cpp
  ${root}/planner/src/model/trajectory.cpp
  ${root}/planner/src/analysis/lower_bounds.cpp
  ${root}/planner/src/discrete/grid_graph.cpp
  ${root}/planner/src/discrete/unit_time.cpp
  ${root}/planner/src/io/discrete_plan.cpp)
# planner/src too: the plan target compares the schedule's line reader with yaml-cpp alone.
target_include_directories(fuzz_readers PUBLIC ${root}/planner/include ${root}/planner/src)
target_link_libraries(fuzz_readers PUBLIC Eigen3::Eigen yaml-cpp)
target_compile_options(fuzz_readers PUBLIC ${sanitize} -fsanitize=fuzzer-no-link -O1 -gline-tables-only)
target_link_options(fuzz_readers PUBLIC ${sanitize})

foreach(target map scen scenario_yaml plan_yaml sim_result discrete_plan lorr_tasks)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE fuzz_readers)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
