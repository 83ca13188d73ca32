add_library(wfsim_render src/renderer.cpp)
target_include_directories(wfsim_render PUBLIC include)
target_link_libraries(wfsim_render PUBLIC wfsim_planner PRIVATE PkgConfig::OSMESA PNG::PNG)
