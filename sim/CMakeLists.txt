# Simulator library: Box2D world, pedestrians, laser, worlds and scenarios.
# Box2D is private: no Box2D header appears in sim/include.
# The strict YAML reader (yaml_reader.hpp) is its own target, dgap_yaml: the simulator reads its
# files with it privately (no sim type carries a YAML node), the tools' config readers link it.
add_library(dgap_yaml ${CMAKE_CURRENT_SOURCE_DIR}/src/yaml_reader.cpp)
add_library(dgap::yaml ALIAS dgap_yaml)
target_include_directories(dgap_yaml PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dgap_yaml PUBLIC Eigen3::Eigen yaml-cpp PRIVATE dgap_warnings)

file(GLOB DGAP_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM DGAP_SIM_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/yaml_reader.cpp)
add_library(dgap_sim ${DGAP_SIM_SOURCES})
add_library(dgap::sim ALIAS dgap_sim)
target_include_directories(dgap_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dgap_sim
  PUBLIC Eigen3::Eigen dgap_common
  PRIVATE dgap_yaml box2d::box2d nlohmann_json::nlohmann_json PNG::PNG dgap_warnings)
