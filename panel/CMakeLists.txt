# panel/: the constant-panel BEM (influence matrices, radiation, diffraction, excitation).
# May use: core, green, meshes, Eigen, LAPACK (OpenBLAS, threaded), OpenMP, UMFPACK (SuiteSparse).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
hydrobem_add_library(panel SOURCES ${sources}
  DEPS hydrobem::core hydrobem::green hydrobem::meshes Eigen3::Eigen OpenMP::OpenMP_CXX
       LAPACK::LAPACK BLAS::BLAS lapacke SuiteSparse::UMFPACK)
# The centroid rule's batch loop vectorises only when sqrt need not set errno and its lanes may
# compute both sides of a selection (FP exceptions are never trapped here); neither option
# changes a value. No FMA contraction in its AVX2 / AVX-512 clones (GCC contracts by default in
# C++), so that every lane has the scalar rule's bits (panel/wave_centroid_batch.hpp).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/wave_centroid_batch.cpp
                            PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
