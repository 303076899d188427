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
# Debian's Ceres::ceres is the static libceres.a, built without AddressSanitizer. Linked into a
# sanitized binary, its Eigen code and ours share inline template instances, and under ASan
# Eigen switches to its hand-made aligned allocator (Memory.h: never with __SANITIZE_ADDRESS__),
# so the linker can pair one kind's allocation with the other's free (ASan: bad-free in Ceres'
# sparse Cholesky). The sanitized build links the shared libceres.so, whose Eigen is its own.
if(DGAP_SANITIZE)
  find_library(DGAP_CERES_SHARED NAMES libceres.so.3 libceres.so REQUIRED)
  get_target_property(dgap_ceres_deps Ceres::ceres INTERFACE_LINK_LIBRARIES)
  target_link_libraries(dgap_baselines PUBLIC dgap_planner
                        PRIVATE ${DGAP_CERES_SHARED} ${dgap_ceres_deps} dgap_warnings)
else()
  target_link_libraries(dgap_baselines PUBLIC dgap_planner PRIVATE Ceres::ceres dgap_warnings)
endif()

# The learned baselines' layers are loops over independent outputs (axpy rows, convolution
# rows); GCC's -O2 cost model ("very cheap") leaves loops of unknown length scalar. Vectorising
# them reorders no sum, so results are bit-identical; it brings one control call under 1 ms.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/baselines/nn_layers.cpp PROPERTIES
    COMPILE_OPTIONS "-ftree-vectorize;-fvect-cost-model=dynamic")
endif()
