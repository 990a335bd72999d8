foisph_test(test_shells_materials LABEL unit
  SOURCES test_ply_failure.cpp test_plasticity.cpp test_spec.cpp test_material_files.cpp test_shell_model.cpp test_leading_edge.cpp test_running_twist.cpp test_ply_batch.cpp test_elastic_point.cpp test_element_batches.cpp
  LIBS foisph_shells tomlplusplus::tomlplusplus)
foisph_test(test_shells_plates LABEL verification SOURCES test_plate_verification.cpp
  LIBS foisph_shells TIMEOUT 300)
# C3 and C4 run their scenes (cases/scenes/shells/) through cases::Simulation.
foisph_test(test_shells_c3 LABEL verification SOURCES test_c3_coupon.cpp LIBS foisph_cases foisph_scene TIMEOUT 300)
foisph_test(test_shells_c4 LABEL verification SOURCES test_c4_blade.cpp LIBS foisph_cases foisph_scene TIMEOUT 300)
