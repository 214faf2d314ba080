# Fixes to LAMMPS's own files, applied to the staged copy (never to the user's tree).
#
# Each fix is a unified diff in cmake/patches/NN-name.patch (paths relative to the
# LAMMPS top folder, applied with `patch -p1` in file-name order), opening with a
# bug report for LAMMPS's maintainers; cmake/patches/README.md lists them and the
# reproducers in tests/test_upstream.cpp.
#
# Input: LAMMPS_STAGE_DIR; SINTER_PATCH_LAMMPS (default ON): OFF leaves the staged
# copy as LAMMPS released it, to show that tests/test_upstream.cpp fails there.
# Also run as a script (cmake -DLAMMPS_STAGE_DIR=... -P cmake/patch-lammps.cmake,
# as cmake/check-lammps-newer.sh does).
#
# The stage records what was done in LAMMPS_STAGE_DIR/.sinter-patches: a copy of
# each patch applied (NAME), of each that did not apply (NAME.failed), and the mode
# (ON/OFF). When the record matches the patch files' diffs and the mode, nothing
# is touched, so repeated configures recompile nothing. Otherwise the recorded patches
# are reversed (last first) and the current ones applied (first first): an edited
# patch file or a switched SINTER_PATCH_LAMMPS takes effect on the next configure.
# A patch that does not apply (another LAMMPS version, or a fix LAMMPS made itself)
# leaves its files unchanged, with a WARNING naming it at every configure.

if(NOT LAMMPS_STAGE_DIR)
  message(FATAL_ERROR "patch-lammps.cmake: LAMMPS_STAGE_DIR is not set")
endif()
if(NOT DEFINED SINTER_PATCH_LAMMPS)
  set(SINTER_PATCH_LAMMPS ON)
endif()

set(_sinter_patch_dir "${CMAKE_CURRENT_LIST_DIR}/patches")
set(_sinter_record "${LAMMPS_STAGE_DIR}/.sinter-patches")
if(SINTER_PATCH_LAMMPS)
  set(_sinter_mode ON)
else()
  set(_sinter_mode OFF)
endif()

# GNU patch (Debian package patch, tools/install-deps.sh): git apply would skip
# the files of a stage inside another git work tree (a build folder in this clone)
find_program(SINTER_PATCH_EXECUTABLE NAMES patch)
if(NOT SINTER_PATCH_EXECUTABLE)
  message(FATAL_ERROR "patch-lammps.cmake: the program 'patch' is needed to apply "
    "cmake/patches/*.patch to the staged LAMMPS (Debian: apt-get install patch, "
    "or tools/install-deps.sh)")
endif()

file(GLOB _sinter_patches "${_sinter_patch_dir}/*.patch")
list(SORT _sinter_patches)
if(NOT CMAKE_SCRIPT_MODE_FILE)
  # an edited or added patch file re-runs the configure step
  file(GLOB _sinter_glob CONFIGURE_DEPENDS "${_sinter_patch_dir}/*.patch")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_sinter_patches})
endif()

# run patch on the stage; RESULT: TRUE if it applied (or would apply, DRY_RUN)
function(sinter_run_patch patch_file result output)
  cmake_parse_arguments(P "REVERSE;DRY_RUN" "" "" ${ARGN})
  set(_args -p1 --force --fuzz=0 --no-backup-if-mismatch --reject-file=-)
  if(P_REVERSE)
    list(APPEND _args --reverse)
  else()
    list(APPEND _args --forward)
  endif()
  if(P_DRY_RUN)
    list(APPEND _args --dry-run)
  endif()
  execute_process(COMMAND ${SINTER_PATCH_EXECUTABLE} ${_args} --input=${patch_file}
    WORKING_DIRECTORY "${LAMMPS_STAGE_DIR}"
    RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _out)
  if(_rc EQUAL 0)
    set(${result} TRUE PARENT_SCOPE)
  else()
    set(${result} FALSE PARENT_SCOPE)
  endif()
  set(${output} "${_out}" PARENT_SCOPE)
endfunction()

# the first line of a patch file: the bug it fixes
function(sinter_patch_title patch_file title)
  file(STRINGS "${patch_file}" _lines LIMIT_COUNT 1)
  set(${title} "${_lines}" PARENT_SCOPE)
endfunction()

# hash of a patch file's diff (from its first "--- " line on): editing the bug
# report above it changes nothing in the stage
function(sinter_diff_hash patch_file hash)
  file(READ "${patch_file}" _text)
  string(FIND "${_text}" "\n--- " _at)
  if(_at GREATER -1)
    string(SUBSTRING "${_text}" ${_at} -1 _text)
  endif()
  string(SHA256 _h "${_text}")
  set(${hash} "${_h}" PARENT_SCOPE)
endfunction()

# the files a patch changes (its "+++ b/PATH" lines), relative to the LAMMPS top folder
function(sinter_patch_files patch_file files)
  file(STRINGS "${patch_file}" _lines REGEX "^\\+\\+\\+ ")
  set(_out "")
  foreach(_l ${_lines})
    string(REGEX REPLACE "^\\+\\+\\+ b/([^\t ]+).*$" "\\1" _f "${_l}")
    list(APPEND _out "${_f}")
  endforeach()
  list(REMOVE_DUPLICATES _out)
  set(${files} "${_out}" PARENT_SCOPE)
