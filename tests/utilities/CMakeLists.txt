# Tests of the scripts in utilities/ (they need OpenFOAM's foamDictionary).
add_test(NAME utilities.thresholdSearch.synthetic
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testThresholdSearch ${CMAKE_SOURCE_DIR})
set_tests_properties(utilities.thresholdSearch.synthetic PROPERTIES LABELS utilities
                     ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR}")
add_test(NAME utilities.runStudy.synthetic
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testRunStudy ${CMAKE_SOURCE_DIR})
set_tests_properties(utilities.runStudy.synthetic PROPERTIES LABELS utilities TIMEOUT 300
                     ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR}")
add_test(NAME utilities.tradeStudy.synthetic
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testTradeStudy ${CMAKE_SOURCE_DIR})
set_tests_properties(utilities.tradeStudy.synthetic PROPERTIES LABELS utilities TIMEOUT 600
                     ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR}")
add_test(NAME utilities.coupledTakeoff.synthetic
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testCoupledTakeoff ${CMAKE_SOURCE_DIR})
set_tests_properties(utilities.coupledTakeoff.synthetic PROPERTIES LABELS utilities TIMEOUT 300
                     ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR}")
add_test(NAME utilities.entrainmentProbability.synthetic
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testEntrainmentProbability ${CMAKE_SOURCE_DIR})
set_tests_properties(utilities.entrainmentProbability.synthetic PROPERTIES LABELS utilities
                     TIMEOUT 600 ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR}")
# The unit tests of the Python package utilities/entrain (pytest; the dictionary tests need
# foamDictionary). Debian's python3 is named: it is the one with numpy, matplotlib and pytest.
add_test(NAME utilities.python.unit
         COMMAND /usr/bin/python3 -m pytest -q ${CMAKE_CURRENT_SOURCE_DIR}/python
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(utilities.python.unit PROPERTIES LABELS utilities TIMEOUT 300
                     ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR}")
add_test(NAME utilities.gustTakeoff.synthetic
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testGustTakeoff ${CMAKE_SOURCE_DIR})
set_tests_properties(utilities.gustTakeoff.synthetic PROPERTIES LABELS utilities TIMEOUT 300
                     ENVIRONMENT "WM_PROJECT_DIR=${OPENFOAM_PROJECT_DIR}")
