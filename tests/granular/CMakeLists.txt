# The package's verification cases in LAMMPS's own unittest/granular format: the
# YAML cases of this folder (dem12-*.yaml, dem13-*.yaml) run by LAMMPS's DEM
# driver, built against the project's `lammps` library (the staged tree with
# this package in GRANULAR). README.md says what each case checks.
#
# The driver (unittest/granular and the YAML reader and writer of unittest/) is
# taken from the LAMMPS tree being built when that tree has it, else from LAMMPS
# "4 Jul 2026" (Debian sid's source, fetched by cmake/get-lammps-source.sh into
# LAMMPS_SOURCE_CACHE; the tree there is only read). It is copied into this
# build folder, where its registry of analytic models gets one hook
# (test_analytic_models.patch) that hands the sintering models to
# test_analytic_sinter.cpp. Needs libyaml and GMock (tools/install-deps.sh).

set(SINTER_DEM_DRIVER_DIR "" CACHE PATH "LAMMPS unittest folder with granular/test_dem_common.cpp \
(empty: that of LAMMPS_SOURCE_DIR if it has one, else LAMMPS 4 Jul 2026's)")
if(NOT SINTER_DEM_DRIVER_DIR)
  if(EXISTS "${LAMMPS_SOURCE_DIR}/unittest/granular/test_dem_common.cpp")
    set(_dem_unittest "${LAMMPS_SOURCE_DIR}/unittest")
  else()
    execute_process(
      COMMAND bash ${PROJECT_SOURCE_DIR}/cmake/get-lammps-source.sh ${LAMMPS_SOURCE_CACHE}
        20260704+dfsg sid lammps_20260704+dfsg.orig.tar.gz
        cddbc45a047416bd48a4a0b87f24a5b61b3446982b74d18cafe619c22b17eb62
      OUTPUT_VARIABLE _dem_tree OUTPUT_STRIP_TRAILING_WHITESPACE
      RESULT_VARIABLE _dem_fetch_result)
    if(NOT _dem_fetch_result EQUAL 0)
      message(FATAL_ERROR "Could not obtain LAMMPS 4 Jul 2026 for its unittest/granular driver; "
        "pass -DSINTER_DEM_DRIVER_DIR=/path/to/lammps/unittest")
    endif()
    set(_dem_unittest "${_dem_tree}/unittest")
  endif()
else()
  set(_dem_unittest "${SINTER_DEM_DRIVER_DIR}")
endif()
if(NOT EXISTS "${_dem_unittest}/granular/test_dem_common.cpp")
  message(FATAL_ERROR "${_dem_unittest} has no granular/test_dem_common.cpp (LAMMPS's DEM driver)")
endif()

# libyaml through LAMMPS's own find module (target Yaml::Yaml); GMock under the
# name LAMMPS's unittest gives it
list(APPEND CMAKE_MODULE_PATH ${LAMMPS_STAGE_DIR}/cmake/Modules)
find_package(YAML REQUIRED)
if(NOT TARGET GTest::GMock)
  if(NOT TARGET GTest::gmock)
    message(FATAL_ERROR "GMock not found (Debian: libgmock-dev, tools/install-deps.sh)")
  endif()
  add_library(GTest::GMock INTERFACE IMPORTED)
  target_link_libraries(GTest::GMock INTERFACE GTest::gmock)
endif()

# ---- the driver, copied into the build folder ---------------------------------
# configure_file rewrites a copy only when its content changed (no rebuild otherwise)
set(_dem_stage ${CMAKE_CURRENT_BINARY_DIR}/unittest)
foreach(_f error_stats.cpp error_stats.h yaml_writer.cpp yaml_writer.h yaml_reader.h)
  configure_file(${_dem_unittest}/${_f} ${_dem_stage}/${_f} COPYONLY)
endforeach()
foreach(_f test_config.h test_config_reader.cpp test_config_reader.h test_dem_common.cpp
    test_dem_common.h test_main.cpp test_main.h test_analytic_models.h)
  configure_file(${_dem_unittest}/granular/${_f} ${_dem_stage}/granular/${_f} COPYONLY)
