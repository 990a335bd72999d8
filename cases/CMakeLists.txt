if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ingestion/CMakeLists.txt)
  add_subdirectory(ingestion)
endif()

find_package(nlohmann_json REQUIRED)
# TOML scene files -> validated Scene (scene.h); the simulation never sees TOML.
add_library(foisph_scene units.cpp parameters.cpp scene_loader.cpp scene_identity.cpp scene_limits.cpp
  body_geometry.cpp run_estimate.cpp)
target_link_libraries(foisph_scene PUBLIC foisph_eos foisph_sph tomlplusplus::tomlplusplus)
target_include_directories(foisph_scene PUBLIC ${PROJECT_SOURCE_DIR})

add_library(foisph_cases
  particle_snapshots.cpp
  preload_file.cpp
  restart_file.cpp
  run_directory.cpp
  run_output.cpp
  shell_stage.cpp
  simulation.cpp
)
target_include_directories(foisph_cases PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foisph_cases PUBLIC foisph_scene foisph_contact foisph_sph foisph_ingestion
  nlohmann_json::nlohmann_json PRIVATE HDF5::HDF5)
