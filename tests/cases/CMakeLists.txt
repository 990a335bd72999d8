# Scene files: units, the declared-parameter reader, the loader and every
# scene under cases/scenes (the bad scenes live in bad_scenes/).
foisph_test(test_scene_loader LABEL unit
  SOURCES test_units.cpp test_scene_loader.cpp test_bad_scenes.cpp test_scene_keys.cpp
  LIBS foisph_scene)
