# Open CASCADE for STEP, IGES and BREP import (UNBOLT_OCCT=AUTO|ON|OFF). Sets UNBOLT_HAVE_OCCT and
# defines unbolt_occt, an interface target with OCCT's headers (as system headers, so -Werror
# does not apply to them) and the toolkits the importer and its tests use.
include_guard(GLOBAL)

set(UNBOLT_HAVE_OCCT OFF)
if(NOT UNBOLT_OCCT STREQUAL "OFF")
  set(_unbolt_occt_required)
  if(UNBOLT_OCCT STREQUAL "ON")
    set(_unbolt_occt_required REQUIRED)
  endif()
  # Debian's config adds OCCT's compile definitions to the calling directory (all of Unbolt):
  # keep the directory's own and give OCCT's only to the code that includes OCCT.
  get_directory_property(_unbolt_definitions COMPILE_DEFINITIONS)
  # No version in the call: OCCT's config accepts only its exact version. 7.5 brought the
  # progress ranges and triangulation accessors the importer uses.
  find_package(OpenCASCADE CONFIG ${_unbolt_occt_required}
    COMPONENTS FoundationClasses ModelingData ModelingAlgorithms Visualization ApplicationFramework DataExchange)
  set_directory_properties(PROPERTIES COMPILE_DEFINITIONS "${_unbolt_definitions}")
  if(OpenCASCADE_FOUND AND OpenCASCADE_VERSION VERSION_GREATER_EQUAL 7.5 AND TARGET TKXDESTEP
     AND TARGET TKXDEIGES AND TARGET TKMesh)
    set(UNBOLT_HAVE_OCCT ON)
  elseif(UNBOLT_OCCT STREQUAL "ON")
    message(FATAL_ERROR "UNBOLT_OCCT=ON, but Open CASCADE ≥ 7.5 with its data exchange toolkits was not found "
                        "(Debian: libocct-data-exchange-dev libocct-modeling-algorithms-dev)")
  endif()
endif()

if(UNBOLT_HAVE_OCCT)
  message(STATUS "Open CASCADE ${OpenCASCADE_VERSION}: STEP, IGES and BREP import on")
  add_library(unbolt_occt INTERFACE)
  target_include_directories(unbolt_occt SYSTEM INTERFACE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(unbolt_occt INTERFACE
    TKXDESTEP TKXDEIGES TKSTEP TKIGES TKXSBase TKXCAF TKLCAF TKCAF TKCDF TKMesh TKBRep TKTopAlgo TKPrim
    TKGeomBase TKG3d TKG2d TKMath TKernel TKService Threads::Threads)
  add_library(unbolt::occt ALIAS unbolt_occt)
else()
  message(STATUS "Open CASCADE not used (UNBOLT_OCCT=${UNBOLT_OCCT}): STEP, IGES and BREP files are refused")
endif()
