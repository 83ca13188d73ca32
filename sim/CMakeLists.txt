file(GLOB WFSIM_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(wfsim_sim ${WFSIM_SIM_SOURCES})
target_include_directories(wfsim_sim PUBLIC include PRIVATE src)
target_link_libraries(wfsim_sim PUBLIC wfsim_planner PRIVATE box2d::box2d)
