add_library(foisph_shells
  materials.cpp
  mesh.cpp
  part_state.cpp
  preload.cpp
  running_twist.cpp
  shell_model.cpp
  shell_fields.cpp
  shell_part_spec.cpp)
target_include_directories(foisph_shells PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foisph_shells PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)

# Gmsh MSH 4.1 files of shell surfaces, read and written without the Gmsh
# library, and CAD files meshed by the gmsh command.
add_library(foisph_shells_gmsh gmsh/msh_file.cpp gmsh/cad.cpp)
target_link_libraries(foisph_shells_gmsh PUBLIC foisph_shells)

# The [[shell]] scene keys, the shells' [run] key, and the parts built from
# them (with the preload cache policy).
add_library(foisph_shells_keys scene_keys.cpp scene_parts.cpp)
target_link_libraries(foisph_shells_keys PUBLIC foisph_shells foisph_schema PRIVATE foisph_shells_gmsh)

# Without errno for maths, the element kinematics' square roots in lanes
# are one vector instruction, not four library calls behind a branch.
# Without FMA contraction, an element computed in a lane of a batch and one
# computed alone (a section's remainder) run the same rounded operations,
# so an element's forces do not depend on how the live elements group
# (tests/shells/test_element_batches.cpp compares the two bit for bit).
set_source_files_properties(shell_model.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-ffp-contract=off")
