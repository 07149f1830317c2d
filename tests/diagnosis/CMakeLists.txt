file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
hydrobem_add_test(diagnosis_tests SOURCES ${sources} DEPS hydrobem::diagnosis nlohmann_json::nlohmann_json)
# diagnose_cli_test.cpp and synthesize_command_test.cpp run the hydrobem program.
add_dependencies(diagnosis_tests hydrobem)
