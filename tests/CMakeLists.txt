include(GoogleTest)

# One executable per suite; each links what it tests.
function(wfsim_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gtest Threads::Threads)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    WFSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WFSIM_BINARY="$<TARGET_FILE:wfsim>")
  add_dependencies(${name} wfsim)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

wfsim_test(foundation_tests
  SOURCES collision_test.cpp map_scenario_test.cpp plan_io_test.cpp validator_test.cpp
          generator_test.cpp bad_input_test.cpp
  LIBS wfsim_planner)
