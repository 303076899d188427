# The Python package `dgap`: the extension `_dgap` (pybind11) plus the pure-Python part, laid out
# as a package in build/python/dgap (importable with PYTHONPATH=build/python) and installed into
# the interpreter's site directory by `cmake --install`.
#
# Debian's interpreter is the one tools/install-deps.sh installs NumPy and pytest for; prefer it
# over another python3 earlier on PATH (pass -DPython_EXECUTABLE=... to choose one).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the dgap package")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(DGAP_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/dgap)
pybind11_add_module(_dgap MODULE
  src/module.cpp src/env.cpp src/planner_binding.cpp src/learned_binding.cpp src/vec_env.cpp
  src/vec_env_binding.cpp)
target_link_libraries(_dgap PRIVATE dgap_harness dgap_warnings)
set_target_properties(_dgap PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DGAP_PYTHON_PACKAGE_DIR})

# The pure-Python files, copied at configure time (CMake re-runs when one changes).
file(GLOB DGAP_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dgap/*.py)
foreach(src ${DGAP_PYTHON_SOURCES})
  get_filename_component(name ${src} NAME)
  configure_file(${src} ${DGAP_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
endforeach()

# Install into the site directory below the install prefix: the interpreter's own platlib when
# it lies below the prefix (Debian: /usr/local/lib/python3.X/dist-packages), else the standard
# lib/python3.X/site-packages.
if(NOT DEFINED DGAP_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                  OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
  file(RELATIVE_PATH site_rel ${CMAKE_INSTALL_PREFIX} ${platlib})
  if(site_rel MATCHES "^\\.\\.")
    set(site_rel lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages)
  endif()
  set(DGAP_PYTHON_INSTALL_DIR ${site_rel} CACHE STRING
      "Where cmake --install puts the dgap package, relative to CMAKE_INSTALL_PREFIX")
endif()
install(TARGETS _dgap LIBRARY DESTINATION ${DGAP_PYTHON_INSTALL_DIR}/dgap)
install(FILES ${DGAP_PYTHON_SOURCES} DESTINATION ${DGAP_PYTHON_INSTALL_DIR}/dgap)
