cmake_minimum_required(VERSION 3.25)
# C as well as CXX: CMake's FindHDF5 try-compiles a C file.
project(foisph VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=native -DNDEBUG")

# Static libraries: one self-contained executable, whole-program inlining.
set(BUILD_SHARED_LIBS OFF CACHE BOOL "" FORCE)
option(FOISPH_BUILD_TESTS "Build the test suite" ON)
option(FOISPH_BUILD_BENCH "Build the benchmarks" ON)
option(FOISPH_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)

add_compile_options(-Wall -Wextra)
if(FOISPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(GSL REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)
set(BUILD_SHARED_LIBS OFF)  # FindOpenVDB switches it on

# One library per folder; each links only what the dependency direction
# allows (eos <- sph; contact -> sph, shells; cases -> all; tools -> cases),
# so a wrong-way include fails to build. A module's scene keys are a small
# library of their own in its folder (foisph_<module>_keys) on top of
# cases/schema (foisph_schema), which depends on nothing of the project.
add_subdirectory(cases/schema)  # the scene-key machinery every module's keys use (toml++ only)
add_subdirectory(eos)
add_subdirectory(sph)
option(FOISPH_WITH_SHELLS "Build the shell module" ON)
if(FOISPH_WITH_SHELLS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/shells/CMakeLists.txt)
  add_subdirectory(shells)
endif()
add_subdirectory(contact)
add_subdirectory(cases)
add_subdirectory(tools)

if(FOISPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FOISPH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
