find_package(benchmark REQUIRED)
add_executable(bench_sph bench_sph.cpp)
target_link_libraries(bench_sph PRIVATE foisph_cases benchmark::benchmark)
target_compile_definitions(bench_sph PRIVATE FOISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(FOISPH_BUILD_TESTS)
  # On demand only: ctest -L bench
  add_test(NAME bench_c1_step COMMAND bench_sph --benchmark_min_time=2)
  add_test(NAME bench_c1_cost_4mm COMMAND ${PROJECT_SOURCE_DIR}/bench/c1_cost.sh 4e-3 2e-3
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(bench_c1_step bench_c1_cost_4mm PROPERTIES LABELS bench TIMEOUT 1800)
endif()
