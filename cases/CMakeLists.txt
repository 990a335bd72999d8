if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ingestion/CMakeLists.txt)
  add_subdirectory(ingestion)
endif()
include(scene_lib.cmake)  # target foisph_scene: TOML -> validated Scene

find_package(nlohmann_json REQUIRED)
add_library(foisph_cases
  particle_snapshots.cpp
  run_output.cpp
  simulation.cpp
)
target_include_directories(foisph_cases PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foisph_cases PUBLIC foisph_scene foisph_contact foisph_sph
  nlohmann_json::nlohmann_json PRIVATE HDF5::HDF5)
