# Install rules and the CMake / pkg-config packages (issue 19): `cmake --install build --prefix P`
# gives P/bin/dgap, the dgap_sim, dgap_planner and dgap_baselines libraries with their headers (and the
# header-only dgap_common's),
# the package dgapConfig.cmake exporting dgap::sim, dgap::yaml (the strict YAML reader),
# dgap::planner and dgap::baselines, dgap.pc,
# and the data the commands read (worlds, scenarios, the baseline results, the plot script)
# under P/share/dgap. The build tree gets the same data folder as links to the sources
# (build/share/dgap), so the binary finds its data the same way in both: beside the executable,
# or $DGAP_DATA_DIR (tools/src/data_dir.cpp).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(DGAP_DATA_ITEMS worlds scenarios results tools/plots planner/weights)
set(DGAP_BUILD_DATA_DIR ${PROJECT_BINARY_DIR}/share/dgap)
file(MAKE_DIRECTORY ${DGAP_BUILD_DATA_DIR}/tools ${DGAP_BUILD_DATA_DIR}/planner)
foreach(item IN LISTS DGAP_DATA_ITEMS)
  if(NOT EXISTS ${DGAP_BUILD_DATA_DIR}/${item})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${item} ${DGAP_BUILD_DATA_DIR}/${item} SYMBOLIC)
  endif()
endforeach()

# The headers are installed under include/; the build uses them in place.
# dgap_common's header sits in planner/common/include (sim/ uses it without the planner).
set(DGAP_common_DIR planner/common)
set(DGAP_sim_DIR sim)
set(DGAP_yaml_DIR sim)
set(DGAP_planner_DIR planner)
foreach(lib IN ITEMS common yaml sim planner)
  set(dir ${PROJECT_SOURCE_DIR}/${DGAP_${lib}_DIR}/include)
  set_target_properties(dgap_${lib} PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES
      "$<BUILD_INTERFACE:${dir}>;$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>"
    EXPORT_NAME ${lib})
  if(NOT lib STREQUAL "yaml")  # dgap_yaml's header sits in sim's folder, installed with it
    install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endforeach()
# The baselines' headers sit beside the planner's (dgap/baselines/), installed with them.
set_target_properties(dgap_baselines PROPERTIES EXPORT_NAME baselines)

# A sanitized build's archives need the sanitizer runtime in whatever links them.
set(DGAP_PC_EXTRA_LIBS "")
if(DGAP_SANITIZE)
  foreach(lib IN ITEMS dgap_yaml dgap_sim dgap_planner dgap_baselines)
    target_link_options(${lib} INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
  endforeach()
  set(DGAP_PC_EXTRA_LIBS "-fsanitize=address,undefined")
endif()

install(TARGETS dgap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# dgap_warnings is a private, compile-only dependency; the export needs it named all the same.
install(TARGETS dgap_common dgap_yaml dgap_sim dgap_planner dgap_baselines dgap_warnings EXPORT dgapTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
set(DGAP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/dgap)
install(EXPORT dgapTargets NAMESPACE dgap:: DESTINATION ${DGAP_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/templates/dgapConfig.cmake.in
  ${PROJECT_BINARY_DIR}/dgapConfig.cmake INSTALL_DESTINATION ${DGAP_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/dgapConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/dgapConfig.cmake ${PROJECT_BINARY_DIR}/dgapConfigVersion.cmake
  DESTINATION ${DGAP_CMAKE_DIR})

file(RELATIVE_PATH DGAP_PC_PREFIX_FROM_PCDIR /p/${CMAKE_INSTALL_LIBDIR}/pkgconfig /p)
configure_file(${PROJECT_SOURCE_DIR}/cmake/templates/dgap.pc.in ${PROJECT_BINARY_DIR}/dgap.pc
  @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/dgap.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

set(DGAP_INSTALL_DATA_DIR ${CMAKE_INSTALL_DATADIR}/dgap)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/worlds ${PROJECT_SOURCE_DIR}/scenarios
  ${PROJECT_SOURCE_DIR}/results DESTINATION ${DGAP_INSTALL_DATA_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/plots DESTINATION ${DGAP_INSTALL_DATA_DIR}/tools)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/planner/weights DESTINATION ${DGAP_INSTALL_DATA_DIR}/planner)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/CITATION.cff
  DESTINATION ${CMAKE_INSTALL_DOCDIR})
