# experiments/: measured data (the experiment folder), decay analysis, calibration, RAOs from
# records, replay against the measurement and its misfit, causes, diagnosis and synthetic
# experiments. May use: core, rao, timedomain, FFTW, OpenMP (the diagnosis's folds),
# wake, Eigen, toml++, nlohmann-json (the diagnosis report).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
hydrobem_add_library(experiments SOURCES ${sources}
  DEPS hydrobem::core hydrobem::rao hydrobem::timedomain hydrobem::wake Eigen3::Eigen tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json hydrobem_fftw3)
# OpenMP for the diagnosis's held-out folds (experiments/parallel_for.hpp): private, so that
# only this library's sources compile with it; users link the runtime.
target_link_libraries(hydrobem_experiments PRIVATE OpenMP::OpenMP_CXX)
