# Sparse mass accumulation (OpenVDB) and ingestion probes. OpenVDB stays
# behind the pimpl in mass_grid.cpp, so including mass_grid.h is cheap.
add_library(foisph_ingestion
  mass_grid.cpp
  ingestion_probe.cpp
)
target_include_directories(foisph_ingestion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foisph_ingestion
  PUBLIC Eigen3::Eigen
  PRIVATE OpenVDB::openvdb)

# The [[probe]] scene keys.
add_library(foisph_ingestion_keys scene_keys.cpp)
target_link_libraries(foisph_ingestion_keys PUBLIC foisph_schema)
