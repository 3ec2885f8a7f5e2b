# The test suite: GoogleTest unit and validation tests of libdem (label "dem"), OpenFOAM tool-chain
# and coupling tests (label "foam"), case smoke tests (label "case"), the ParaView test of the VTK
# output (label "paraview").
add_subdirectory(dem)
if(ENTRAIN_WITH_OPENFOAM)
  add_subdirectory(foam)
  add_subdirectory(utilities)
  add_subdirectory(cases)
  add_subdirectory(paraview)
endif()
