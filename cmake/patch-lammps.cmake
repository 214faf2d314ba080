# Fixes applied to the staged LAMMPS copy (never to the user's tree).

# replace OLD by NEW in FILE once (MARKER: a string of NEW that shows it is done);
# WARNING is printed when OLD is not found (another LAMMPS version)
function(sinter_patch file marker old new warning)
  file(READ "${file}" _text)
  string(FIND "${_text}" "${marker}" _done)
  if(_done EQUAL -1)
    string(REPLACE "${old}" "${new}" _patched "${_text}")
    if(_patched STREQUAL _text)
      message(WARNING "${warning}")
    else()
      file(WRITE "${file}" "${_patched}")
    endif()
  endif()
endfunction()

# pair_style granular keeps its global cutoff in cutoff_global, which settings()
# sets and write_restart() does not store; read_restart() creates the pair style
# without calling settings(), so cutoff_global is left uninitialised and the
# pair's cutoff (and with it the ghost-atom shell) can be garbage after
# read_restart. Initialising it to -1 ("derive from the particle radii", the
# value of a plain `pair_style granular`) makes restarted runs behave like the
# continuous ones. A script that used an explicit global cutoff re-issues
# `pair_style granular CUTOFF` after read_restart (coefficients are kept).
sinter_patch("${LAMMPS_STAGE_DIR}/src/GRANULAR/pair_granular.cpp"
  "cutoff_global = -1; // sinter: restart"
  "  finitecutflag = 1;\n" "  finitecutflag = 1;\n  cutoff_global = -1; // sinter: restart\n"
  "pair_granular.cpp: constructor not recognised; restarts may lose the pair cutoff")

# A granular sub-model coefficient that is not a number ends in utils::numeric's
# generic "Expected floating point parameter"; name the coefficient and model.
set(_old "    else\n      sub_models[model_type]->coeffs[i] = utils::numeric(FLERR, arg[iarg + i], false, lmp);")
set(_new "    else if (!utils::is_double(arg[iarg + i]))\n      error->all(FLERR, \"Coefficient {} of granular {} model must be a number, not '{}'\",\n                 i + 1, model_name, arg[iarg + i]);\n${_old}")
sinter_patch("${LAMMPS_STAGE_DIR}/src/GRANULAR/granular_model.cpp" "must be a number, not"
  "${_old}" "${_new}"
  "granular_model.cpp: coefficient parser not recognised; non-numeric coefficients get LAMMPS's generic error message")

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
sinter_patch("${_nh}" "sinter: during a run only"
  "  // back into per-atom arrays prior to packing restart data\n\n  pre_exchange();\n"
  "  // back into per-atom arrays prior to packing restart data\n  // sinter: during a run only; between runs post_run() did it and the list is stale\n\n  if (update->whichflag) pre_exchange();\n"
  "fix_neigh_history.cpp: write_restart() not recognised; a write_restart command between runs may hand contacts across periodic boundaries the wrong history")
sinter_patch("${_nh}" "#include \"update.h\""
  "#include \"pair.h\"\n" "#include \"pair.h\"\n#include \"update.h\"\n"
  "fix_neigh_history.cpp: includes not recognised")
