# The `dgap` command line: wires the simulator and the planner. Subcommands live in
# dgap_cli (one file each) so tests can call them in-process.
file(GLOB DGAP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dgap_cli ${DGAP_CLI_SOURCES})
target_include_directories(dgap_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dgap_cli
  PUBLIC dgap_sim dgap_planner CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE dgap_warnings)
if(DGAP_BUILD_RENDER)
  add_subdirectory(render)
  target_link_libraries(dgap_cli PUBLIC dgap_render)
  target_compile_definitions(dgap_cli PUBLIC DGAP_HAVE_RENDER=1)
endif()

add_executable(dgap main.cpp)
target_link_libraries(dgap PRIVATE dgap_cli dgap_warnings)

# Provenance: the git revision of every build, refreshed at each build.
set(DGAP_REVISION_CPP ${CMAKE_CURRENT_BINARY_DIR}/git_revision.cpp)
add_custom_target(dgap_git_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${DGAP_REVISION_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${DGAP_REVISION_CPP})
target_sources(dgap_cli PRIVATE ${DGAP_REVISION_CPP})
add_dependencies(dgap_cli dgap_git_revision)
target_compile_definitions(dgap_cli PRIVATE DGAP_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  DGAP_VERSION="${PROJECT_VERSION}"
  DGAP_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  DGAP_SANITIZED=$<BOOL:${DGAP_SANITIZE}>)
