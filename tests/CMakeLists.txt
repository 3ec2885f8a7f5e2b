# The test suite: GoogleTest unit and validation tests of libdem (label "dem"), the DEM decomposed
# over MPI ranks (labels "dem" and "parallel"), OpenFOAM tool-chain and coupling tests (label
# "foam"), case smoke tests (label "case"), the ParaView test of the VTK output (label "paraview"),
# regression tests against reference outputs (label "regression"), and the check that the C++
# follows .clang-format (test and label "format").
add_test(NAME format COMMAND ${CMAKE_SOURCE_DIR}/utilities/formatCode --check)
set_tests_properties(format PROPERTIES LABELS format TIMEOUT 120)
add_subdirectory(dem)
if(ENTRAIN_WITH_MPI)
  add_subdirectory(parallel) # the DEM over MPI ranks (label "parallel")
endif()
if(ENTRAIN_WITH_OPENFOAM)
  add_subdirectory(foam)
  add_subdirectory(utilities)
  add_subdirectory(cases)
  add_subdirectory(paraview)
  add_subdirectory(regression) # outputs compared with tests/regression/*/reference
endif()
