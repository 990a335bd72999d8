# Declared scene parameters and units: the physics-free machinery every
# module's scene keys are written with. Needs only toml++, so any module
# may link it without depending on the rest of cases/.
add_library(foisph_schema units.cpp parameters.cpp)
target_include_directories(foisph_schema PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foisph_schema PUBLIC tomlplusplus::tomlplusplus)
