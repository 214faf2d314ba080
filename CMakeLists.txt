# Sintering contact model for LAMMPS's GRANULAR package.
#
# Builds LAMMPS (binary build/lmp and the static library the tests link against)
# from a staged copy of a LAMMPS source tree with this package's sources added to
# the staged GRANULAR package. The tree given in LAMMPS_SOURCE_DIR is only read.
cmake_minimum_required(VERSION 3.16)
project(lammps_sinter CXX)

set(LAMMPS_SOURCE_DIR "" CACHE PATH
  "LAMMPS source tree (top folder with src/ and cmake/); empty: fetch Debian 13's LAMMPS source")
set(LAMMPS_SOURCE_CACHE "$ENV{HOME}/.cache/lammps-sinter" CACHE PATH
  "Where the fetched LAMMPS source tarball is kept (outside the build folder)")

if(NOT LAMMPS_SOURCE_DIR)
  execute_process(
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake/get-lammps-source.sh ${LAMMPS_SOURCE_CACHE}
    OUTPUT_VARIABLE _lammps_tree OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE _lammps_fetch_result)
  if(NOT _lammps_fetch_result EQUAL 0)
    message(FATAL_ERROR "Could not obtain the LAMMPS source; pass -DLAMMPS_SOURCE_DIR=/path/to/lammps")
  endif()
  set(LAMMPS_SOURCE_DIR "${_lammps_tree}" CACHE PATH "LAMMPS source tree" FORCE)
endif()
get_filename_component(LAMMPS_SOURCE_DIR "${LAMMPS_SOURCE_DIR}" ABSOLUTE)
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/GRANULAR/gran_sub_mod_normal.cpp"
   OR NOT EXISTS "${LAMMPS_SOURCE_DIR}/cmake/CMakeLists.txt")
  message(FATAL_ERROR "${LAMMPS_SOURCE_DIR} is not a LAMMPS tree with the GranSubMod GRANULAR package")
endif()

# ---- stage a private copy of LAMMPS (copied once per source tree) ----------
set(LAMMPS_STAGE_DIR "${CMAKE_BINARY_DIR}/lammps-staged")
set(_stamp "${LAMMPS_STAGE_DIR}/.staged-from")
set(_stamped "")
if(EXISTS "${_stamp}")
  file(READ "${_stamp}" _stamped)
endif()
if(NOT _stamped STREQUAL "${LAMMPS_SOURCE_DIR}")
  message(STATUS "Staging LAMMPS from ${LAMMPS_SOURCE_DIR}")
  file(REMOVE_RECURSE "${LAMMPS_STAGE_DIR}")
  file(MAKE_DIRECTORY "${LAMMPS_STAGE_DIR}")
  foreach(_part cmake src lib python LICENSE README)
    if(EXISTS "${LAMMPS_SOURCE_DIR}/${_part}")
      file(COPY "${LAMMPS_SOURCE_DIR}/${_part}" DESTINATION "${LAMMPS_STAGE_DIR}")
    endif()
  endforeach()
  file(WRITE "${_stamp}" "${LAMMPS_SOURCE_DIR}")
endif()
option(SINTER_PATCH_LAMMPS
  "Apply the LAMMPS bug fixes of cmake/patches to the staged copy (OFF: LAMMPS as released)" ON)
if(NOT SINTER_PATCH_LAMMPS)
  message(WARNING "SINTER_PATCH_LAMMPS=OFF: the staged LAMMPS lacks the fixes of cmake/patches; "
    "this build is for showing that test_upstream fails without them "
    "(cmake --build <dir> --target test_upstream), not for the package's tests or runs")
endif()
include(cmake/patch-lammps.cmake)    # applies cmake/patches/*.patch; touches files only on a change

# This package's sources go into the staged GRANULAR package. configure_file
# only rewrites a file whose content changed, so an edit recompiles that file
# alone; a new file in src/ is picked up by the glob on the next build.
file(GLOB SINTER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/*.h)
set(_staged_names "")
foreach(_f ${SINTER_SOURCES})
  get_filename_component(_name ${_f} NAME)
  configure_file(${_f} ${LAMMPS_STAGE_DIR}/src/GRANULAR/${_name} COPYONLY)
  list(APPEND _staged_names ${_name})
endforeach()
# a file removed from src/ leaves the stage too (the manifest lists what was staged)
set(_manifest "${LAMMPS_STAGE_DIR}/.sinter-sources")
if(EXISTS "${_manifest}")
  file(STRINGS "${_manifest}" _previous)
  foreach(_name ${_previous})
    if(NOT _name IN_LIST _staged_names)
      message(STATUS "Removing ${_name} from the staged GRANULAR package (no longer in src/)")
      file(REMOVE "${LAMMPS_STAGE_DIR}/src/GRANULAR/${_name}")
    endif()
  endforeach()
endif()
string(REPLACE ";" "\n" _manifest_text "${_staged_names}")
file(WRITE "${_manifest}" "${_manifest_text}\n")

# fix controller (LAMMPS's EXTRA-FIX package) drives the load-controlled indentation
# (examples/indentation): the one file of that package this project uses is compiled
# with the staged GRANULAR package, unless EXTRA-FIX itself is switched on
if(NOT PKG_EXTRA-FIX)
  foreach(_f fix_controller.cpp fix_controller.h)
    configure_file(${LAMMPS_STAGE_DIR}/src/EXTRA-FIX/${_f} ${LAMMPS_STAGE_DIR}/src/GRANULAR/${_f} COPYONLY)
  endforeach()
endif()

# ---- LAMMPS configuration --------------------------------------------------
set(BUILD_MPI ON CACHE BOOL "" FORCE)
set(BUILD_OMP OFF CACHE BOOL "")
set(PKG_GRANULAR ON CACHE BOOL "" FORCE)
set(PKG_KSPACE ON CACHE BOOL "" FORCE)
# compute voronoi/atom: the cells of fix sinter/grow's volume rule, on Debian's voro++
set(PKG_VORONOI ON CACHE BOOL "" FORCE)
set(DOWNLOAD_VORO OFF CACHE BOOL "" FORCE)
set(FFT FFTW3 CACHE STRING "FFT library for KSPACE package" FORCE)
set(DOWNLOAD_POTENTIALS OFF CACHE BOOL "" FORCE)
set(ENABLE_TESTING OFF CACHE BOOL "" FORCE)    # LAMMPS's own unit tests
set(BUILD_SHARED_LIBS OFF CACHE BOOL "")
set(LAMMPS_EXCEPTIONS ON CACHE BOOL "")        # always on in LAMMPS >= 2023
add_subdirectory(${LAMMPS_STAGE_DIR}/cmake lammps)

# ---- tests -------------------------------------------------------------------
include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
