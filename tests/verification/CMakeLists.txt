# Verification cases of docs/cases.md run in-process (label verification; part
# of the default suite, a few minutes on 2 cores).
foisph_test(test_c1_bird_plate LABEL verification SOURCES test_c1_bird_plate.cpp impact_run.cpp
  LIBS foisph_cases TIMEOUT 900)
foisph_test(test_c2_ice_plate LABEL verification SOURCES test_c2_ice_plate.cpp impact_run.cpp
  LIBS foisph_cases TIMEOUT 900)
foisph_test(test_ingestion_in_run LABEL unit THREADS 2 SOURCES test_ingestion_in_run.cpp LIBS foisph_cases)
foisph_test(test_initial_states LABEL unit THREADS 2 SOURCES test_initial_states.cpp test_particle_files.cpp LIBS foisph_cases)
foisph_test(test_shock_suite LABEL verification SOURCES test_shock_suite.cpp shock_figures.cpp
  LIBS foisph_cases foisph_verify TIMEOUT 900)
# The shock suite at the study's finest pitch (label long, on demand).
foisph_test(test_shock_long LABEL long SOURCES test_shock_long.cpp shock_figures.cpp
  LIBS foisph_cases foisph_verify TIMEOUT 900)
# The fan cases C5 and C6 end to end through `foisph run` (label long, on
# demand: ctest -L long; each under 10 minutes on 2 cores, the timeout).
# C5's band check needs its three pitch runs (fixture c5_sweep).
if(TARGET foisph)
  find_package(nlohmann_json REQUIRED)
  set(c5_runs FanLong.C5At10mmPitch FanLong.C5At7mmPitch FanLong.C5At5mmPitch)
  set(c5_check FanLong.C5BirdImpulseSumFollowsTheDeflectingBladeEstimate)
  foisph_test(test_fan_long LABEL long SOURCES test_fan_long.cpp LIBS foisph_verify nlohmann_json::nlohmann_json
    TIMEOUT 600 TESTS ${c5_runs} ${c5_check}
    FanLong.C6CoreFractionInsideTheSplitterAt02m FanLong.C6CoreFractionOutsideTheSplitterAt06m)
  set_tests_properties(${c5_runs} PROPERTIES FIXTURES_SETUP c5_sweep)
  set_tests_properties(${c5_check} PROPERTIES FIXTURES_REQUIRED c5_sweep PROCESSORS 1)
  target_compile_definitions(test_fan_long PRIVATE FOISPH_EXE="$<TARGET_FILE:foisph>")
  add_dependencies(test_fan_long foisph)
endif()
