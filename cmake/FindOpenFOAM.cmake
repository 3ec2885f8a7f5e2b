# Finds OpenFOAM v1912 as Debian packages it (DESIGN §3): the libraries from the `openfoam`
# package in /usr/lib, and the headers from a tree that utilities/installDependencies builds
# from Debian's source package (wmakeLnInclude), cached outside the build folder.
#
# Input (cache variables):
#   OPENFOAM_HEADERS      header tree (the unpacked source with lnInclude folders); default
#                         $ENV{ENTRAIN_FOAM_HEADERS}, else ~/.cache/entrainFoam/openfoam-v1912
#   OPENFOAM_LIBRARY_DIR  where libOpenFOAM.so and friends are; default /usr/lib
#   OPENFOAM_PROJECT_DIR  the run-time WM_PROJECT_DIR (holds etc/controlDict);
#                         default /usr/share/openfoam
#
# Output:
#   OpenFOAM_FOUND, OpenFOAM_VERSION (the API, e.g. 1912)
#   IMPORTED targets (each brings its include folders as SYSTEM, so OpenFOAM's own warnings
#   do not trip our -Werror, and the libraries it needs):
#     OpenFOAM::OpenFOAM      core library + Pstream, compile definitions and link options
#     OpenFOAM::fileFormats OpenFOAM::surfMesh OpenFOAM::meshTools OpenFOAM::finiteVolume
#     OpenFOAM::dynamicMesh OpenFOAM::lagrangian OpenFOAM::sampling OpenFOAM::fvOptions
#     OpenFOAM::conversion
#     OpenFOAM::turbulence    turbulenceModels + incompressibleTurbulenceModels
#                             + incompressibleTransportModels

include(FindPackageHandleStandardArgs)

# --- where things are -------------------------------------------------------------------------
if(DEFINED ENV{ENTRAIN_FOAM_HEADERS} AND NOT "$ENV{ENTRAIN_FOAM_HEADERS}" STREQUAL "")
  set(_openfoamDefaultHeaders "$ENV{ENTRAIN_FOAM_HEADERS}")
else()
  set(_openfoamDefaultHeaders "$ENV{HOME}/.cache/entrainFoam/openfoam-v1912")
endif()
set(OPENFOAM_HEADERS "${_openfoamDefaultHeaders}" CACHE PATH
    "OpenFOAM v1912 header tree with lnInclude folders (made by utilities/installDependencies)")
set(OPENFOAM_LIBRARY_DIR "/usr/lib" CACHE PATH "Folder of Debian's OpenFOAM libraries")
set(OPENFOAM_PROJECT_DIR "/usr/share/openfoam" CACHE PATH
    "OpenFOAM installation folder to export as WM_PROJECT_DIR at run time")

set(_openfoamSrc "${OPENFOAM_HEADERS}/src")

# Include folders of each library, relative to src/. These are the lnInclude folders that
# utilities/installDependencies prepares, plus the two plain folders the transport-model
# headers are included through ("incompressible/..." and "singlePhaseTransportModel.H").
set(_openfoamIncludes_OpenFOAM OpenFOAM/lnInclude OSspecific/POSIX/lnInclude)
set(_openfoamIncludes_fileFormats fileFormats/lnInclude)
set(_openfoamIncludes_surfMesh surfMesh/lnInclude)
set(_openfoamIncludes_meshTools meshTools/lnInclude)
set(_openfoamIncludes_finiteVolume finiteVolume/lnInclude)
set(_openfoamIncludes_dynamicMesh dynamicMesh/lnInclude)
set(_openfoamIncludes_lagrangian lagrangian/basic/lnInclude)
set(_openfoamIncludes_sampling sampling/lnInclude)
set(_openfoamIncludes_fvOptions fvOptions/lnInclude)
set(_openfoamIncludes_conversion conversion/lnInclude)
set(_openfoamIncludes_turbulence
    TurbulenceModels/turbulenceModels/lnInclude
    TurbulenceModels/incompressible/lnInclude
    transportModels
    transportModels/incompressible/lnInclude
    transportModels/incompressible/singlePhaseTransportModel
    transportModels/twoPhaseMixture/lnInclude)
# The turbulence models of a continuous phase with a volume fraction (k-epsilon weighted by the
# fluid fraction), as Debian builds them for its DPMFoam (libDPMTurbulenceModels): the porous bed.
set(_openfoamIncludes_phaseTurbulence TurbulenceModels/phaseIncompressible/lnInclude)

set(_openfoamComponents
    OpenFOAM fileFormats surfMesh meshTools finiteVolume dynamicMesh lagrangian sampling
    fvOptions conversion turbulence phaseTurbulence)

