# Fixes applied to the staged LAMMPS copy (never to the user's tree).
#
# pair_style granular keeps its global cutoff in cutoff_global, which settings()
# sets and write_restart() does not store; read_restart() creates the pair style
# without calling settings(), so cutoff_global is left uninitialised and the
# pair's cutoff (and with it the ghost-atom shell) can be garbage after
# read_restart. Initialising it to -1 ("derive from the particle radii", the
# value of a plain `pair_style granular`) makes restarted runs behave like the
# continuous ones. A script that used an explicit global cutoff re-issues
# `pair_style granular CUTOFF` after read_restart (coefficients are kept).
set(_pg "${LAMMPS_STAGE_DIR}/src/GRANULAR/pair_granular.cpp")
file(READ "${_pg}" _text)
string(FIND "${_text}" "cutoff_global = -1; // sinter: restart" _done)
if(_done EQUAL -1)
  string(REPLACE "  finitecutflag = 1;\n" "  finitecutflag = 1;\n  cutoff_global = -1; // sinter: restart\n"
    _patched "${_text}")
  if(_patched STREQUAL _text)
    message(WARNING "pair_granular.cpp: constructor not recognised; restarts may lose the pair cutoff")
  else()
    file(WRITE "${_pg}" "${_patched}")
  endif()
endif()

# A granular sub-model coefficient that is not a number ends in utils::numeric's
# generic "Expected floating point parameter"; name the coefficient and model.
set(_gm "${LAMMPS_STAGE_DIR}/src/GRANULAR/granular_model.cpp")
file(READ "${_gm}" _text)
set(_old "    else\n      sub_models[model_type]->coeffs[i] = utils::numeric(FLERR, arg[iarg + i], false, lmp);")
set(_new "    else if (!utils::is_double(arg[iarg + i]))\n      error->all(FLERR, \"Coefficient {} of granular {} model must be a number, not '{}'\",\n                 i + 1, model_name, arg[iarg + i]);\n${_old}")
string(FIND "${_text}" "must be a number, not" _done)
if(_done EQUAL -1)
  string(REPLACE "${_old}" "${_new}" _patched "${_text}")
  if(_patched STREQUAL _text)
    message(WARNING "granular_model.cpp: coefficient parser not recognised; non-numeric "
                    "coefficients get LAMMPS's generic error message")
  else()
    file(WRITE "${_gm}" "${_patched}")
  endif()
endif()

# fix neigh/history's write_restart() copies the contact history from the
# neighbor list into the per-atom arrays (pre_exchange), because during a run
# the list holds the current values. The write_restart *command* between two
# runs has just remapped the atoms into the box and rebuilt the ghost atoms
# (pbc, exchange, borders) without a new neighbor list, so the stale list's ghost
# indices point at other atoms: contacts across periodic boundaries (and MPI
# ranks) got the history of other pairs, or none, in the restart file and in the
# run that continued in the same process. Between runs the per-atom arrays are
# already current (post_run() copied them, and they move with their atoms), so
# the copy is made during a run only.
set(_nh "${LAMMPS_STAGE_DIR}/src/fix_neigh_history.cpp")
file(READ "${_nh}" _text)
set(_old "  // back into per-atom arrays prior to packing restart data\n\n  pre_exchange();\n")
set(_new "  // back into per-atom arrays prior to packing restart data\n  // sinter: during a run only; between runs post_run() did it and the list is stale\n\n  if (update->whichflag) pre_exchange();\n")
string(FIND "${_text}" "sinter: during a run only" _done)
if(_done EQUAL -1)
  string(REPLACE "${_old}" "${_new}" _patched "${_text}")
  string(REPLACE "#include \"pair.h\"\n" "#include \"pair.h\"\n#include \"update.h\"\n" _patched "${_patched}")
  if(_patched STREQUAL _text)
    message(WARNING "fix_neigh_history.cpp: write_restart() not recognised; a write_restart "
                    "command between runs may hand contacts across periodic boundaries the "
                    "wrong history")
  else()
    file(WRITE "${_nh}" "${_patched}")
  endif()
endif()
