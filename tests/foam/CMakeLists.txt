# Tests of the OpenFOAM side (label "foam"): foamReadDict built by CMake against Debian's
# OpenFOAM v1912 reads a dictionary, and reports a missing key or file with a FatalIOError;
# createBed makes, re-uses and refuses beds and rejects bad demProperties (below).
# Added by tests/CMakeLists.txt only when ENTRAIN_WITH_OPENFOAM is ON.

set(_readDictTests values missingKey missingFile)
foreach(_check IN LISTS _readDictTests)
  add_test(NAME foam.foamReadDict.${_check}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testFoamReadDict
                   $<TARGET_FILE:foamReadDict>
                   ${CMAKE_CURRENT_SOURCE_DIR}/readDictTestDict ${_check})
  set_tests_properties(foam.foamReadDict.${_check} PROPERTIES
    LABELS foam
    ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR}"
    TIMEOUT 60)
endforeach()

# createBed on tiny cases made from cases/sandBed (tests/foam/testCreateBed): a bed is created,
# summarised and re-used; a bed.dat made with other settings is refused; every kind of bad input of
# demProperties stops with exit status 1 and a message naming the file and the key.
set(_createBedTests
    createAndReuse create3D otherSettings
    missingKey missingSubDictionary misspeltKey misspeltSubDictionary misspeltModel misspeltMode
    misspeltDragModel wrongType wrongTypeInteger wrongTypeSubDictionary negativeStiffness
    zeroTangentialStiffness dampingRatioOne negativeFriction notANumber infinity overflow
    zeroDiameter negativeDensity strengthRange badDimension)
foreach(_check IN LISTS _createBedTests)
  add_test(NAME foam.createBed.${_check}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testCreateBed $<TARGET_FILE:createBed>
                   ${PROJECT_SOURCE_DIR}/cases/sandBed ${_check})
  set_tests_properties(foam.createBed.${_check} PROPERTIES
    LABELS foam
    ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR}"
    TIMEOUT 300)
endforeach()

# Bad input to entrainFoam and createBed, one test per row of docs/errors.md
# (tests/foam/testEntrainFoamErrors): each breaks one thing in a copy of a tiny case whose bed the
# fixture makeBed creates once, and asserts exit status 1, FOAM FATAL, the file, the key, what is
# allowed, and that the case's earlier results (a sentinel summary.json, bed.dat) are unchanged.
set(_errorsBedCase ${CMAKE_CURRENT_BINARY_DIR}/entrainFoamErrorsBed)
set(_errorsCommand ${CMAKE_CURRENT_SOURCE_DIR}/testEntrainFoamErrors $<TARGET_FILE:createBed>
                   $<TARGET_FILE:entrainFoam> ${PROJECT_SOURCE_DIR}/cases/sandBed ${_errorsBedCase})
add_test(NAME foam.errors.makeBed COMMAND ${_errorsCommand} createBed makeBed)
set_tests_properties(foam.errors.makeBed PROPERTIES
  LABELS foam
  ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR}"
  FIXTURES_SETUP entrainFoamErrorsBed
  TIMEOUT 300)
set(_errorsDictionary
    missingKey misspeltKey misspeltModel bogusModels flatLayout wrongType negativeStiffness zeroStiffness
    negativeDensity zeroDiameter dampingRatioOne negativeFriction timeStepAboveLimit
    sleepingNegativeSpeed sleepingNotASwitch sortIntervalNegative sortIntervalSleeping grainShareZero grainShareAboveOne grainShareMisspelt
    profileCoupled gustsWrongMode gustsSleeping gustsNegativeVariance gustsZeroLifetime
    settleTimeStepAboveLimit crustTooThick fixedBottomTooDeep crackTooNarrow plateTooLong
    bondStiffnessUnknown youngsModulusWithContact bombardmentNegativeFlux bombardmentMisspelt notANumber infinity emptyBed corruptedBed otherDiameter
    otherCutHeight)
set(_errorsEntrainFoamOnly missingBed endTimeZero endTimeNegative stopAfterNegative twoWay
    coupledNoMesh bombardmentBelowBed bombardmentFluxTooLarge)
foreach(_tool createBed entrainFoam)
  set(_checks ${_errorsDictionary})
  if(_tool STREQUAL entrainFoam)
    list(APPEND _checks ${_errorsEntrainFoamOnly})
  endif()
  foreach(_check IN LISTS _checks)
    add_test(NAME foam.errors.${_tool}.${_check} COMMAND ${_errorsCommand} ${_tool} ${_check})
    set_tests_properties(foam.errors.${_tool}.${_check} PROPERTIES
      LABELS foam
      ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR}"
      FIXTURES_REQUIRED entrainFoamErrorsBed
      TIMEOUT 120)
  endforeach()
endforeach()

