# Tests of the scripts in utilities/ (they need OpenFOAM's foamDictionary).
add_test(NAME utilities.thresholdSearch.synthetic
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testThresholdSearch ${CMAKE_SOURCE_DIR})
set_tests_properties(utilities.thresholdSearch.synthetic PROPERTIES LABELS utilities
                     ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR}")
