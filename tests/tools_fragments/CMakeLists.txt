# Tests of the fragment tools and the ingestion accounting (issue 6).
find_package(nlohmann_json REQUIRED)
foisph_test(test_fragment_identification LABEL unit
  SOURCES test_fragment_identification.cpp LIBS foisph_fragments)
foisph_test(test_fragment_trajectories LABEL unit
  SOURCES test_fragment_trajectories.cpp LIBS foisph_fragments)
foisph_test(test_mass_grid LABEL unit
  SOURCES test_mass_grid.cpp LIBS foisph_ingestion OpenVDB::openvdb)
foisph_test(test_ingestion_probe LABEL unit
  SOURCES test_ingestion_probe.cpp LIBS foisph_ingestion)
foisph_test(test_fragments_command LABEL unit
  SOURCES test_fragments_command.cpp LIBS foisph_fragments HDF5::HDF5 nlohmann_json::nlohmann_json OpenVDB::openvdb)
target_compile_definitions(test_fragments_command PRIVATE FOISPH_FRAGMENTS_PYTHON="${FOISPH_PYTHON_EXE}")
foisph_test(test_grid_segmentation LABEL unit
  SOURCES test_grid_segmentation.cpp LIBS foisph_fragments)
