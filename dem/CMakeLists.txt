# libdem: the DEM engine. C++17 + Eigen; never includes OpenFOAM.
add_library(dem
  Error.C
  Particles.C
  models/Coefficients.C
  models/contact/LinearSpringDashpot.C
  NeighbourList.C
  models/bond/ParallelBond.C
  models/profile/DragPartition.C
  models/turbulence/GustField.C
  models/turbulence/SurfaceLayer.C
  models/turbulence/KEpsilonGusts.C
  Exposure.C
  Bed.C
  BedFile.C
  Entrainment.C
  SandSupply.C
  Impacts.C
  VtkWriter.C
  Simulation.C
  Sleeping.C
)
target_include_directories(dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dem PUBLIC Eigen3::Eigen)
target_compile_options(dem PRIVATE ${ENTRAIN_CXX_WARNINGS})
# sqrt without the errno branch: the engine never reads errno. No fused multiply-adds: every
# build, whatever its instruction set, rounds the same arithmetic the same way (the vectorised
# kernels give the bits of the scalar ones; docs/performance.md).
target_compile_options(dem PUBLIC -fno-math-errno -ffp-contract=off)
# The machine's vector instructions (AVX2, AVX-512) for the vectorised pair kernel. PUBLIC: every
# code that includes Eigen with the engine's types must be compiled with the same flags.
if(ENTRAIN_NATIVE_ARCH)
  target_compile_options(dem PUBLIC -march=native)
endif()
# Domain decomposition over MPI ranks (docs/parallel.md); the serial engine needs no MPI.
if(ENTRAIN_WITH_MPI)
  target_sources(dem PRIVATE Decomposition.C)
  target_link_libraries(dem PUBLIC MPI::MPI_CXX)
  target_compile_definitions(dem PUBLIC ENTRAIN_WITH_MPI)
endif()
set_target_properties(dem PROPERTIES POSITION_INDEPENDENT_CODE ON)
