# One GoogleTest executable per module; test files mirror the sources they test, file for file
# (tests/integration/ holds the cross-cutting ones).
include(GoogleTest)

add_library(dgap_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/test_paths.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/dgap_cli.cpp)
target_include_directories(dgap_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(dgap_test_support PUBLIC
  DGAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DGAP_ARENA_DIR="${PROJECT_SOURCE_DIR}/../shared/arena")
target_link_libraries(dgap_test_support PUBLIC GTest::gtest)

# dgap_add_test_suite(NAME DIR LIBS...): every *_test.cpp under DIR becomes part of NAME, but
# for those in a sub-folder that is a suite of its own (a library of its own in the sources).
set(DGAP_OWN_SUITE_DIRS planner/baselines)
function(dgap_add_test_suite name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  foreach(own IN LISTS DGAP_OWN_SUITE_DIRS)
    if(NOT own STREQUAL dir)
      list(FILTER sources EXCLUDE REGEX "^${CMAKE_CURRENT_SOURCE_DIR}/${own}/")
    endif()
  endforeach()
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} dgap_test_support GTest::gtest_main GTest::gmock
                        dgap_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/support/lsan.supp")
endfunction()

dgap_add_test_suite(sim_tests sim dgap_sim dgap_yaml)
dgap_add_test_suite(planner_tests planner dgap_planner)
dgap_add_test_suite(baselines_tests planner/baselines dgap_baselines)
dgap_add_test_suite(tools_tests tools dgap_cli)
# Cross-cutting tests that mirror no single source: allocation-free hot loops across planners,
# batch workflows and the bad-input corpus through the built dgap binary.
dgap_add_test_suite(integration_tests integration dgap_cli)
dgap_add_test_suite(scene_tests scene dgap_scene)
if(DGAP_BUILD_RENDER)
  dgap_add_test_suite(render_tests render dgap_render)
endif()

# The installed package and a moved install (issue 19); select with ctest -L install.
foreach(mode IN ITEMS package relocation)
  add_test(NAME install_${mode}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${mode})
  set_tests_properties(install_${mode} PROPERTIES LABELS install TIMEOUT 300
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/support/lsan.supp")
endforeach()

# A one-node Slurm cluster on this machine runs a sharded batch (tools/slurm-test.sh); skipped,
# with the reason, where munged/slurmctld/slurmd cannot start. Select with ctest -L slurm.
add_test(NAME slurm_cluster COMMAND bash ${PROJECT_SOURCE_DIR}/tools/slurm-test.sh $<TARGET_FILE:dgap>)
set_tests_properties(slurm_cluster PROPERTIES LABELS slurm TIMEOUT 600 SKIP_RETURN_CODE 77
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/support/lsan.supp")

if(DGAP_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The HTML viewer and report in headless Chromium (tests/browser/, Selenium); skipped with the
# reason where Chromium is not installed. Screenshots land in build/test-artifacts/.
# Debian's interpreter: python3-selenium and python3-pytest install into it.
find_program(DGAP_BROWSER_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT DGAP_BROWSER_PYTHON)
  find_program(DGAP_BROWSER_PYTHON python3)
endif()
if(DGAP_BROWSER_PYTHON)
  add_test(NAME browser_tests
           COMMAND ${DGAP_BROWSER_PYTHON} -m pytest -q -rs -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/browser
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(browser_tests PROPERTIES TIMEOUT 600 LABELS browser
    ENVIRONMENT "DGAP_EXE=$<TARGET_FILE:dgap>;DGAP_ARTIFACT_DIR=${PROJECT_BINARY_DIR}/test-artifacts;PYTHONDONTWRITEBYTECODE=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/support/lsan.supp")
endif()
