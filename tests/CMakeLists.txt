find_package(GTest REQUIRED)
include(GoogleTest)

# foisph_test(NAME LABEL <label> SOURCES <files> LIBS <targets> [TIMEOUT s])
# One executable per test file group; every test carries a ctest label
# (unit, verification, stability). The default suite (.ci/run) runs unit
# and verification tests without the "long" label.
function(foisph_test name)
  cmake_parse_arguments(T "" "LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_LABEL)
    set(T_LABEL unit)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    FOISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FOISPH_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name}
    PROPERTIES LABELS "${T_LABEL}" TIMEOUT ${T_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()

# Each module owns the folder of its tests.
foreach(module eos sph shells contact cases cli tools tools_fragments verification stability)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
