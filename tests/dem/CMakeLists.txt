# Analytic and invariant tests of the DEM engine, each in 2D and 3D.
add_executable(demTests
  TestContactLaw.C
  TestCollision.C
  TestEnergy.C
  TestFriction.C
  TestNeighbourList.C
  TestParallelBond.C
  TestBed.C
  TestWind.C
  TestGusts.C
  TestVtk.C
  TestImpact.C
  TestTimeStep.C
  TestSleeping.C
  TestModels.C
  TestParticles.C
  TestBombardment.C
  TestSplash.C
  TestLedger.C
  TestFlatKernel.C
  TestSpatialOrder.C
)
target_link_libraries(demTests PRIVATE dem GTest::gtest_main)
target_compile_options(demTests PRIVATE ${ENTRAIN_CXX_WARNINGS})
gtest_discover_tests(demTests PROPERTIES LABELS dem)
