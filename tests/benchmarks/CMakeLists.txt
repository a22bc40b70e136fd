# Google Benchmark programs: tests/benchmarks/bench_<name>.cpp, at the build's optimisation,
# written to <build>/tests/bench_<name>. Built, not run by ctest (CI runs them briefly;
# scripts/benchmark-care writes the CARE comparison with SciPy).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  file(GLOB WALTERS_BENCHMARKS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
  foreach(source IN LISTS WALTERS_BENCHMARKS)
    get_filename_component(name "${source}" NAME_WE)
    add_executable(${name} "${source}")
    target_link_libraries(${name} PRIVATE walters benchmark::benchmark benchmark::benchmark_main)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
    walters_set_warnings(${name})
  endforeach()
else()
  message(STATUS "walters: Google Benchmark not found (libbenchmark-dev); no benchmarks")
endif()
