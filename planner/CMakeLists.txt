# Dynamic gap planner library: Eigen, Ipopt and Ceres only (no Box2D, no GL, no sim, no YAML).
file(GLOB_RECURSE DGAP_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dgap_planner ${DGAP_PLANNER_SOURCES})
add_library(dgap::planner ALIAS dgap_planner)
target_include_directories(dgap_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dgap_planner PUBLIC Eigen3::Eigen dgap_common PRIVATE PkgConfig::IPOPT Ceres::ceres dgap_warnings)

# The learned baselines' layers are loops over independent outputs (axpy rows, convolution
# rows); GCC's -O2 cost model ("very cheap") leaves loops of unknown length scalar. Vectorising
# them reorders no sum, so results are bit-identical; it brings one control call under 1 ms.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/baselines/nn_layers.cpp PROPERTIES
    COMPILE_OPTIONS "-ftree-vectorize;-fvect-cost-model=dynamic")
endif()
