# timedomain/: the separate time-domain stepper (reads tables from files). May use: core, rao,
# FFTW, Eigen, toml++, LAPACK (the eigenvalues of the step-size check), nlohmann_json (the
# summary of a run, timedomain/simulation_summary.hpp).
find_library(FFTW3_LIBRARY fftw3 REQUIRED)
find_path(FFTW3_INCLUDE_DIR fftw3.h REQUIRED)
add_library(hydrobem_fftw3 INTERFACE)
target_include_directories(hydrobem_fftw3 INTERFACE ${FFTW3_INCLUDE_DIR})
target_link_libraries(hydrobem_fftw3 INTERFACE ${FFTW3_LIBRARY})
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
hydrobem_add_library(timedomain SOURCES ${sources}
  DEPS hydrobem::core hydrobem::rao Eigen3::Eigen tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json hydrobem_fftw3 LAPACK::LAPACK lapacke)