endforeach()

# the registry of analytic models with the hook for this package's models
# (GNU patch, which build-essential brings with dpkg-dev)
find_program(SINTER_PATCH_EXECUTABLE NAMES patch)
if(NOT SINTER_PATCH_EXECUTABLE)
  message(FATAL_ERROR "tests/granular needs the program 'patch' (Debian: apt-get install patch)")
endif()
set(_dem_patch ${CMAKE_CURRENT_SOURCE_DIR}/test_analytic_models.patch)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_dem_patch})
set(_dem_registry ${CMAKE_CURRENT_BINARY_DIR}/patching/test_analytic_models.cpp)
configure_file(${_dem_unittest}/granular/test_analytic_models.cpp ${_dem_registry}.orig COPYONLY)
execute_process(
  COMMAND ${SINTER_PATCH_EXECUTABLE} --fuzz=0 --quiet --no-backup-if-mismatch
    --reject-file=- -o ${_dem_registry} ${_dem_registry}.orig ${_dem_patch}
  RESULT_VARIABLE _dem_patch_result OUTPUT_VARIABLE _dem_patch_out ERROR_VARIABLE _dem_patch_out)
if(NOT _dem_patch_result EQUAL 0)
  message(FATAL_ERROR "tests/granular/test_analytic_models.patch does not apply to "
    "${_dem_unittest}/granular/test_analytic_models.cpp:\n${_dem_patch_out}")
endif()
configure_file(${_dem_registry} ${_dem_stage}/granular/test_analytic_models.cpp COPYONLY)

# ---- support library and drivers, as LAMMPS's unittest/granular/CMakeLists.txt -----
add_library(granular_tests STATIC
  ${_dem_stage}/error_stats.cpp
  ${_dem_stage}/yaml_writer.cpp
  ${_dem_stage}/granular/test_config_reader.cpp
  ${_dem_stage}/granular/test_analytic_models.cpp
  ${_dem_stage}/granular/test_dem_common.cpp
  ${_dem_stage}/granular/test_main.cpp
  test_analytic_sinter.cpp)
target_compile_definitions(granular_tests PRIVATE TEST_INPUT_FOLDER=${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(granular_tests PRIVATE ${LAMMPS_STAGE_DIR}/src ${_dem_stage}
  PUBLIC ${_dem_stage}/granular ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granular_tests PUBLIC GTest::GMock Yaml::Yaml lammps)

# LAMMPS's register_dem_tests: one ctest per YAML file of a prefix, named
# LABEL:NAME for PREFIX-NAME.yaml, labelled with the file's tags
function(sinter_register_dem_tests driver prefix label)
  file(GLOB _cases LIST_DIRECTORIES false CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/${prefix}-*.yaml)
  foreach(_case ${_cases})
    string(REGEX REPLACE "^.*${prefix}-(.*)\\.yaml$" "${label}:\\1" _name ${_case})
    file(STRINGS ${_case} _tags REGEX "^tags:")
    string(REPLACE "tags:" "" _tags "${_tags}")
    string(REGEX MATCHALL "[^, \t\r\n]+" _tags "${_tags}")
    add_test(NAME ${_name} COMMAND ${driver} ${_case})
    set_tests_properties(${_name} PROPERTIES LABELS "${_tags}")
  endforeach()
endfunction()

# DEM-12: sintering of contacts at rest (free pairs, a sphere on a wall)
add_executable(test_dem_12 test_dem_12.cpp)
target_link_libraries(test_dem_12 PRIVATE lammps granular_tests)
sinter_register_dem_tests(test_dem_12 dem12 granular_dem)

# DEM-13: elasto-plastic adhesive contact along a prescribed overlap cycle
add_executable(test_dem_13 test_dem_13.cpp)
target_link_libraries(test_dem_13 PRIVATE lammps granular_tests)
sinter_register_dem_tests(test_dem_13 dem13 granular_dem)
