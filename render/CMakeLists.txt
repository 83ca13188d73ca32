file(GLOB WFSIM_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(wfsim_render ${WFSIM_RENDER_SOURCES})
target_include_directories(wfsim_render PUBLIC include PRIVATE src)
# OSMesa alone, never the system libGL: the renderer must run with no display.
target_link_libraries(wfsim_render PUBLIC wfsim_planner PRIVATE PkgConfig::OSMESA PNG::PNG)
