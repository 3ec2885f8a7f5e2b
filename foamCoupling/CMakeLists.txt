# foamCoupling: the only part of the project that includes OpenFOAM (DESIGN §2). Everything here
# links the IMPORTED OpenFOAM::* targets of cmake/FindOpenFOAM.cmake; OpenFOAM's headers come in
# as SYSTEM, so ENTRAIN_CXX_WARNINGS (-Wall -Wextra -Werror) applies to our code only.
# Executables go to build/bin (CMAKE_RUNTIME_OUTPUT_DIRECTORY of the top level).

# --- tools ------------------------------------------------------------------------------------
# foamReadDict: prints typed dictionary values; proves headers, libraries and run-time
# environment (WM_PROJECT_DIR) of the tool chain, and is tested by tests/foam.
add_executable(foamReadDict tools/foamReadDict.C)
target_link_libraries(foamReadDict PRIVATE OpenFOAM::OpenFOAM)
target_compile_options(foamReadDict PRIVATE ${ENTRAIN_CXX_WARNINGS})

# --- coupling library (to come) ---------------------------------------------------------------
# demProperties -> dem::Config, fluid<->particle exchange (interpolation of U at the grains,
# the semi-implicit drag source), linking libdem and OpenFOAM::finiteVolume / OpenFOAM::fvOptions.
# add_library(foamCoupling ...)

# --- entrainFoam (to come) --------------------------------------------------------------------
# Our own incompressible PIMPLE solver (DESIGN §5): OpenFOAM::finiteVolume, OpenFOAM::turbulence,
# OpenFOAM::fvOptions, OpenFOAM::sampling and the foamCoupling library above.
# add_executable(entrainFoam solver/entrainFoam.C)
# target_link_libraries(entrainFoam PRIVATE foamCoupling OpenFOAM::turbulence ...)
# target_compile_options(entrainFoam PRIVATE ${ENTRAIN_CXX_WARNINGS})
