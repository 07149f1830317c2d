# libFuzzer harnesses, one program per reader (HYDROBEM_FUZZ=ON, clang; scripts/fuzz.sh runs them).
# The libraries are built with -fsanitize=fuzzer-no-link (top-level CMakeLists.txt); each harness
# links libFuzzer's main with -fsanitize=fuzzer.
add_library(hydrobem_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(hydrobem_fuzz_support PUBLIC hydrobem::core)
target_include_directories(hydrobem_fuzz_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(hydrobem_fuzz_support PRIVATE
  HYDROBEM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
  HYDROBEM_FUZZ_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")

# hydrobem_add_fuzzer(NAME SOURCE DEPS ... [EXTENSION ext]): the program fuzz_NAME.
function(hydrobem_add_fuzzer name source)
  cmake_parse_arguments(ARG "" "EXTENSION" "DEPS;SOURCES" ${ARGN})
  add_executable(fuzz_${name} ${source} ${ARG_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE hydrobem_fuzz_support ${ARG_DEPS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  if(ARG_EXTENSION)
    target_compile_definitions(fuzz_${name} PRIVATE HYDROBEM_FUZZ_EXTENSION="${ARG_EXTENSION}")
  endif()
endfunction()

hydrobem_add_fuzzer(gdf gdf_fuzz.cpp DEPS hydrobem::meshes)
foreach(ext stl obj ply)
  hydrobem_add_fuzzer(${ext} assimp_fuzz.cpp DEPS hydrobem::meshes EXTENSION .${ext})
endforeach()
hydrobem_add_fuzzer(pnl pnl_fuzz.cpp DEPS hydrobem::meshes)
hydrobem_add_fuzzer(nemoh nemoh_fuzz.cpp DEPS hydrobem::meshes)
foreach(ext 1 2 3 4 hst mmx)
  hydrobem_add_fuzzer(wamit_${ext} wamit_table_fuzz.cpp DEPS hydrobem::rao EXTENSION .${ext})
endforeach()
hydrobem_add_fuzzer(wamit_pot wamit_pot_fuzz.cpp DEPS hydrobem::rao)
hydrobem_add_fuzzer(wamit_cfg wamit_cfg_fuzz.cpp DEPS hydrobem::rao)
hydrobem_add_fuzzer(wamit_frc wamit_frc_fuzz.cpp DEPS hydrobem::rao)
hydrobem_add_fuzzer(fnames_wam fnames_wam_fuzz.cpp DEPS hydrobem::rao)
hydrobem_add_fuzzer(run_file run_file_fuzz.cpp DEPS hydrobem::run)
hydrobem_add_fuzzer(simulation_file simulation_file_fuzz.cpp DEPS hydrobem::timedomain)
hydrobem_add_fuzzer(experiment_toml experiment_toml_fuzz.cpp DEPS hydrobem::experiments)
hydrobem_add_fuzzer(experiment_csv experiment_csv_fuzz.cpp DEPS hydrobem::experiments)
hydrobem_add_fuzzer(synthesis_spec synthesis_spec_fuzz.cpp DEPS hydrobem::diagnosis)
hydrobem_add_fuzzer(checkpoint checkpoint_fuzz.cpp DEPS hydrobem::run)
