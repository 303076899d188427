# libFuzzer targets (clang only; tools/fuzz.sh builds and runs them). Every library in this
# build is instrumented by the top-level DGAP_FUZZ flags; the targets add libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DGAP_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++)")
endif()

# The results reader without the rest of dgap_cli (no planner, no Ipopt).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/git_revision.cpp
  "namespace dgap::tools { extern const char* const kGitRevision = \"fuzz\"; }\n")
add_library(dgap_fuzz_results STATIC
  ${PROJECT_SOURCE_DIR}/tools/batch/src/bench_results.cpp
  ${PROJECT_SOURCE_DIR}/tools/batch/src/natural_less.cpp
  ${PROJECT_SOURCE_DIR}/tools/harness/src/provenance.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/git_revision.cpp)
target_include_directories(dgap_fuzz_results PUBLIC ${PROJECT_SOURCE_DIR}/tools/batch/include
  ${PROJECT_SOURCE_DIR}/tools/harness/include)

target_link_libraries(dgap_fuzz_results PUBLIC dgap_sim nlohmann_json::nlohmann_json)
target_compile_definitions(dgap_fuzz_results PRIVATE DGAP_BUILD_TYPE="fuzz"
  DGAP_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}" DGAP_SANITIZED=1)

foreach(target scenario_yaml world_yaml ros_map arena_json results_jsonl)
  add_executable(${target}_fuzzer ${target}_fuzzer.cpp)
  target_link_libraries(${target}_fuzzer PRIVATE dgap_sim dgap_yaml nlohmann_json::nlohmann_json)
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(results_jsonl_fuzzer PRIVATE dgap_fuzz_results)
