add_library(foisph_sph
  cell_list.cpp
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
