file(GLOB_RECURSE WFSIM_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(wfsim_planner ${WFSIM_PLANNER_SOURCES})
target_include_directories(wfsim_planner PUBLIC include PRIVATE src)
target_link_libraries(wfsim_planner PUBLIC Eigen3::Eigen Threads::Threads PRIVATE yaml-cpp)
