# One test program per library; each globs its folder so that test files can be added freely.
foreach(area core particles mps cpu sampling vtk)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
