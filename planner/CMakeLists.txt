# Two libraries, one folder each for sources (headers share include/dgap/):
#   dgap_planner    the dynamic gap planner, its MPC and projection operator (src/, src/mpc/):
#                   Eigen and Ipopt only (no Box2D, no GL, no sim, no YAML)
#   dgap_baselines  the classical and learned baselines (src/baselines/): on dgap_planner,
#                   plus Ceres for TEB's reference backend, private to this library
add_subdirectory(common)
file(GLOB DGAP_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/mpc/*.cpp)
add_library(dgap_planner ${DGAP_PLANNER_SOURCES})
add_library(dgap::planner ALIAS dgap_planner)
target_include_directories(dgap_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dgap_planner PUBLIC Eigen3::Eigen dgap_common PRIVATE PkgConfig::IPOPT dgap_warnings)

file(GLOB DGAP_BASELINES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/baselines/*.cpp)
add_library(dgap_baselines ${DGAP_BASELINES_SOURCES})
add_library(dgap::baselines ALIAS dgap_baselines)
target_link_libraries(dgap_baselines PUBLIC dgap_planner PRIVATE Ceres::ceres dgap_warnings)

# The learned baselines' layers are loops over independent outputs (axpy rows, convolution
# rows); GCC's -O2 cost model ("very cheap") leaves loops of unknown length scalar. Vectorising
# them reorders no sum, so results are bit-identical; it brings one control call under 1 ms.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/baselines/nn_layers.cpp PROPERTIES
    COMPILE_OPTIONS "-ftree-vectorize;-fvect-cost-model=dynamic")
endif()
