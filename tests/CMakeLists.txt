find_package(GTest REQUIRED)
include(GoogleTest)

# foisph_test(NAME LABEL <label> SOURCES <files> LIBS <targets> [TIMEOUT s] [THREADS n]
#             [TESTS <Suite.Name>...])
# One executable per test file group; every test carries a ctest label
# (unit, verification, stability). The default suite (.ci/run) runs unit
# and verification tests without the "long" label.
#
# THREADS is how many cores the executable's tests keep busy: 2 for the
# labels that run simulations on two threads (verification, stability,
# long), 1 for unit tests unless they say otherwise. ctest reads it as the
# PROCESSORS property, so `ctest -jN` never starts more threads than N
# cores, and OMP_NUM_THREADS gives a test that takes OpenMP's default the
# count it declared. A test that sets its own count keeps it.
# TESTS lists the executable's tests by name instead of discovering them at
# build time, so that the caller can give single tests ctest properties
# (fixtures: a test that needs the runs of others); each must run exactly
# one test and pass it, so a name that matches no test fails.
# OMP_WAIT_POLICY=PASSIVE: a thread that waits at a barrier sleeps instead
# of spinning, so tests that share the cores under `ctest -j` (or beside
# another job) do not take each other's time slices.
function(foisph_test name)
  cmake_parse_arguments(T "" "LABEL;TIMEOUT;THREADS" "SOURCES;LIBS;TESTS" ${ARGN})
  if(NOT T_LABEL)
    set(T_LABEL unit)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  if(NOT T_THREADS)
    if(T_LABEL STREQUAL "unit")
      set(T_THREADS 1)
    else()
      set(T_THREADS 2)
    endif()
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    FOISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FOISPH_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(environment "OMP_NUM_THREADS=${T_THREADS};OMP_WAIT_POLICY=PASSIVE")
  if(T_TESTS)
    foreach(test ${T_TESTS})
      add_test(NAME ${test} COMMAND ${name} --gtest_filter=${test})
      set_tests_properties(${test} PROPERTIES LABELS "${T_LABEL}" TIMEOUT ${T_TIMEOUT} PROCESSORS ${T_THREADS}
                                              PASS_REGULAR_EXPRESSION "\\[  PASSED  \\] 1 test\\.")
      set_property(TEST ${test} PROPERTY ENVIRONMENT "${environment}")
    endforeach()
  else()
    gtest_discover_tests(${name}
      PROPERTIES LABELS "${T_LABEL}" TIMEOUT ${T_TIMEOUT} PROCESSORS ${T_THREADS} ENVIRONMENT "${environment}"
      DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# Each module owns the folder of its tests.
foreach(module eos sph shells contact cases cli tools tools_fragments import verification stability)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# Every citation of docs/physics.md and docs/cases.md in the tracked files
# resolves to a section, equation or case there (scripts/check_citations.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(FOISPH_CITATION_CHECKER ${PROJECT_SOURCE_DIR}/scripts/check_citations.py)
add_test(NAME CitationsResolve COMMAND ${Python3_EXECUTABLE} ${FOISPH_CITATION_CHECKER}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The checker on its own good and bad samples, and on a file holding a
# citation of a section that does not exist: it must list file:line.
add_test(NAME CitationsCheckerSelfTest COMMAND ${Python3_EXECUTABLE} ${FOISPH_CITATION_CHECKER} --self-test)
# (The section sign comes from a variable so that this file holds no such citation.)
set(section_sign "§")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_citation.md "A step (docs/physics.md ${section_sign}99).\n")
add_test(NAME CitationsCheckerRejectsMissingSection
         COMMAND ${Python3_EXECUTABLE} ${FOISPH_CITATION_CHECKER} ${CMAKE_CURRENT_BINARY_DIR}/bad_citation.md)
set_tests_properties(CitationsCheckerRejectsMissingSection PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_citation\\.md:1: .*no section .*99 in docs/physics\\.md.*1 unresolved citation")
set_tests_properties(CitationsResolve CitationsCheckerSelfTest CitationsCheckerRejectsMissingSection
  PROPERTIES LABELS unit TIMEOUT 60)
