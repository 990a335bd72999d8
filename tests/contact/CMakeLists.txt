foisph_test(test_contact_particle_shell LABEL unit THREADS 2 SOURCES test_particle_shell.cpp LIBS foisph_contact)
foisph_test(test_contact_bird_plates LABEL verification SOURCES test_bird_shell_plate.cpp
  LIBS foisph_cases TIMEOUT 600)
foisph_test(test_contact_shell_scene LABEL unit THREADS 2 SOURCES test_shell_scene.cpp LIBS foisph_cases foisph_verify)
foisph_test(test_contact_energy_budget LABEL verification SOURCES test_energy_budget.cpp
  LIBS foisph_cases TIMEOUT 900)
