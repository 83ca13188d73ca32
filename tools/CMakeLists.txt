file(GLOB WFSIM_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/wfsim/*.cpp)
add_executable(wfsim ${WFSIM_COMMAND_SOURCES})
target_link_libraries(wfsim PRIVATE wfsim_planner wfsim_sim wfsim_render CLI11::CLI11 Threads::Threads)
# The binary lands at build/wfsim, where the README's commands call it.
set_target_properties(wfsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_definitions(wfsim PRIVATE WFSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
