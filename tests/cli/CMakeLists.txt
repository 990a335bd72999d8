# The scene-to-run path: scene-driven physics in process (cases::Simulation),
# and the `foisph run` command end to end (exit codes, files, summary,
# thread determinism, output size).
foisph_test(test_scene_physics LABEL unit
  SOURCES test_scene_physics.cpp
  LIBS foisph_cases foisph_scene
  TIMEOUT 120)

find_package(nlohmann_json REQUIRED)
if(TARGET foisph)
  foisph_test(test_cli LABEL unit THREADS 2
    SOURCES test_cli.cpp
    LIBS foisph_scene nlohmann_json::nlohmann_json
    TIMEOUT 180)
  target_compile_definitions(test_cli PRIVATE FOISPH_EXE="$<TARGET_FILE:foisph>")
  add_dependencies(test_cli foisph)
endif()

if(TARGET foisph)
  foisph_test(test_restart LABEL unit THREADS 2
    SOURCES test_restart.cpp
    LIBS nlohmann_json::nlohmann_json foisph_particles_h5 foisph_cases
    TIMEOUT 300)
  target_compile_definitions(test_restart PRIVATE FOISPH_EXE="$<TARGET_FILE:foisph>")
  add_dependencies(test_restart foisph)
endif()

if(TARGET foisph)
  foisph_test(test_run_safety LABEL unit THREADS 2
    SOURCES test_run_safety.cpp
    LIBS nlohmann_json::nlohmann_json
    TIMEOUT 300)
  target_compile_definitions(test_run_safety PRIVATE FOISPH_EXE="$<TARGET_FILE:foisph>")
  target_include_directories(test_run_safety PRIVATE ${PROJECT_SOURCE_DIR})  # cases/run_summary.h cost_keys()
  add_dependencies(test_run_safety foisph)
endif()
