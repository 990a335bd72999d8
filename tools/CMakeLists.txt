# Libraries of the post-processing tools, each in its own folder, then the
# `foisph` command that dispatches to them.
set(FOISPH_TOOL_PARTS "verify;fragments" CACHE STRING "tool libraries to build")
foreach(part ${FOISPH_TOOL_PARTS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
