find_package(benchmark REQUIRED)
add_executable(bench_sph bench_sph.cpp)
target_link_libraries(bench_sph PRIVATE foisph_cases benchmark::benchmark)
target_compile_definitions(bench_sph PRIVATE FOISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(FOISPH_BUILD_TESTS)
  # On demand only: ctest -L bench
  add_test(NAME bench_c1_step COMMAND bench_sph --benchmark_min_time=2)
  add_test(NAME bench_c1_compare COMMAND ${PROJECT_SOURCE_DIR}/bench/compare.sh 2 1.5e-3 4e-3 3e-3 2e-3
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(bench_c1_step bench_c1_compare PROPERTIES LABELS bench TIMEOUT 3600 PROCESSORS 2)
endif()
