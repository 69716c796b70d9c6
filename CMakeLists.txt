cmake_minimum_required(VERSION 3.18)
project(fsilab LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(Trilinos REQUIRED COMPONENTS Tpetra Belos Ifpack2 MueLu Amesos2 Teko Teuchos)
find_package(Eigen3 REQUIRED NO_MODULE)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "fsilab needs the MPI-parallel HDF5 (Debian: libhdf5-openmpi-dev)")
endif()
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(GTest REQUIRED)
find_package(SUNDIALS REQUIRED)
find_package(nanoflann REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
find_path(MUMPS_INCLUDE_DIR dmumps_c.h REQUIRED)
find_library(DMUMPS_LIBRARY dmumps REQUIRED)
find_library(MUMPS_COMMON_LIBRARY mumps_common REQUIRED)
find_path(MUPARSER_INCLUDE_DIR muParser.h REQUIRED)
find_library(MUPARSER_LIBRARY muparser REQUIRED)

# Trilinos as one imported interface target, so that modules link it like any other.
add_library(fsilab_trilinos INTERFACE)
target_include_directories(fsilab_trilinos SYSTEM INTERFACE
  ${Trilinos_INCLUDE_DIRS} ${Trilinos_TPL_INCLUDE_DIRS})
target_link_libraries(fsilab_trilinos INTERFACE
  ${Trilinos_LIBRARIES} ${Trilinos_TPL_LIBRARIES} MPI::MPI_CXX)

set(FSILAB_WARNINGS -Wall -Wextra)

# fsilab_module(NAME DIR DEPS...) builds every .cpp under DIR into library NAME.
# A module without sources yet is an interface library, so that its dependants link it already.
function(fsilab_module name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(sources)
    add_library(${name} ${sources})
    target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(${name} PRIVATE ${FSILAB_WARNINGS})
    target_link_libraries(${name} PUBLIC ${ARGN})
  else()
    add_library(${name} INTERFACE)
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()

fsilab_module(fsilab_core core
  fsilab_trilinos Eigen3::Eigen MPI::MPI_CXX fmt::fmt nlohmann_json::nlohmann_json
  yaml-cpp ${HDF5_C_LIBRARIES} ${GMSH_LIBRARY} ${METIS_LIBRARY} ${UMFPACK_LIBRARY}
  ${DMUMPS_LIBRARY} ${MUMPS_COMMON_LIBRARY} ${MUPARSER_LIBRARY})
target_include_directories(fsilab_core SYSTEM PUBLIC
  ${HDF5_C_INCLUDE_DIRS} ${GMSH_INCLUDE_DIR} ${METIS_INCLUDE_DIR} ${UMFPACK_INCLUDE_DIR} ${MUMPS_INCLUDE_DIR}
  ${MUPARSER_INCLUDE_DIR})
fsilab_module(fsilab_verification verification fsilab_core)
fsilab_module(fsilab_fluid fluid fsilab_core)
fsilab_module(fsilab_solid solid fsilab_core SUNDIALS::arkode SUNDIALS::cvode SUNDIALS::nvecserial)
fsilab_module(fsilab_fixed_point fixed_point fsilab_core SUNDIALS::kinsol SUNDIALS::nvecserial)
fsilab_module(fsilab_coupling coupling fsilab_fixed_point fsilab_fluid fsilab_solid fsilab_core)
fsilab_module(fsilab_unified unified fsilab_fixed_point fsilab_fluid fsilab_solid fsilab_core nanoflann::nanoflann)
set(FSILAB_MODULES fsilab_coupling fsilab_unified fsilab_fixed_point fsilab_fluid fsilab_solid fsilab_verification fsilab_core)

file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(fsilab ${app_sources})
target_compile_options(fsilab PRIVATE ${FSILAB_WARNINGS})
target_link_libraries(fsilab PRIVATE ${FSILAB_MODULES} CLI11::CLI11)
target_compile_definitions(fsilab PRIVATE
  FSILAB_CASES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/cases")

enable_testing()
add_subdirectory(tests)
add_subdirectory(benchmarks)
