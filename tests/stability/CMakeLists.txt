# Stability suite (issue 7): hard cases run in process from the scenes in
# cases/scenes/stability/ (label "stability", each case under 2 minutes on
# 2 cores), and the fuzz seed corpus as a plain loader test (label "unit").
find_package(nlohmann_json REQUIRED)
foisph_test(test_stability LABEL stability
  SOURCES test_stability.cpp
  LIBS foisph_cases foisph_scene OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
  # Each case takes under 1 minute of 2 cores (under 2 minutes of wall
  # time on 2 free cores); the timeout leaves room for a shared machine.
  TIMEOUT 300)

foisph_test(test_eroding_blade LABEL stability
  SOURCES test_eroding_blade.cpp
  LIBS foisph_cases foisph_scene OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
  TIMEOUT 300)

foisph_test(test_scene_corpus LABEL unit
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz/test_scene_corpus.cpp
  LIBS foisph_scene
  TIMEOUT 60)

# The libFuzzer target (clang only, its own build folder): see tests/fuzz/README.md.
option(FOISPH_FUZZ "Build the libFuzzer target fuzz_scene_loader (needs clang)" OFF)
if(FOISPH_FUZZ)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../fuzz ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
endif()
