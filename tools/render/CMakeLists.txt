# Off-screen renderer of the scene records (dgap_scene), never Box2D. OSMesa appears in one file.
file(GLOB DGAP_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dgap_render ${DGAP_RENDER_SOURCES})
target_include_directories(dgap_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dgap_render PUBLIC dgap_scene PRIVATE PkgConfig::OSMESA PNG::PNG dgap_warnings)
