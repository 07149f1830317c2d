# python tests: the Python module (python/) and the examples (examples/python/), with Debian's
# python3-pytest, one CTest test per test file (so that ctest -j runs them side by side). They
# import the package from the build tree and compare with the hydrobem program.
file(GLOB test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${test_files})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;HYDROBEM_BINARY=$<TARGET_FILE:hydrobem>;HYDROBEM_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data;HYDROBEM_EXAMPLES=${PROJECT_SOURCE_DIR}/examples/python;HYDROBEM_BUILD_DIR=${PROJECT_BINARY_DIR};CMAKE_COMMAND=${CMAKE_COMMAND}")
endforeach()
