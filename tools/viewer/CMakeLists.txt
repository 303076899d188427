# The HTML viewer and report. web/*.js and web/*.css are real files, turned into C++ string
# constants at build time (cmake/EmbedText.cmake) and inlined into every page written.
set(DGAP_VIEWER_ASSETS ${CMAKE_CURRENT_SOURCE_DIR}/web/viewer.js ${CMAKE_CURRENT_SOURCE_DIR}/web/viewer.css
    ${CMAKE_CURRENT_SOURCE_DIR}/web/report.js)
string(REPLACE ";" "|" DGAP_VIEWER_ASSET_LIST "${DGAP_VIEWER_ASSETS}")
set(DGAP_VIEWER_ASSETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp)
add_custom_command(OUTPUT ${DGAP_VIEWER_ASSETS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${DGAP_VIEWER_ASSETS_CPP}
          -DNAMES=kViewerJs|kViewerCss|kReportJs -DFILES=${DGAP_VIEWER_ASSET_LIST}
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${DGAP_VIEWER_ASSETS} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding the viewer's JavaScript and CSS" VERBATIM)
file(GLOB DGAP_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dgap_viewer ${DGAP_VIEWER_SOURCES} ${DGAP_VIEWER_ASSETS_CPP})
target_include_directories(dgap_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dgap_viewer PUBLIC dgap_scene nlohmann_json::nlohmann_json
                      PRIVATE ZLIB::ZLIB dgap_warnings)
