# run/: the run workflow shared by `hydrobem solve`, `hydrobem convergence` and python/: the TOML
# run file, the WAMIT input set, and the pipeline from a mesh to every table and plot.
# May use: core, meshes, panel, rao.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
hydrobem_add_library(run SOURCES ${sources}
  DEPS hydrobem::core hydrobem::meshes hydrobem::panel hydrobem::rao Eigen3::Eigen
       OpenSSL::Crypto)
