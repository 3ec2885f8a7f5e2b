# ParaView test: pvpython reads an entrainFoam run's VTK series and renders it (label "paraview").
add_test(NAME paraview.crustBed COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testParaview ${CMAKE_SOURCE_DIR})
set_tests_properties(paraview.crustBed PROPERTIES LABELS paraview TIMEOUT 300)
