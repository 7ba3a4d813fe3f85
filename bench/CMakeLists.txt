# One Google Benchmark program per bench/*_bench.cpp; they are built, never run by ctest.
file(GLOB SHIPMOTION_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(bench_source ${SHIPMOTION_BENCH_SOURCES})
  get_filename_component(bench_name ${bench_source} NAME_WE)
  add_executable(${bench_name} ${bench_source})
  target_compile_options(${bench_name} PRIVATE ${SHIPMOTION_WARNINGS})
  target_link_libraries(${bench_name} PRIVATE shipmotion benchmark::benchmark)
endforeach()
