# libFuzzer target for the scene loader (issue 7). Added by
# tests/stability/CMakeLists.txt when FOISPH_FUZZ is ON; needs clang
# (-DCMAKE_CXX_COMPILER=clang++) and its runtime (Debian: clang,
# libclang-rt-14-dev). How to build and run it: tests/fuzz/README.md.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FOISPH_FUZZ=ON needs clang: configure a separate build folder with "
                      "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
endif()

# The loader is rebuilt here from foisph_scene's own sources, instrumented
# for coverage and AddressSanitizer, with toml++ compiled in (header-only
# mode) rather than taken from the uninstrumented shared library, so that
# the TOML parser's branches guide the fuzzer too.
set(FOISPH_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer -g)
get_target_property(scene_sources foisph_scene SOURCES)
get_target_property(scene_dir foisph_scene SOURCE_DIR)
list(TRANSFORM scene_sources PREPEND "${scene_dir}/")
add_library(foisph_scene_fuzz STATIC ${scene_sources})
target_include_directories(foisph_scene_fuzz PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(foisph_scene_fuzz PUBLIC TOML_HEADER_ONLY=1)
target_compile_options(foisph_scene_fuzz PRIVATE ${FOISPH_FUZZ_FLAGS})
target_link_libraries(foisph_scene_fuzz PUBLIC foisph_eos)

add_executable(fuzz_scene_loader fuzz_scene_loader.cpp)
target_compile_options(fuzz_scene_loader PRIVATE -fsanitize=fuzzer,address -fno-omit-frame-pointer -g)
target_link_options(fuzz_scene_loader PRIVATE -fsanitize=fuzzer,address)
target_link_libraries(fuzz_scene_loader PRIVATE foisph_scene_fuzz)
