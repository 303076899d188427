# The `dgap` command line, split by role. Each folder is one library whose name says what may
# live there and what it may include (public headers keep the dgap/tools/ prefix):
#   harness/      dgap_harness      episode loop (scheduler, metrics), records, provenance and the
#                                   planner adapters in src/adapters/ (frames and statistics
#                                   only); sim + planner + baselines
#   batch/        dgap_batch        bench, merge, check: worker processes and result files only
#   experiments/  dgap_experiments  Experiment 1 and its figure; planner (+ render) only
#   cli/          dgap_cli          command parsing and wiring only; links everything
#   scene/        dgap_scene        plain frame records, frame sampling, view transform, labels (no GL)
#   viewer/       dgap_viewer       the self-contained HTML viewer and report; scene only
#   render/       dgap_render       OSMesa renderer of the scene records (optional)
add_subdirectory(scene)
add_subdirectory(viewer)
if(DGAP_BUILD_RENDER)
  add_subdirectory(render)
endif()

# dgap_tools_library(NAME DIR DEPS...): every .cpp under DIR/src (subfolders included, e.g.
# harness/src/metrics/), headers in DIR/include.
function(dgap_tools_library name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/src/*.cpp)
  add_library(${name} ${sources})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/include)
  target_link_libraries(${name} PUBLIC ${ARGN} PRIVATE dgap_warnings)
  target_compile_definitions(${name} PRIVATE DGAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DGAP_BUILD_TYPE="${CMAKE_BUILD_TYPE}" DGAP_VERSION="${PROJECT_VERSION}"
    DGAP_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
    DGAP_SANITIZED=$<BOOL:${DGAP_SANITIZE}>)
  if(DGAP_BUILD_RENDER)
    target_link_libraries(${name} PUBLIC dgap_render)
    target_compile_definitions(${name} PUBLIC DGAP_HAVE_RENDER=1)
  endif()
endfunction()

dgap_tools_library(dgap_harness harness
  dgap_sim dgap_yaml dgap_planner dgap_baselines dgap_scene nlohmann_json::nlohmann_json fmt::fmt)
dgap_tools_library(dgap_batch batch dgap_harness nlohmann_json::nlohmann_json fmt::fmt)
dgap_tools_library(dgap_experiments experiments dgap_sim dgap_planner nlohmann_json::nlohmann_json fmt::fmt)
dgap_tools_library(dgap_cli cli dgap_harness dgap_batch dgap_experiments dgap_viewer CLI11::CLI11)

add_executable(dgap cli/main.cpp)
target_link_libraries(dgap PRIVATE dgap_cli dgap_warnings)

# Provenance: the git revision of every build, refreshed at each build.
set(DGAP_REVISION_CPP ${CMAKE_CURRENT_BINARY_DIR}/git_revision.cpp)
add_custom_target(dgap_git_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${DGAP_REVISION_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${DGAP_REVISION_CPP})
target_sources(dgap_harness PRIVATE ${DGAP_REVISION_CPP})
add_dependencies(dgap_harness dgap_git_revision)
