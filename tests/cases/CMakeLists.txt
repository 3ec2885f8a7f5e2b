# Case smoke tests: each case in a shortened form (label "case").
add_test(NAME case.sandBed.smoke
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testSandBedSmoke ${CMAKE_SOURCE_DIR})
set_tests_properties(case.sandBed.smoke PROPERTIES LABELS case TIMEOUT 600)
add_test(NAME case.sandBed3D.smoke
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testSandBed3D ${CMAKE_SOURCE_DIR})
set_tests_properties(case.sandBed3D.smoke PROPERTIES LABELS case TIMEOUT 600)
add_test(NAME case.diameterSweep.table
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testDiameterSweepTable ${CMAKE_SOURCE_DIR})
set_tests_properties(case.diameterSweep.table PROPERTIES LABELS case)
add_test(NAME case.sandBed.restart COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testRestart ${CMAKE_SOURCE_DIR})
set_tests_properties(case.sandBed.restart PROPERTIES LABELS case TIMEOUT 600)
add_test(NAME case.sandBed.restartDragPartition
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testRestart ${CMAKE_SOURCE_DIR} dragPartition)
set_tests_properties(case.sandBed.restartDragPartition PROPERTIES LABELS case TIMEOUT 600)
add_test(NAME case.sandBed.restartSorted
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testRestart ${CMAKE_SOURCE_DIR} sorted)
set_tests_properties(case.sandBed.restartSorted PROPERTIES LABELS case TIMEOUT 600)
add_test(NAME case.gusts.restart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testRestart ${CMAKE_SOURCE_DIR} gusts)
set_tests_properties(case.gusts.restart PROPERTIES LABELS case TIMEOUT 600)
add_test(NAME case.sandBed.extremes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testExtremes ${CMAKE_SOURCE_DIR})
set_tests_properties(case.sandBed.extremes PROPERTIES LABELS case TIMEOUT 600)
add_test(NAME case.channelFlow.logLaw
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testChannelFlow ${CMAKE_SOURCE_DIR})
set_tests_properties(case.channelFlow.logLaw PROPERTIES LABELS case TIMEOUT 300)
add_test(NAME case.channelFlow.matchesPimpleFoam
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testFluidMatchesPimpleFoam ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE:entrainFoam>)
set_tests_properties(case.channelFlow.matchesPimpleFoam PROPERTIES LABELS case TIMEOUT 300)
foreach(_mode oneWay twoWay)
  add_test(NAME case.coupled.${_mode}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testCoupledRun ${CMAKE_SOURCE_DIR} ${_mode})
  set_tests_properties(case.coupled.${_mode} PROPERTIES LABELS case TIMEOUT 600)
endforeach()
add_test(NAME case.coupled.twoWay3D
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testCoupledRun ${CMAKE_SOURCE_DIR} twoWay 3)
set_tests_properties(case.coupled.twoWay3D PROPERTIES LABELS case TIMEOUT 600)
add_test(NAME case.coupled.refusesUnstableStep
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testCoupledRun ${CMAKE_SOURCE_DIR} twoWay 3 refuse)
set_tests_properties(case.coupled.refusesUnstableStep PROPERTIES LABELS case TIMEOUT 600)
add_test(NAME case.coupled.refusesCourantNumber
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testCoupledRun ${CMAKE_SOURCE_DIR} oneWay 2 courant)
set_tests_properties(case.coupled.refusesCourantNumber PROPERTIES LABELS case TIMEOUT 300)
add_test(NAME case.coupled.twoWayGusts
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testCoupledRun ${CMAKE_SOURCE_DIR} twoWay 2 gusts)
set_tests_properties(case.coupled.twoWayGusts PROPERTIES LABELS case TIMEOUT 300)
add_test(NAME case.channelFlow.entrainFoamLogLaw
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testEntrainFoamChannel ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE:entrainFoam>)
set_tests_properties(case.channelFlow.entrainFoamLogLaw PROPERTIES LABELS case TIMEOUT 300)
foreach(_mode oneWay twoWay porous porousGusts)
  add_test(NAME case.coupled.restart.${_mode}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testCoupledRestart ${CMAKE_SOURCE_DIR} ${_mode})
  set_tests_properties(case.coupled.restart.${_mode} PROPERTIES LABELS case TIMEOUT 600)
endforeach()
add_test(NAME case.studies.dictionaries
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testStudyCases ${CMAKE_SOURCE_DIR})
set_tests_properties(case.studies.dictionaries PROPERTIES LABELS case)
add_test(NAME case.crust.variants COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testCrustVariants ${CMAKE_SOURCE_DIR})
set_tests_properties(case.crust.variants PROPERTIES LABELS case TIMEOUT 120
                     ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR}")
add_test(NAME case.crust.bondBreaks COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testBondBreaks ${CMAKE_SOURCE_DIR})
set_tests_properties(case.crust.bondBreaks PROPERTIES LABELS case TIMEOUT 600
                     ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR}")
add_test(NAME case.crustStrength.smoke
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testCrustStrengthSmoke ${CMAKE_SOURCE_DIR})
set_tests_properties(case.crustStrength.smoke PROPERTIES LABELS case TIMEOUT 600)
# The porous bed (coupling/bed porous): the stress partition, the kernel's exact totals, the log
# profile above the bed and its fitted z0; and its bad inputs.
add_test(NAME case.porousBed.partition COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testPorousBed ${CMAKE_SOURCE_DIR})
set_tests_properties(case.porousBed.partition PROPERTIES LABELS case TIMEOUT 600)
add_test(NAME case.porousBed.errors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testPorousBed ${CMAKE_SOURCE_DIR} errors)
set_tests_properties(case.porousBed.errors PROPERTIES LABELS case TIMEOUT 300)
# Laminar flow through a held packed bed with the porous bed's whole solver: Ergun within 10 %.
add_test(NAME case.porousBed.ergun2D COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testPorousErgun ${CMAKE_SOURCE_DIR})
set_tests_properties(case.porousBed.ergun2D PROPERTIES LABELS case TIMEOUT 300)
add_test(NAME case.porousBed.ergun3D COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testPorousErgun ${CMAKE_SOURCE_DIR} 3)
set_tests_properties(case.porousBed.ergun3D PROPERTIES LABELS case TIMEOUT 300)
# A crust under saltation bombardment (docs/bombardment.md): the supply, the impacts, the losses.
add_test(NAME case.bombardment COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testBombardment ${CMAKE_SOURCE_DIR})
set_tests_properties(case.bombardment PROPERTIES LABELS case TIMEOUT 300
                     ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR}")
add_test(NAME case.bombardment.porous
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testBombardment ${CMAKE_SOURCE_DIR} porous)
set_tests_properties(case.bombardment.porous PROPERTIES LABELS case TIMEOUT 600
                     ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR}")
