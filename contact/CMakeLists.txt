add_library(foisph_contact rigid_wall.cpp)
target_include_directories(foisph_contact PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foisph_contact PUBLIC foisph_sph)
