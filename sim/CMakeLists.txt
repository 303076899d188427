# Simulator library: Box2D world, pedestrians, laser, worlds and scenarios.
# Box2D is private: no Box2D header appears in sim/include.
file(GLOB DGAP_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dgap_sim ${DGAP_SIM_SOURCES})
add_library(dgap::sim ALIAS dgap_sim)
target_include_directories(dgap_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dgap_sim
  PUBLIC Eigen3::Eigen yaml-cpp dgap_common
  PRIVATE box2d::box2d nlohmann_json::nlohmann_json PNG::PNG dgap_warnings)
