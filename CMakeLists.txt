# Top-level build of the crust–sand entrainment solver.
#   libdem        the DEM engine (C++17, Eigen, optional MPI); never includes OpenFOAM
#   foamCoupling  entrainFoam and everything else that includes OpenFOAM
# Products go to build/bin and build/lib (DESIGN §9).
cmake_minimum_required(VERSION 3.20)
project(entrainFoam VERSION 0.1 LANGUAGES CXX)

option(ENTRAIN_WITH_OPENFOAM "Build foamCoupling (entrainFoam) against OpenFOAM v1912" ON)
option(ENTRAIN_WITH_MPI "Build libdem with MPI domain decomposition" ON)
option(ENTRAIN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ENTRAIN_WARNINGS_AS_ERRORS "Treat warnings in our own code as errors" ON)
option(ENTRAIN_NATIVE_ARCH "Compile for the instruction set of the building machine (-march=native)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)

# Flags for the code of this project only (OpenFOAM's headers are included as SYSTEM).
set(ENTRAIN_CXX_WARNINGS -Wall -Wextra)
if(ENTRAIN_WARNINGS_AS_ERRORS)
  list(APPEND ENTRAIN_CXX_WARNINGS -Werror)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
if(ENTRAIN_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

add_subdirectory(dem)
add_subdirectory(utilities)
if(ENTRAIN_WITH_OPENFOAM)
  find_package(OpenFOAM REQUIRED)
  add_subdirectory(foamCoupling)
endif()

if(ENTRAIN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
