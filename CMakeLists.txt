cmake_minimum_required(VERSION 3.22)
project(dgap VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # Release with asserts: optimised, but NDEBUG is not defined.
  set(CMAKE_BUILD_TYPE RelWithAsserts CACHE STRING "Build type" FORCE)
endif()
option(DGAP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DGAP_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(DGAP_BUILD_RENDER "Build the OSMesa renderer" ON)
option(DGAP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DGAP_FUZZ "Build the libFuzzer targets in tests/fuzz/ (clang; see tools/fuzz.sh)" OFF)
option(DGAP_BUILD_PYTHON "Build the Python package dgap (pybind11)" ON)
if(DGAP_BUILD_PYTHON)
  # The libraries are linked into the Python extension, a shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
if(DGAP_SANITIZE)
  # Sanitizer builds exist to run the tests: -O1 with line tables compiles ≈ 2× faster than
  # -O2 -g under ASan and still gives file:line in every report.
  set(CMAKE_CXX_FLAGS_RELWITHASSERTS "-O1 -g1" CACHE STRING "Release with asserts" FORCE)
else()
  set(CMAKE_CXX_FLAGS_RELWITHASSERTS "-O2 -g" CACHE STRING "Release with asserts" FORCE)
endif()

# Reproducibility across builds: no fused multiply-add contraction, no fast-math (STYLE.md).
add_compile_options(-ffp-contract=off)
if(DGAP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(DGAP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# ccache when installed (tools/install-deps.sh installs it): paths relative to the source tree
# and no working directory in the hash, so every clone of the project shares one cache.
option(DGAP_CCACHE "Compile through ccache when it is installed" ON)
find_program(DGAP_CCACHE_PROGRAM ccache)
if(DGAP_CCACHE AND DGAP_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
      CCACHE_NOHASHDIR=1 ${DGAP_CCACHE_PROGRAM})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(DgapWarnings)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(box2d CONFIG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(Ceres 2.1 REQUIRED)
if(DGAP_BUILD_RENDER)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
endif()

add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(tools)
if(DGAP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
include(DgapInstall)
if(DGAP_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(DGAP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(DGAP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
