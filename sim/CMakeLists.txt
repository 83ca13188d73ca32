add_library(wfsim_sim src/simulator.cpp)
target_include_directories(wfsim_sim PUBLIC include)
target_link_libraries(wfsim_sim PUBLIC wfsim_planner PRIVATE box2d::box2d)
