# OpenVDB for the volumetric repair of open part meshes (UNBOLT_OPENVDB=AUTO|ON|OFF), used by
# the LDraw importer. Sets UNBOLT_HAVE_OPENVDB and defines unbolt_openvdb, an interface target
# with OpenVDB's headers (as system headers, so -Werror does not apply to them) and libraries.
include_guard(GLOBAL)

set(UNBOLT_HAVE_OPENVDB OFF)
if(NOT UNBOLT_OPENVDB STREQUAL "OFF")
  # Debian's FindOpenVDB.cmake pulls in every optional dependency's finder; the headers, the
  # library and TBB (which its headers include) are all the repair needs.
  find_path(UNBOLT_OPENVDB_INCLUDE_DIR openvdb/openvdb.h)
  find_library(UNBOLT_OPENVDB_LIBRARY openvdb)
  find_package(TBB CONFIG QUIET)
  if(UNBOLT_OPENVDB_INCLUDE_DIR AND UNBOLT_OPENVDB_LIBRARY AND TARGET TBB::tbb)
    set(UNBOLT_HAVE_OPENVDB ON)
  elseif(UNBOLT_OPENVDB STREQUAL "ON")
    message(FATAL_ERROR "UNBOLT_OPENVDB=ON, but OpenVDB (headers, library and TBB) was not found "
                        "(Debian: libopenvdb-dev libtbb-dev)")
  endif()
endif()

if(UNBOLT_HAVE_OPENVDB)
  message(STATUS "OpenVDB ${UNBOLT_OPENVDB_LIBRARY}: volumetric repair of open LDraw parts on")
  add_library(unbolt_openvdb INTERFACE)
  target_include_directories(unbolt_openvdb SYSTEM INTERFACE ${UNBOLT_OPENVDB_INCLUDE_DIR})
  target_link_libraries(unbolt_openvdb INTERFACE ${UNBOLT_OPENVDB_LIBRARY} TBB::tbb Threads::Threads)
  add_library(unbolt::openvdb ALIAS unbolt_openvdb)
else()
  message(STATUS "OpenVDB not used (UNBOLT_OPENVDB=${UNBOLT_OPENVDB}): open LDraw parts stay open "
                 "(their blocking is less reliable)")
endif()
