add_library(foisph_contact rigid_wall.cpp)
target_include_directories(foisph_contact PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foisph_contact PUBLIC foisph_sph)
# Particle-shell contact: the one place that sees both particles and shells.
if(TARGET foisph_shells)
  target_sources(foisph_contact PRIVATE particle_shell.cpp shell_coupling.cpp)
  target_link_libraries(foisph_contact PUBLIC foisph_shells OpenMP::OpenMP_CXX)
endif()

# The [[wall]] and [[contact]] scene keys.
add_library(foisph_contact_keys scene_keys.cpp)
target_include_directories(foisph_contact_keys PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foisph_contact_keys PUBLIC foisph_schema)
