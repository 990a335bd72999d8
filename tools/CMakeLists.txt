# Libraries of the post-processing tools, each in its own folder, then the
# `foisph` command that dispatches to them.
foreach(part verify fragments)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
