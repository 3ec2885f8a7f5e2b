# libdem: the DEM engine. C++17 + Eigen; never includes OpenFOAM.
add_library(dem
  Error.C
  Particles.C
  ContactLaw.C
  NeighbourList.C
  ParallelBond.C
  Exposure.C
  Bed.C
  BedFile.C
  Entrainment.C
  VtkWriter.C
  Simulation.C
)
target_include_directories(dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dem PUBLIC Eigen3::Eigen)
target_compile_options(dem PRIVATE ${ENTRAIN_CXX_WARNINGS})
# sqrt without the errno branch: the engine never reads errno.
target_compile_options(dem PUBLIC -fno-math-errno)
set_target_properties(dem PROPERTIES POSITION_INDEPENDENT_CODE ON)
