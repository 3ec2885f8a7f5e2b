# Regression tests (label "regression"): four short runs of entrainFoam compared with reference
# outputs of the code before the refactor of issue 18 (README.md here). All four need entrainFoam,
# which is built only with OpenFOAM (tests/CMakeLists.txt adds this folder under that guard); the
# coupled two also need blockMesh. About 30 s each on a free core, longer on a shared machine.
foreach(_case sandPrescribed crustPrescribed sandOneWay sandTwoWay)
  add_test(NAME regression.${_case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testRegression ${CMAKE_SOURCE_DIR} ${_case})
  set_tests_properties(regression.${_case} PROPERTIES LABELS regression TIMEOUT 600)
endforeach()
