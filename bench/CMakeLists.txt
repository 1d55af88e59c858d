# One Google Benchmark executable per bench/*_bench.cpp (configure with -DLIFTDYN_BUILD_BENCHMARKS=ON;
# bench/run_benchmarks.sh builds and runs them beside the SciPy comparisons).
find_package(benchmark REQUIRED)
file(GLOB LIFTDYN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${LIFTDYN_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE liftdyn::liftdyn benchmark::benchmark liftdyn_warnings)
  target_compile_definitions(${name} PRIVATE LIFTDYN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endforeach()