# --- the header tree ----------------------------------------------------------------------------
# A missing folder, or an lnInclude whose links do not resolve (EXISTS follows symlinks), means
# the tree is absent or incomplete. Both are fixed the same way, so say how.
set(_openfoamMissingHeaders "")
foreach(_component IN LISTS _openfoamComponents)
  foreach(_dir IN LISTS _openfoamIncludes_${_component})
    if(NOT IS_DIRECTORY "${_openfoamSrc}/${_dir}")
      list(APPEND _openfoamMissingHeaders "${_dir}")
    endif()
  endforeach()
endforeach()
foreach(_probe OpenFOAM/lnInclude/argList.H finiteVolume/lnInclude/fvCFD.H
               TurbulenceModels/incompressible/lnInclude/turbulentTransportModel.H)
  if(NOT EXISTS "${_openfoamSrc}/${_probe}")
    list(APPEND _openfoamMissingHeaders "${_probe}")
  endif()
endforeach()
list(REMOVE_DUPLICATES _openfoamMissingHeaders)
if(NOT EXISTS "${OPENFOAM_HEADERS}/META-INFO/api-info")
  list(APPEND _openfoamMissingHeaders "../META-INFO/api-info")
endif()

cmake_path(SET _openfoamInstaller NORMALIZE
           "${CMAKE_CURRENT_LIST_DIR}/../utilities/installDependencies")
if(_openfoamMissingHeaders)
  if(NOT IS_DIRECTORY "${_openfoamSrc}")
    set(_openfoamState "does not exist")
  else()
    list(JOIN _openfoamMissingHeaders " " _openfoamState)
    set(_openfoamState "is incomplete (missing under src/: ${_openfoamState})")
  endif()
  string(CONCAT _openfoamReason
    "The OpenFOAM v1912 header tree OPENFOAM_HEADERS=${OPENFOAM_HEADERS} ${_openfoamState}. "
    "Debian's openfoam package ships no headers; create the tree with "
    "utilities/installDependencies (${_openfoamInstaller}), or point -DOPENFOAM_HEADERS=<dir> "
    "or the environment variable ENTRAIN_FOAM_HEADERS at a prepared tree, then re-run cmake "
    "(with -UOPENFOAM_HEADERS if the old value is cached).")
  if(OpenFOAM_FIND_REQUIRED)
    message(FATAL_ERROR "${_openfoamReason}")
  elseif(NOT OpenFOAM_FIND_QUIETLY)
    message(STATUS "${_openfoamReason}")
  endif()
endif()

# The API of the header tree, compiled in as -DOPENFOAM=<api>. Debian's libraries are v1912;
# headers of another release would compile but not match the libraries' ABI.
set(OpenFOAM_VERSION "")
if(EXISTS "${OPENFOAM_HEADERS}/META-INFO/api-info")
  file(STRINGS "${OPENFOAM_HEADERS}/META-INFO/api-info" _apiLine REGEX "^api=")
  string(REGEX REPLACE "^api=([0-9]+).*" "\\1" OpenFOAM_VERSION "${_apiLine}")
  if(NOT OpenFOAM_FIND_VERSION AND NOT OpenFOAM_VERSION STREQUAL "1912")
    message(WARNING "OPENFOAM_HEADERS is OpenFOAM API ${OpenFOAM_VERSION}, but this project is "
                    "built against Debian's OpenFOAM v1912 libraries")
  endif()
endif()

# --- the libraries ------------------------------------------------------------------------------
# Debian's file names; NO_DEFAULT_PATH so that /usr/lib/dummy/libPstream.so (the serial stub)
# or another OpenFOAM on the system is never picked instead. /usr/lib/libPstream.so is the
# Open MPI one, so `mpirun -np N app -parallel` works.
set(_openfoamLibraries_OpenFOAM OpenFOAM Pstream)
set(_openfoamLibraries_fileFormats fileFormats)
set(_openfoamLibraries_surfMesh surfMesh)
set(_openfoamLibraries_meshTools meshTools)
set(_openfoamLibraries_finiteVolume finiteVolume)
set(_openfoamLibraries_dynamicMesh dynamicMesh)
set(_openfoamLibraries_lagrangian lagrangian)
set(_openfoamLibraries_sampling sampling)
set(_openfoamLibraries_fvOptions fvOptions)
set(_openfoamLibraries_conversion conversion)
set(_openfoamLibraries_turbulence
    turbulenceModels incompressibleTurbulenceModels incompressibleTransportModels)

set(_openfoamLibraries_phaseTurbulence DPMTurbulenceModels)

set(_openfoamLibraryVars "")
foreach(_component IN LISTS _openfoamComponents)
  foreach(_lib IN LISTS _openfoamLibraries_${_component})
    find_library(OpenFOAM_${_lib}_LIBRARY NAMES ${_lib}
                 PATHS "${OPENFOAM_LIBRARY_DIR}" NO_DEFAULT_PATH)
    mark_as_advanced(OpenFOAM_${_lib}_LIBRARY)
    list(APPEND _openfoamLibraryVars OpenFOAM_${_lib}_LIBRARY)
  endforeach()
