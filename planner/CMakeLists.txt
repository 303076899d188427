# Dynamic gap planner library: Eigen, Ipopt and Ceres only (no Box2D, no GL, no sim, no YAML).
file(GLOB_RECURSE DGAP_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dgap_planner ${DGAP_PLANNER_SOURCES})
add_library(dgap::planner ALIAS dgap_planner)
target_include_directories(dgap_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dgap_planner PUBLIC Eigen3::Eigen PRIVATE PkgConfig::IPOPT Ceres::ceres dgap_warnings)
