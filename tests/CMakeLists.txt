# Tests mirror the source tree: tests/<folder>/ tests the library <folder>/.
find_package(GTest REQUIRED)
include(GoogleTest)
foreach(dir core meshes green panel rao timedomain wake experiments diagnosis apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
