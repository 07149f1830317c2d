hydrobem_add_test(core_tests
  SOURCES error_test.cpp text_reader_test.cpp atomic_file_test.cpp toml_reader_test.cpp dispersion_test.cpp
          progress_text_test.cpp output_time_test.cpp process_group_test.cpp record_file_test.cpp
          build_identity_test.cpp
  DEPS hydrobem::core)
