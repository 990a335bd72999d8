add_library(foisph_sph
  cell_list.cpp
  entry_arena.cpp
  eos_update.cpp
  generators.cpp
  neighbour_list.cpp
  particles.cpp
  periodic_box.cpp
  rates.cpp
  time_step.cpp
  wall_particles.cpp
)
target_include_directories(foisph_sph PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foisph_sph PUBLIC foisph_eos Eigen3::Eigen OpenMP::OpenMP_CXX)

# The scene keys of [[material]], [[body]] and the SPH step's [run] keys.
add_library(foisph_sph_keys scene_keys.cpp)
target_link_libraries(foisph_sph_keys PUBLIC foisph_eos_keys foisph_schema)
# The pair loop's sqrt must not set errno (nothing reads it): with errno a
# square root is a library call behind a branch, not one vector instruction
# for the four lanes (sph/rates.cpp same_material_sums).
set_source_files_properties(rates.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-mprefer-vector-width=256")
