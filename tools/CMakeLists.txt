file(GLOB WFSIM_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/wfsim/*.cpp)
add_executable(wfsim ${WFSIM_COMMAND_SOURCES})
target_link_libraries(wfsim PRIVATE wfsim_planner wfsim_sim wfsim_render CLI11::CLI11 Threads::Threads)
# The binary lands at build/wfsim, where the README's commands call it.
set_target_properties(wfsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                                       UNITY_BUILD ${WFSIM_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 4)
# The source folder (for the shipped default scenarios) in one generated file rather than a compile
# definition, so that the command's other objects stay the same in every checkout (compiler cache).
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/source_dir.cpp CONTENT
"namespace wfsim::cli {
const char* sourceDir() { return \"${PROJECT_SOURCE_DIR}\"; }
}  // namespace wfsim::cli
")
target_sources(wfsim PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated/source_dir.cpp)
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/generated/source_dir.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# The `wfsim view` page, embedded in the binary as one string: the HTML file stays readable and
# the written page needs nothing but the binary.
set(WFSIM_VIEWER_PAGE ${CMAKE_CURRENT_SOURCE_DIR}/wfsim/view/viewer.html)
set(WFSIM_VIEWER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_page.hpp)
add_custom_command(OUTPUT ${WFSIM_VIEWER_HEADER}
  COMMAND ${CMAKE_COMMAND} -DIN=${WFSIM_VIEWER_PAGE} -DOUT=${WFSIM_VIEWER_HEADER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/wfsim/view/embed.cmake
  DEPENDS ${WFSIM_VIEWER_PAGE} ${CMAKE_CURRENT_SOURCE_DIR}/wfsim/view/embed.cmake
  COMMENT "Embedding the viewer page")
target_sources(wfsim PRIVATE ${WFSIM_VIEWER_HEADER})
target_include_directories(wfsim PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