endforeach()

if(NOT EXISTS "${OPENFOAM_PROJECT_DIR}/etc/controlDict")
  set(OPENFOAM_PROJECT_DIR_OK OPENFOAM_PROJECT_DIR-NOTFOUND)
else()
  set(OPENFOAM_PROJECT_DIR_OK "${OPENFOAM_PROJECT_DIR}")
endif()
if(_openfoamMissingHeaders)
  set(OPENFOAM_HEADERS_OK OPENFOAM_HEADERS-NOTFOUND)
else()
  set(OPENFOAM_HEADERS_OK "${OPENFOAM_HEADERS}")
endif()

find_package_handle_standard_args(OpenFOAM
  REQUIRED_VARS OPENFOAM_HEADERS_OK ${_openfoamLibraryVars} OPENFOAM_PROJECT_DIR_OK
  VERSION_VAR OpenFOAM_VERSION
  REASON_FAILURE_MESSAGE
    "install the `openfoam` package and prepare the headers with utilities/installDependencies")

if(NOT OpenFOAM_FOUND OR TARGET OpenFOAM::OpenFOAM)
  return()
endif()

# --- the targets --------------------------------------------------------------------------------
# _openfoam_add_library(<component> <dependency targets>...)
function(_openfoam_add_library component)
  set(_libs ${_openfoamLibraries_${component}})
  list(GET _libs 0 _main)
  list(REMOVE_AT _libs 0)

  set(_includes "")
  foreach(_dir IN LISTS _openfoamIncludes_${component})
    list(APPEND _includes "${_openfoamSrc}/${_dir}")
  endforeach()

  # Debian's libraries carry no SONAME: linked by full path, the path itself would become the
  # DT_NEEDED entry. IMPORTED_NO_SONAME makes CMake link them as -l<name>, as wmake does.
  set(_extra "")
  foreach(_lib IN LISTS _libs)
    add_library(OpenFOAM::lib${_lib} SHARED IMPORTED)
    set_target_properties(OpenFOAM::lib${_lib} PROPERTIES
      IMPORTED_LOCATION "${OpenFOAM_${_lib}_LIBRARY}"
      IMPORTED_NO_SONAME TRUE)
    list(APPEND _extra OpenFOAM::lib${_lib})
  endforeach()

  add_library(OpenFOAM::${component} SHARED IMPORTED)
  set_target_properties(OpenFOAM::${component} PROPERTIES
    IMPORTED_LOCATION "${OpenFOAM_${_main}_LIBRARY}"
    IMPORTED_NO_SONAME TRUE
    INTERFACE_INCLUDE_DIRECTORIES "${_includes}"
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_includes}"
    INTERFACE_LINK_LIBRARIES "${_extra};${ARGN}")
endfunction()

_openfoam_add_library(OpenFOAM)
# How Debian compiled the libraries (debian/rules: linux64Gcc, DP, Int32, Opt); a consumer must
# use the same label and scalar sizes or the ABI does not match. NoRepository: templates come
# from their headers (the *.C files in lnInclude) instead of a separate repository.
set_property(TARGET OpenFOAM::OpenFOAM APPEND PROPERTY
  INTERFACE_COMPILE_DEFINITIONS OPENFOAM=${OpenFOAM_VERSION} WM_DP WM_LABEL_SIZE=32 NoRepository)
set_property(TARGET OpenFOAM::OpenFOAM APPEND PROPERTY
  INTERFACE_COMPILE_OPTIONS -m64 -fPIC)
# --add-needed: an executable gets, e.g., libPstream through libOpenFOAM without naming it;
# --no-as-needed: the libraries that only register run-time selectable models (turbulence
# models, fvOptions, boundary conditions) by static constructors stay linked even though no
# symbol of theirs is referenced.
set_property(TARGET OpenFOAM::OpenFOAM APPEND PROPERTY
  INTERFACE_LINK_OPTIONS "LINKER:--add-needed" "LINKER:--no-as-needed")

_openfoam_add_library(fileFormats OpenFOAM::OpenFOAM)
_openfoam_add_library(surfMesh OpenFOAM::fileFormats)
_openfoam_add_library(meshTools OpenFOAM::surfMesh)
_openfoam_add_library(finiteVolume OpenFOAM::meshTools)
_openfoam_add_library(dynamicMesh OpenFOAM::finiteVolume)
_openfoam_add_library(lagrangian OpenFOAM::meshTools)
_openfoam_add_library(sampling OpenFOAM::dynamicMesh OpenFOAM::lagrangian)
_openfoam_add_library(turbulence OpenFOAM::finiteVolume)
_openfoam_add_library(phaseTurbulence OpenFOAM::turbulence)
_openfoam_add_library(fvOptions OpenFOAM::sampling)
_openfoam_add_library(conversion OpenFOAM::finiteVolume)
