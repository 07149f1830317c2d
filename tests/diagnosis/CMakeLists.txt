file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
hydrobem_add_test(diagnosis_tests SOURCES ${sources} DEPS hydrobem::diagnosis nlohmann_json::nlohmann_json)
# synthesize_command_test.cpp runs the hydrobem program.
add_dependencies(diagnosis_tests hydrobem)
