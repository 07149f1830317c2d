hydrobem_add_library(core
  SOURCES error.cpp atomic_file.cpp dispersion.cpp text_reader.cpp toml_reader.cpp text_format.cpp
          progress_text.cpp output_time.cpp process_group.cpp record_file.cpp build_identity.cpp
  DEPS Eigen3::Eigen tomlplusplus::tomlplusplus ZLIB::ZLIB)
target_compile_definitions(hydrobem_core PRIVATE HYDROBEM_VERSION="${PROJECT_VERSION}")
# join_process_group() (core/process_group.hpp): MPI's ranks with HYDROBEM_MPI, else one process.
# A library of its own, so that only the program links MPI (not the Python module).
if(HYDROBEM_MPI)
  hydrobem_add_library(core_processes SOURCES process_group_mpi.cpp DEPS hydrobem::core MPI::MPI_CXX)
  # The MPI C interface only (the C++ bindings are deprecated).
  target_compile_definitions(hydrobem_core_processes PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
else()
  hydrobem_add_library(core_processes SOURCES process_group_single.cpp DEPS hydrobem::core)
endif()
