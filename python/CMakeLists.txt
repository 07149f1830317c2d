# python/: the Python module `hydrobem`, a thin layer over the libraries (pybind11): the compiled
# part hydrobem._hydrobem (the *.cpp here) and the package around it (hydrobem/*.py).
# May use: every library (not apps/).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(hydrobem_python MODULE ${sources})
# In the build tree the package is build/python/hydrobem: PYTHONPATH=build/python imports it.
set(package_dir ${PROJECT_BINARY_DIR}/python/hydrobem)
set_target_properties(hydrobem_python PROPERTIES OUTPUT_NAME _hydrobem
                      LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_include_directories(hydrobem_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(hydrobem_python PRIVATE hydrobem::run hydrobem::timedomain
                      hydrobem::experiments hydrobem::diagnosis nlohmann_json::nlohmann_json)

file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hydrobem/*.py)
set(copied)
foreach(file ${package_files})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${package_dir}/${name}
                     DEPENDS ${file})
  list(APPEND copied ${package_dir}/${name})
endforeach()
add_custom_target(hydrobem_python_package ALL DEPENDS ${copied})
add_dependencies(hydrobem_python hydrobem_python_package)

# `cmake --install build` puts the package where Debian's python3 finds it for the prefix
# (/usr/local/lib/python3/dist-packages by default); -DHYDROBEM_PYTHON_INSTALL_DIR to change.
set(HYDROBEM_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where cmake --install puts the Python package hydrobem (relative to the prefix)")
install(TARGETS hydrobem_python LIBRARY DESTINATION ${HYDROBEM_PYTHON_INSTALL_DIR}/hydrobem)
install(FILES ${package_files} DESTINATION ${HYDROBEM_PYTHON_INSTALL_DIR}/hydrobem)
