# Tests of the OpenFOAM tool chain (label "foam"): foamReadDict built by CMake against Debian's
# OpenFOAM v1912 reads a dictionary, and reports a missing key or file with a FatalIOError.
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
