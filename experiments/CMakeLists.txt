# experiments/: measured data (the experiment folder), decay analysis, calibration, RAOs from
# records, replay against the measurement and its misfit. May use: core, rao, timedomain, FFTW,
# wake, Eigen, toml++. The diagnosis that builds on it is diagnosis/.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
hydrobem_add_library(experiments SOURCES ${sources}
  DEPS hydrobem::core hydrobem::rao hydrobem::timedomain hydrobem::wake Eigen3::Eigen tomlplusplus::tomlplusplus hydrobem_fftw3)
