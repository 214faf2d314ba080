# GoogleTest suites (linked against the LAMMPS library built with this package)
# and the examples, all run by ctest.
find_package(GTest REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)

# mpirun as root needs explicit permission; tests set it themselves
set(MPI_TEST_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

foreach(_t contact_law sintering temperature glass glass_cavity size combined family lammps_integration parallel indenter neck_viscous neck_volume volume_rule)
  add_executable(test_${_t} test_${_t}.cpp main_mpi.cpp)
  target_link_libraries(test_${_t} PRIVATE lammps GTest::gtest)
  target_include_directories(test_${_t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

# the restart test runs build/lmp as users do
target_compile_definitions(test_lammps_integration PRIVATE LMP_BINARY="$<TARGET_FILE:lmp>")
add_dependencies(test_lammps_integration lmp)

add_test(NAME contact_law COMMAND test_contact_law)
add_test(NAME sintering COMMAND test_sintering)
add_test(NAME temperature COMMAND test_temperature)
add_test(NAME glass COMMAND test_glass)
add_test(NAME glass_cavity COMMAND test_glass_cavity)
add_test(NAME size COMMAND test_size)
add_test(NAME combined COMMAND test_combined)
add_test(NAME neck_volume COMMAND test_neck_volume)
add_test(NAME volume_rule COMMAND test_volume_rule WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME neck_viscous COMMAND test_neck_viscous WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# the root finder is a header of the package alone; the shared cap volume a static
# member of fix sinter/grow
target_include_directories(test_family PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(test_neck_volume PRIVATE ${PROJECT_SOURCE_DIR}/src)
add_test(NAME family COMMAND test_family WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME indenter COMMAND test_indenter)
add_test(NAME lammps_integration COMMAND test_lammps_integration
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME parallel_2ranks
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:test_parallel>
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(parallel_2ranks PROPERTIES ENVIRONMENT "${MPI_TEST_ENV}" PROCESSORS 2)
# the same on 4 ranks (oversubscribed on a 2-core machine): grids 2x2x1 and 4x1x1
add_test(NAME parallel_4ranks
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 4 $<TARGET_FILE:test_parallel>
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(parallel_4ranks PROPERTIES ENVIRONMENT "${MPI_TEST_ENV}" PROCESSORS 2)

# examples: run the input with build/lmp, then check the result against the closed form
find_package(Python3 COMPONENTS Interpreter)
set(SINTER_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python with numpy and matplotlib")
foreach(_ex two-particle)
  add_test(NAME example_${_ex}
    COMMAND ${CMAKE_COMMAND} -E env ${MPI_TEST_ENV}
      bash ${PROJECT_SOURCE_DIR}/examples/${_ex}/run.sh $<TARGET_FILE:lmp>
      ${CMAKE_CURRENT_BINARY_DIR}/example_${_ex} ${SINTER_PYTHON})
endforeach()

# the LAMMPS tree the build was pointed at is only read: the staging patches
# must be in the staged copy and not in the source tree
add_test(NAME lammps_tree_untouched
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${LAMMPS_SOURCE_DIR} -DSTAGE=${LAMMPS_STAGE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_tree_untouched.cmake)

# the post-processing tools (Frenkel, modified Frenkel)
add_test(NAME tools_python COMMAND ${SINTER_PYTHON} ${PROJECT_SOURCE_DIR}/tools/test_tools.py)

# compute indenter/force summed over 2 ranks gives the same figures
add_test(NAME indenter_2ranks
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:test_indenter>)
set_tests_properties(indenter_2ranks PROPERTIES ENVIRONMENT "${MPI_TEST_ENV}" PROCESSORS 2)

# shortened examples on 2 ranks (examples/NAME/test.sh LMP OUTDIR):
# - layer: 300 particles, 20 s, n = 1 and n = 3;
# - indentation: a 300-particle layer sintered 10 and 40 s, a 20 um tip to
#   1 um depth: force balance, zero force above the top surface, force rising
#   while loading, E_red larger after longer sintering
foreach(_ex layer indentation)
  add_test(NAME example_${_ex}
    COMMAND ${CMAKE_COMMAND} -E env ${MPI_TEST_ENV}
      bash ${PROJECT_SOURCE_DIR}/examples/${_ex}/test.sh $<TARGET_FILE:lmp>
      ${CMAKE_CURRENT_BINARY_DIR}/example_${_ex})
  set_tests_properties(example_${_ex} PROPERTIES PROCESSORS 2)
endforeach()

# shortened heating protocol (examples/heating/test.sh: 300 particles, 1 rank):
# stage temperatures follow the protocol exactly, the quench branch starts from
# the main run's state, both end quenched, hotter holds sinter more, conduction
# from the base lags and its cooler layer sinters less; bad settings end in an ERROR
add_test(NAME example_heating
  COMMAND bash ${PROJECT_SOURCE_DIR}/examples/heating/test.sh $<TARGET_FILE:lmp>
    ${CMAKE_CURRENT_BINARY_DIR}/example_heating)

# shortened size series (examples/size/test.sh: r = 0.25 and 1.5 um, 100 and 110 C,
# 300 particles, 20 s hold, one site, two cases at a time): the parameter sets follow
# the generator's laws, the protocol, surface-force and viscous parts, necks larger
# above T_g and for smaller particles, E_red at 110 C; a second call reuses every
# state; bad settings end in an ERROR
add_test(NAME example_size
  COMMAND bash ${PROJECT_SOURCE_DIR}/examples/size/test.sh $<TARGET_FILE:lmp>
    ${CMAKE_CURRENT_BINARY_DIR}/example_size)
set_tests_properties(example_size PROPERTIES PROCESSORS 2)

# shortened Figure 4 study (examples/indentation/test_figure4.sh: 300 particles of
# 2 um, unsintered and 5 s at 110 C, displacement control to 1 um with a force limit
# the sintered film reaches first): force balance, zero force above the top surface,
# the tip turning back at the depth target or at the force limit, the tip free at the
# end; a second call reuses every state; bad settings end in an ERROR
add_test(NAME example_figure4
  COMMAND bash ${PROJECT_SOURCE_DIR}/examples/indentation/test_figure4.sh $<TARGET_FILE:lmp>
    ${CMAKE_CURRENT_BINARY_DIR}/example_figure4)
set_tests_properties(example_figure4 PROPERTIES PROCESSORS 2)

# the benchmark driver runs through (a quarter of the steps, one repetition) and
# every figure it writes is positive and finite; speeds are not asserted here
# (bench/README.md has the measured figures)
add_test(NAME bench_smoke
  COMMAND ${SINTER_PYTHON} ${PROJECT_SOURCE_DIR}/bench/benchmark.py --lmp $<TARGET_FILE:lmp>
    --quick --repeat 1 --out ${CMAKE_CURRENT_BINARY_DIR}/bench_smoke)
set_tests_properties(bench_smoke PROPERTIES PROCESSORS 2)
# the time to solution as the user meets it, against an earlier build (here the same one)
add_test(NAME bench_solution_smoke
  COMMAND ${SINTER_PYTHON} ${PROJECT_SOURCE_DIR}/bench/benchmark.py --lmp $<TARGET_FILE:lmp>
    --quick --repeat 1 --solution --before $<TARGET_FILE:lmp> --out ${CMAKE_CURRENT_BINARY_DIR}/bench_solution_smoke)
set_tests_properties(bench_solution_smoke PROPERTIES PROCESSORS 2)

# the thermo lines of a run.sh (with the remaining time) reach a pipe, a file and a
# terminal while LAMMPS runs: a shortened layer run (300 particles, 12 s, a thermo
# line every simulated second), each line time-stamped as it becomes readable
add_test(NAME progress_live
  COMMAND ${SINTER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_progress.py
    ${CMAKE_CURRENT_BINARY_DIR}/progress_live --
    bash ${PROJECT_SOURCE_DIR}/examples/layer/run.sh --lmp $<TARGET_FILE:lmp>
    --out ${CMAKE_CURRENT_BINARY_DIR}/progress_live --np 2 --natoms 300 --L 22e-6 --t-end 12
    -- -var thermo_every 1 -var dump_every 12)
set_tests_properties(progress_live PROPERTIES PROCESSORS 2)
# the size series' progress lines (one as each case starts and ends) reach a pipe, a
# file and a terminal while it runs: a tiny series (100 particles, 2 s hold)
add_test(NAME progress_size
  COMMAND ${SINTER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_progress.py
    ${CMAKE_CURRENT_BINARY_DIR}/progress_size --lines "^\\[size\\]"
    --clean ${CMAKE_CURRENT_BINARY_DIR}/progress_size/series --
    bash ${PROJECT_SOURCE_DIR}/examples/size/run.sh --lmp $<TARGET_FILE:lmp>
    --out ${CMAKE_CURRENT_BINARY_DIR}/progress_size/series --radii 0.25 --temps 110
    --natoms 100 --sites 1 --hold 2 --jobs 2)
set_tests_properties(progress_size PROPERTIES PROCESSORS 2)
# every figure the READMEs and doc pages state from a reference run, recomputed from that file
add_test(NAME doc_figures COMMAND ${SINTER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_figures.py ${PROJECT_SOURCE_DIR})

# reproducers of the LAMMPS bugs fixed by cmake/patches (cmake/patches/README.md):
# pass on the patched stage; with -DSINTER_PATCH_LAMMPS=OFF (LAMMPS as released)
# they fail, which that build shows by running test_upstream (not a ctest test)
add_executable(test_upstream test_upstream.cpp main_mpi.cpp)
target_link_libraries(test_upstream PRIVATE lammps GTest::gtest)
target_include_directories(test_upstream PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${LAMMPS_STAGE_DIR}/src/GRANULAR)
target_compile_definitions(test_upstream PRIVATE LMP_BINARY="$<TARGET_FILE:lmp>")
if(NOT SINTER_PATCH_LAMMPS)
  target_compile_definitions(test_upstream PRIVATE SINTER_PRISTINE_LAMMPS)
endif()
add_dependencies(test_upstream lmp)
add_test(NAME upstream COMMAND test_upstream WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# the verification cases in LAMMPS's unittest/granular format, run by its DEM driver (tests/granular/README.md)
add_subdirectory(granular)
# the first input of doc/Howto_sinter.rst, run as printed: the free pair's closed form,
# and the page's statements about it recomputed from the script's numbers
add_test(NAME howto_input COMMAND ${SINTER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_howto.py
  $<TARGET_FILE:lmp> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/howto_input)