# A grain falling in still air through the coupled modes' parts (tests/foam/fallingGrain): its
# speed reaches the Schiller–Naumann terminal velocity within 2 % (oneWay, 2D and 3D), and in
# twoWay its speed relative to the air does, with the momentum exchanged to 1e-10; porous: the
# same through the porous bed's flow, kernel and exchange (and with the diFelice law).
add_executable(terminalVelocity fallingGrain/terminalVelocity.C)
target_link_libraries(terminalVelocity PRIVATE foamCoupling)
target_compile_options(terminalVelocity PRIVATE ${ENTRAIN_CXX_WARNINGS})
set_target_properties(terminalVelocity PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
foreach(_dim 2 3)
  foreach(_mode oneWay twoWay porous)
    add_test(NAME foam.fallingGrain.${_dim}D.${_mode}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fallingGrain/testFallingGrain
                     $<TARGET_FILE:terminalVelocity> ${CMAKE_CURRENT_SOURCE_DIR}/fallingGrain
                     ${CMAKE_CURRENT_BINARY_DIR} ${_dim} ${_mode})
    set_tests_properties(foam.fallingGrain.${_dim}D.${_mode} PROPERTIES
      LABELS foam
      ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR};PATH=/usr/bin:/bin:$ENV{PATH}"
      TIMEOUT 300)
  endforeach()
endforeach()
# The lift in the coupled modes (tests/foam/fallingGrain/liftInShear.C): grains held in a linear
# shear flow read its shear (wall and porous bed) and feel Saffman–Mei's lift, which the flow takes
# back.
add_executable(liftInShear fallingGrain/liftInShear.C)
target_link_libraries(liftInShear PRIVATE foamCoupling)
target_compile_options(liftInShear PRIVATE ${ENTRAIN_CXX_WARNINGS})
set_target_properties(liftInShear PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
foreach(_dim 2 3)
  foreach(_mode twoWay porous)
    add_test(NAME foam.liftInShear.${_dim}D.${_mode}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fallingGrain/testFallingGrain
                     $<TARGET_FILE:liftInShear> ${CMAKE_CURRENT_SOURCE_DIR}/fallingGrain
                     ${CMAKE_CURRENT_BINARY_DIR}/lift ${_dim} ${_mode})
    set_tests_properties(foam.liftInShear.${_dim}D.${_mode} PROPERTIES
      LABELS foam
      ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR};PATH=/usr/bin:/bin:$ENV{PATH}"
      TIMEOUT 300)
  endforeach()
endforeach()
# The porous bed's parts with a voidage-corrected law: its own terminal velocity at fluid fraction 1.
add_test(NAME foam.fallingGrain.2D.porous.diFelice
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fallingGrain/testFallingGrain
                 $<TARGET_FILE:terminalVelocity> ${CMAKE_CURRENT_SOURCE_DIR}/fallingGrain
                 ${CMAKE_CURRENT_BINARY_DIR} 2 porous diFelice)
set_tests_properties(foam.fallingGrain.2D.porous.diFelice PROPERTIES
  LABELS foam
  ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR};PATH=/usr/bin:/bin:$ENV{PATH}"
  TIMEOUT 300)

# The porous bed's canopy k-epsilon (tests/foam/canopySources): the four source terms equal their
# formulas cell by cell to 1e-12 with Sanz's default coefficients and with given ones, and a few
# steps at K dt up to 10 keep k and epsilon positive and finite.
add_executable(canopySources canopySources/canopySources.C)
target_link_libraries(canopySources PRIVATE foamCoupling)
target_compile_options(canopySources PRIVATE ${ENTRAIN_CXX_WARNINGS})
set_target_properties(canopySources PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
foreach(_coefficients defaults given)
  add_test(NAME foam.canopySources.${_coefficients}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/canopySources/testCanopySources
                   $<TARGET_FILE:canopySources> ${CMAKE_CURRENT_SOURCE_DIR}/fallingGrain
                   ${CMAKE_CURRENT_BINARY_DIR} ${_coefficients})
  set_tests_properties(foam.canopySources.${_coefficients} PROPERTIES
    LABELS foam
    ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR};PATH=/usr/bin:/bin:$ENV{PATH}"
    TIMEOUT 120)
endforeach()

# Unit tests of the coupling layer's helpers that need no OpenFOAM (the JSON reader), built from
# their sources so that the test program starts without OpenFOAM's environment.
add_executable(foamCouplingTests TestJsonReader.C ${PROJECT_SOURCE_DIR}/foamCoupling/JsonReader.C)
target_include_directories(foamCouplingTests PRIVATE ${PROJECT_SOURCE_DIR}/foamCoupling)
target_link_libraries(foamCouplingTests PRIVATE dem GTest::gtest_main)
target_compile_options(foamCouplingTests PRIVATE ${ENTRAIN_CXX_WARNINGS})
gtest_discover_tests(foamCouplingTests PROPERTIES LABELS foam)

# Reading demProperties into the engine's settings (tests/foam/TestCaseDictionary.C), against
# Debian's OpenFOAM: the program needs WM_PROJECT_DIR from its start, so its tests are found in
# the source (gtest_add_tests) rather than by running it at build time.
add_executable(caseDictionaryTests TestCaseDictionary.C)
target_link_libraries(caseDictionaryTests PRIVATE foamCoupling GTest::gtest_main)
target_compile_options(caseDictionaryTests PRIVATE ${ENTRAIN_CXX_WARNINGS})
target_compile_definitions(caseDictionaryTests PRIVATE
  ENTRAIN_REFERENCE_CASE="${PROJECT_SOURCE_DIR}/cases/sandBed")
gtest_add_tests(TARGET caseDictionaryTests SOURCES TestCaseDictionary.C
                TEST_LIST _caseDictionaryTests)
set_tests_properties(${_caseDictionaryTests} PROPERTIES
  LABELS foam
  ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR}"
  TIMEOUT 60)
