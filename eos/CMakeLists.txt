add_library(foisph_eos tabulated.cpp)
target_include_directories(foisph_eos PUBLIC ${PROJECT_SOURCE_DIR})

# The [material.eos] scene keys (a separate target: the EOS itself needs no TOML).
add_library(foisph_eos_keys scene_keys.cpp)
target_link_libraries(foisph_eos_keys PUBLIC foisph_eos foisph_schema)