endfunction()

function(sinter_warn_failed name patch_file detail)
  sinter_patch_title("${patch_file}" _title)
  message(WARNING "cmake/patches/${name} does not apply to the staged LAMMPS "
    "(${LAMMPS_STAGE_DIR}); the build goes on without this fix: ${_title}\n${detail}")
endfunction()

# is the record the current patch set in the current mode?
set(_sinter_current TRUE)
set(_recorded_mode "")
if(EXISTS "${_sinter_record}/mode")
  file(READ "${_sinter_record}/mode" _recorded_mode)
endif()
if(NOT _recorded_mode STREQUAL _sinter_mode)
  set(_sinter_current FALSE)
endif()
file(GLOB _recorded RELATIVE "${_sinter_record}" "${_sinter_record}/*.patch" "${_sinter_record}/*.patch.failed")
list(SORT _recorded)
set(_wanted_names "")
if(SINTER_PATCH_LAMMPS)
  foreach(_p ${_sinter_patches})
    get_filename_component(_name "${_p}" NAME)
    if(EXISTS "${_sinter_record}/${_name}")
      set(_copy "${_sinter_record}/${_name}")
      list(APPEND _wanted_names "${_name}")
    else()
      set(_copy "${_sinter_record}/${_name}.failed")
      list(APPEND _wanted_names "${_name}.failed")
    endif()
    if(NOT EXISTS "${_copy}")
      set(_sinter_current FALSE)
    else()
      sinter_diff_hash("${_p}" _h1)
      sinter_diff_hash("${_copy}" _h2)
      if(NOT _h1 STREQUAL _h2)
        set(_sinter_current FALSE)
      endif()
    endif()
  endforeach()
endif()
list(SORT _wanted_names)
if(NOT _recorded STREQUAL _wanted_names)
  set(_sinter_current FALSE)
endif()

if(_sinter_current)
  # nothing to do; a patch that did not apply is named again
  foreach(_name ${_recorded})
    if(_name MATCHES "^(.*)\\.failed$")
      sinter_warn_failed("${CMAKE_MATCH_1}" "${_sinter_patch_dir}/${CMAKE_MATCH_1}"
        "(found at an earlier configure)")
    endif()
  endforeach()
  return()
endif()

# a stage without a record may hold changes that this file did not make: its
# copies of the files the patches touch are taken afresh from the LAMMPS tree
if(NOT EXISTS "${_sinter_record}" AND LAMMPS_SOURCE_DIR)
  foreach(_p ${_sinter_patches})
    sinter_patch_files("${_p}" _files)
    foreach(_f ${_files})
      if(EXISTS "${LAMMPS_SOURCE_DIR}/${_f}")
        configure_file("${LAMMPS_SOURCE_DIR}/${_f}" "${LAMMPS_STAGE_DIR}/${_f}" COPYONLY)
      endif()
    endforeach()
  endforeach()
endif()

# reverse what the stage holds, last patch first
set(_applied "")
foreach(_name ${_recorded})
  if(NOT _name MATCHES "\\.failed$")
    list(APPEND _applied "${_name}")
  endif()
endforeach()
list(REVERSE _applied)
foreach(_name ${_applied})
  sinter_run_patch("${_sinter_record}/${_name}" _ok _out REVERSE DRY_RUN)
  if(_ok)
    sinter_run_patch("${_sinter_record}/${_name}" _ok _out REVERSE)
  endif()
  if(NOT _ok)
    message(FATAL_ERROR "patch-lammps.cmake: the staged LAMMPS in ${LAMMPS_STAGE_DIR} does "
      "not hold ${_name} as recorded, so it cannot be taken back; delete ${LAMMPS_STAGE_DIR} "
      "and configure again\n${_out}")
  endif()
  file(REMOVE "${_sinter_record}/${_name}")
endforeach()
file(REMOVE_RECURSE "${_sinter_record}")
file(MAKE_DIRECTORY "${_sinter_record}")

# apply the current patches, first first
if(SINTER_PATCH_LAMMPS)
  foreach(_p ${_sinter_patches})
    get_filename_component(_name "${_p}" NAME)
    sinter_run_patch("${_p}" _ok _out DRY_RUN)
    if(_ok)
      sinter_run_patch("${_p}" _ok _out)
      if(NOT _ok)
        message(FATAL_ERROR "patch-lammps.cmake: cmake/patches/${_name} passed its dry run "
          "but did not apply to ${LAMMPS_STAGE_DIR}; delete that folder and configure again\n${_out}")
      endif()
      file(COPY "${_p}" DESTINATION "${_sinter_record}")
      message(STATUS "LAMMPS stage: applied cmake/patches/${_name}")
    else()
      configure_file("${_p}" "${_sinter_record}/${_name}.failed" COPYONLY)
      sinter_warn_failed("${_name}" "${_p}" "${_out}")
    endif()
  endforeach()
else()
  message(STATUS "LAMMPS stage: SINTER_PATCH_LAMMPS=OFF, LAMMPS's files as released "
    "(cmake/patches not applied)")
endif()
file(WRITE "${_sinter_record}/mode" "${_sinter_mode}")
