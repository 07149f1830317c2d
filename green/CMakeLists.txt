# green/: free-surface Green functions and Rankine panel integrals. May use: core, Eigen.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The deep-water kernel's tables are fitted once, at build time (green/deep_water_tables.hpp):
# the fit's code as an object library shared by the generator and the library, the generator
# run whenever it changes, its output compiled into the library.
set(fit_sources ${CMAKE_CURRENT_SOURCE_DIR}/deep_water_tables.cpp
                ${CMAKE_CURRENT_SOURCE_DIR}/deep_water_quadrature.cpp)
set(generator_source ${CMAKE_CURRENT_SOURCE_DIR}/deep_water_table_generator.cpp)
list(REMOVE_ITEM sources ${fit_sources} ${generator_source})
add_library(hydrobem_green_fit OBJECT ${fit_sources})
target_include_directories(hydrobem_green_fit PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hydrobem_green_fit PUBLIC hydrobem::core Eigen3::Eigen)
add_executable(deep_water_table_generator ${generator_source})
target_link_libraries(deep_water_table_generator PRIVATE hydrobem_green_fit)
set(table_data ${CMAKE_CURRENT_BINARY_DIR}/deep_water_table_data.cpp)
add_custom_command(OUTPUT ${table_data}
                   COMMAND deep_water_table_generator ${table_data}
                   DEPENDS deep_water_table_generator
                   COMMENT "Fitting the deep-water Green function tables")

hydrobem_add_library(green SOURCES ${sources} ${table_data} $<TARGET_OBJECTS:hydrobem_green_fit>
                     DEPS hydrobem::core Eigen3::Eigen)
# No FMA contraction in the kernel, scalar and batched (the batch's AVX2 / AVX-512 clones, a
# -march=native build): every lane of the batch must have the scalar kernel's bits
# (green/deep_water_batch.hpp), and GCC contracts by default in C++.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/deep_water.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/deep_water_batch.cpp
                            PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
