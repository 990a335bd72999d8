# The scene loader: TOML scene files -> validated cases::Scene.
add_library(foisph_scene STATIC
  ${CMAKE_CURRENT_LIST_DIR}/units.cpp
  ${CMAKE_CURRENT_LIST_DIR}/parameters.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_loader.cpp)
target_link_libraries(foisph_scene PUBLIC foisph_eos tomlplusplus::tomlplusplus)
target_include_directories(foisph_scene PUBLIC ${PROJECT_SOURCE_DIR})
