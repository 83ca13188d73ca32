add_library(wfsim_planner
  src/collision.cpp
  src/ecbs.cpp
  src/grid_map.cpp
  src/grid_search.cpp
  src/lower_bounds.cpp
  src/motion_index.cpp
  src/plan.cpp
  src/planner.cpp
  src/repair.cpp
  src/scenario.cpp
  src/sipp.cpp
  src/trajectory.cpp
  src/validator.cpp
  src/wfi.cpp
)
target_include_directories(wfsim_planner PUBLIC include PRIVATE src)
target_link_libraries(wfsim_planner PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
