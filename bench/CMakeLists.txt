# Google Benchmark programs: one per module. Run e.g. build/bench/sim_bench.
file(GLOB DGAP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${DGAP_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE dgap_cli benchmark::benchmark dgap_warnings)
  target_compile_definitions(${name} PRIVATE DGAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
