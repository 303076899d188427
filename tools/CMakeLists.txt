# The `dgap` command line: wires the simulator and the planner. Subcommands live in
# dgap_cli (one file each) so tests can call them in-process.
file(GLOB DGAP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dgap_cli ${DGAP_CLI_SOURCES})
target_include_directories(dgap_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dgap_cli
  PUBLIC dgap_sim dgap_planner CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE dgap_warnings)
target_compile_definitions(dgap_cli PRIVATE DGAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(DGAP_BUILD_RENDER)
  add_subdirectory(render)
  target_link_libraries(dgap_cli PUBLIC dgap_render)
  target_compile_definitions(dgap_cli PUBLIC DGAP_HAVE_RENDER=1)
endif()

add_executable(dgap main.cpp)
target_link_libraries(dgap PRIVATE dgap_cli dgap_warnings)
