# The scene the renderer draws and the viewer replays: plain frame records, frame sampling, the
# world -> pixel transform and label layout. No GL, no Box2D; always built (the episode recorder
# and the HTML viewer use it with or without the OSMesa renderer).
file(GLOB DGAP_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dgap_scene ${DGAP_SCENE_SOURCES})
target_include_directories(dgap_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dgap_scene PUBLIC Eigen3::Eigen PRIVATE dgap_warnings)
