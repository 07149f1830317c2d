# diagnosis/: what the model gets wrong: candidate causes as model extensions, their fits,
# held-out selection, the report, and synthetic experiments with hidden effects (two synthesizers).
# May use: experiments, rao, timedomain, wake, core, Eigen, toml++, nlohmann-json, FFTW, OpenMP.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
hydrobem_add_library(diagnosis SOURCES ${sources}
  DEPS hydrobem::experiments hydrobem::rao hydrobem::timedomain hydrobem::wake hydrobem::core Eigen3::Eigen tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json hydrobem_fftw3)
target_link_libraries(hydrobem_diagnosis PRIVATE OpenMP::OpenMP_CXX)
