add_library(foisph_eos tabulated.cpp)
target_include_directories(foisph_eos PUBLIC ${PROJECT_SOURCE_DIR})
