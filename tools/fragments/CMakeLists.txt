# Fragment identification (cell list, cross-checked on an OpenVDB grid), trajectories and the `foisph fragments` command.
find_package(nlohmann_json REQUIRED)
add_library(foisph_fragments
  fragments.cpp
  grid_segmentation.cpp
  trajectories.cpp
  commands.cpp
)
target_include_directories(foisph_fragments PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foisph_fragments
  PUBLIC foisph_command_line foisph_sph foisph_ingestion foisph_particles_h5 foisph_run_summary Eigen3::Eigen
  PRIVATE HDF5::HDF5 nlohmann_json::nlohmann_json OpenVDB::openvdb)
# The plot runs with Debian's interpreter when present (its matplotlib belongs
# to /usr/bin/python3), else with the first python3 on PATH.
find_program(FOISPH_PYTHON_EXE NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FOISPH_PYTHON_EXE)
  find_program(FOISPH_PYTHON_EXE NAMES python3)
endif()
target_compile_definitions(foisph_fragments PRIVATE
  FOISPH_PLOT_FRAGMENTS_SCRIPT="${PROJECT_SOURCE_DIR}/tools/plot_fragments.py"
  FOISPH_FRAGMENTS_PYTHON="${FOISPH_PYTHON_EXE}")
