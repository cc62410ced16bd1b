cmake_minimum_required(VERSION 3.18)
project(mpsfloat C)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)
option(MPS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(MPS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(MPI REQUIRED COMPONENTS C)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET petsc)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-openmpi)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)

# Git revision of the build, recorded in every run's summary: regenerated at
# every build (cmake/git_rev.cmake), so it never goes stale.
add_custom_target(mps_git_rev
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/mps_git_rev.h -P ${CMAKE_SOURCE_DIR}/cmake/git_rev.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/mps_git_rev.h)

add_library(mpscore STATIC
  src/log.c src/scene.c src/geometry.c src/particles.c src/grid.c
  src/decomp.c src/halo.c src/operators.c src/boundary.c src/ppe.c
  src/probes.c src/h5io.c src/output.c src/checkpoint.c src/rigid.c src/contact.c src/sim.c)
target_include_directories(mpscore PUBLIC include ${METIS_INCLUDE_DIR})
target_include_directories(mpscore PRIVATE ${CMAKE_BINARY_DIR}/generated)
add_dependencies(mpscore mps_git_rev)
target_link_libraries(mpscore PUBLIC PkgConfig::PETSC PkgConfig::HDF5 PkgConfig::YAML
  ${METIS_LIBRARY} MPI::MPI_C m)

add_executable(mpsfloat src/main.c)
target_link_libraries(mpsfloat PRIVATE mpscore)

# Cost floor of one PPE solve on a perfect lattice (scripts/bench).
add_executable(mps_ppe_floor src/bench/ppe_floor.c)
target_link_libraries(mps_ppe_floor PRIVATE mpscore)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
