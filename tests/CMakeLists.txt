include(GoogleTest)

# The source folder and the wfsim binary, for the suites. They live in one generated file, not in
# compile definitions: a definition with this tree's path would make every suite's objects differ
# between two checkouts, so a shared compiler cache would never hit.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/test_paths.cpp CONTENT
"namespace wfsim::testing {
const char* sourceDirPath() { return \"${PROJECT_SOURCE_DIR}\"; }
const char* wfsimBinaryPath() { return \"$<TARGET_FILE:wfsim>\"; }
}  // namespace wfsim::testing
")
add_library(wfsim_test_paths STATIC ${CMAKE_CURRENT_BINARY_DIR}/generated/test_paths.cpp)

# One executable per suite folder (tests/<suite>/*.cpp); each links what it tests.
function(wfsim_suite suite)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(name ${suite}_tests)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} wfsim_test_paths GTest::gtest_main GTest::gtest
                                        Threads::Threads)
  # The suites test internals too: planner/src is where the private headers live.
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/planner/src)
  add_dependencies(${name} wfsim)
  set_target_properties(${name} PROPERTIES UNITY_BUILD ${WFSIM_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 0)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

wfsim_suite(foundation wfsim_planner)
wfsim_suite(repair wfsim_planner)
wfsim_suite(sipp wfsim_planner)
wfsim_suite(ecbs wfsim_planner)
wfsim_suite(lacam wfsim_planner)
wfsim_suite(sim wfsim_sim wfsim_planner)
wfsim_suite(render wfsim_render wfsim_sim wfsim_planner)
wfsim_suite(ordered wfsim_sim wfsim_planner)
wfsim_suite(bench wfsim_planner)
wfsim_suite(lifelong wfsim_planner)
# Every registered planner, from the planner table (tests/conformance).
wfsim_suite(conformance wfsim_planner)
# The Slurm suite tests the integration with a real Slurm (it starts munged, slurmctld and slurmd);
# its own code is tools/slurm's scripts and `bench merge`, which the bench suite covers in both
# trees, so the sanitizer tree would only run the same daemons again.
if(NOT WFSIM_SANITIZE)
  wfsim_suite(slurm)
endif()
# Browser tests of the `wfsim view` page, in the plain tree only: they drive an external program
# (headless Chromium, about 15 s) whose run the sanitizers do not reach; the page's writer is
# tested in both trees by the render suite.
if(NOT WFSIM_SANITIZE)
  wfsim_suite(view wfsim_render wfsim_sim wfsim_planner)
endif()
# The documents: every command the README shows runs and prints the figures its comments quote,
# and every generated table of the results documents equals what its CSV gives now.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME Docs.ReadmeCommandsRunAndPrintWhatTheyQuote
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs/readme_commands.py
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(Docs.ReadmeCommandsRunAndPrintWhatTheyQuote PROPERTIES TIMEOUT 900)
  add_test(NAME Docs.GeneratedTablesMatchTheirCsvs
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/docs --check)
endif()
