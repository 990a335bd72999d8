# Particle engine: kernel, generators, cell and neighbour lists, the
# neighbour-list rate loop against brute force, reordering of history.
foisph_test(test_sph LABEL unit
  SOURCES test_kernel.cpp test_cube_root.cpp test_generators.cpp test_cell_list.cpp test_rates.cpp test_reorder.cpp
          test_time_step.cpp test_periodic.cpp test_walls.cpp
  LIBS foisph_sph
  TIMEOUT 120)
