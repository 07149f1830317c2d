cmake_minimum_required(VERSION 3.20)
project(hydrobem VERSION 0.1.0 LANGUAGES CXX)

# Release with optimisation unless told otherwise; never -march=native in the default build,
# so the binaries run on any x86-64 Debian 12 machine.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
option(HYDROBEM_NATIVE "Tune for the build machine's CPU (-march=native)" OFF)
option(HYDROBEM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HYDROBEM_BUILD_BENCH "Build the Google Benchmark programs" ON)
# Sanitizers for everything built (gcc or clang), e.g. -DHYDROBEM_SANITIZE=address,undefined
# (scripts/sanitize.sh). UB is fatal (-fno-sanitize-recover), so a test that triggers it fails.
set(HYDROBEM_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list (empty: none)")
# libFuzzer harnesses of every reader (tests/fuzz/, scripts/fuzz.sh); clang only. The libraries
# get libFuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link), the harnesses its main.
option(HYDROBEM_FUZZ "Build the libFuzzer harnesses in tests/fuzz (clang)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(HYDROBEM_NATIVE)
  add_compile_options(-march=native)
endif()
if(HYDROBEM_SANITIZE)
  add_compile_options(-fsanitize=${HYDROBEM_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${HYDROBEM_SANITIZE})
endif()
if(HYDROBEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HYDROBEM_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(assimp REQUIRED)
set(BLA_VENDOR OpenBLAS)
find_package(BLAS REQUIRED)
find_package(LAPACK REQUIRED)
# A sweep's checkpoint (core/record_file.hpp, run/sweep_checkpoint.hpp): zlib's CRC-32 for its
# records, OpenSSL's SHA-256 for the fingerprint of the run it belongs to.
find_package(ZLIB REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# UMFPACK (SuiteSparse, Debian's libsuitesparse-dev: no CMake or pkg-config file there), the
# sparse LU of the iterative solver's near-field preconditioner (panel/), through Eigen's
# UmfPackSupport.
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
add_library(SuiteSparse::UMFPACK UNKNOWN IMPORTED)
set_target_properties(SuiteSparse::UMFPACK PROPERTIES IMPORTED_LOCATION ${UMFPACK_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${UMFPACK_INCLUDE_DIR})
# The Python module `hydrobem` (python/): built when Python 3 and Debian's pybind11 are found,
# unless -DHYDROBEM_BUILD_PYTHON=OFF. The libraries are then compiled position-independent, since
# they are linked into a shared module.
set(PYBIND11_FINDPYTHON ON)
# The Debian interpreter, which has Debian's numpy, xarray and pytest (a python3 first on PATH, as
# pyenv's, may not).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG QUIET)
if(Python3_FOUND AND pybind11_FOUND)
  set(python_found ON)
else()
  set(python_found OFF)
endif()
option(HYDROBEM_BUILD_PYTHON "Build the Python module hydrobem (python/)" ${python_found})
if(HYDROBEM_BUILD_PYTHON AND NOT python_found)
  message(FATAL_ERROR "HYDROBEM_BUILD_PYTHON needs Python 3 (python3-dev) and pybind11-dev")
endif()

# Many machines: `mpirun -n P hydrobem solve` spreads the frequencies over the ranks (Debian's
# Open MPI, libopenmpi-dev). Optional: without it (or with -DHYDROBEM_MPI=OFF) the program builds
# and runs as one process, and refuses to be started by mpirun.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  set(mpi_found ON)
else()
  set(mpi_found OFF)
endif()
option(HYDROBEM_MPI "Spread solve's frequencies over MPI ranks (mpirun)" ${mpi_found})
if(HYDROBEM_MPI AND NOT mpi_found)
  message(FATAL_ERROR "HYDROBEM_MPI needs MPI for C++ (Debian: libopenmpi-dev)")
endif()

include(cmake/hydrobem.cmake)

# One library target per folder of DESIGN.md; each names exactly what it may use.
# The lower layers come first. A folder joins the build when its CMakeLists.txt exists.
foreach(dir core meshes green panel rao run timedomain wake experiments diagnosis)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(apps)
if(HYDROBEM_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(HYDROBEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HYDROBEM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(HYDROBEM_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
