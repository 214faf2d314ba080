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

# fix neigh/history reads the contact history of a restart file with the number of
# values per contact of the pair style now defined. A pair style re-issued after
# read_restart with a sub-model added after those of the file (the cooled layer of
# examples/indentation adds "rolling neck" to the sintered layer's sinter +
# linear_history) read the values of the next contacts into the new slots, and one
# with fewer values (bench/in.force's other models) the values of the wrong
# contacts. The block of each atom gives the number stored: each contact reads its
# own values, new slots start at zero, and a WARNING gives both numbers.
set(_old "  m++;\n\n  // allocate new chunks from ipage_atom,dpage_atom for incoming values\n\n  npartner[nlocal] = static_cast<int>(extra[nlocal][m++]);\n  maxpartner = MAX(maxpartner, npartner[nlocal]);\n  partner[nlocal] = ipage_atom->get(npartner[nlocal]);\n  valuepartner[nlocal] = dpage_atom->get(dnum * npartner[nlocal]);\n  for (int n = 0; n < npartner[nlocal]; n++) {\n    partner[nlocal][n] = static_cast<tagint>(ubuf(extra[nlocal][m++]).i);\n    memcpy(&valuepartner[nlocal][dnum * n], &extra[nlocal][m], dnumbytes);\n    m += dnum;\n  }\n")
set(_new "  const int nstored = static_cast<int>(extra[nlocal][m]);    // sinter: values in the file\n  m++;\n\n  // allocate new chunks from ipage_atom,dpage_atom for incoming values\n\n  npartner[nlocal] = static_cast<int>(extra[nlocal][m++]);\n  maxpartner = MAX(maxpartner, npartner[nlocal]);\n  partner[nlocal] = ipage_atom->get(npartner[nlocal]);\n  valuepartner[nlocal] = dpage_atom->get(dnum * npartner[nlocal]);\n  const int dfile = (npartner[nlocal] > 0) ? (nstored - 2) / npartner[nlocal] - 1 : dnum;\n  const int dread = (dfile < dnum) ? dfile : dnum;\n  static bool warned = false;\n  if (dfile != dnum && !warned && comm->me == 0) {\n    warned = true;\n    error->warning(FLERR, \"Restart file has {} history values per contact, pair style {} has {}: \"\n                   \"the first {} are read{}\", dfile, force->pair_style, dnum, dread,\n                   (dfile < dnum) ? \", the others start at zero\" : \" (valid if the sub-models are those of the file, less some at the end)\");\n  }\n  for (int n = 0; n < npartner[nlocal]; n++) {\n    partner[nlocal][n] = static_cast<tagint>(ubuf(extra[nlocal][m++]).i);\n    memcpy(&valuepartner[nlocal][dnum * n], &extra[nlocal][m], dread * sizeof(double));\n    for (int k = dread; k < dnum; k++) valuepartner[nlocal][dnum * n + k] = 0.0;\n    m += dfile;\n  }\n")
sinter_patch("${_nh}" "sinter: values in the file" "${_old}" "${_new}"
  "fix_neigh_history.cpp: unpack_restart() not recognised; a pair style with sub-models added after read_restart reads wrong contact histories")

# pair granular keeps its fix neigh/history when pair_coeff is re-issued between runs,
# with the number of history values it was created with: a pair_coeff whose
# sub-models keep more values per contact (a rolling model added) then wrote past the
# end of each contact's values. Such a change is an ERROR; write_restart and
# read_restart make it (the patch above sets the added values to zero).
sinter_patch("${LAMMPS_STAGE_DIR}/src/GRANULAR/pair_granular.cpp" "sinter: history size"
  "    if (!fix_history) error->all(FLERR,\"Could not find pair fix neigh history ID\");\n"
  "    if (!fix_history) error->all(FLERR,\"Could not find pair fix neigh history ID\");\n    if (fix_history->get_dnum() != size_history)    // sinter: history size\n      error->all(FLERR, \"Pair granular: pair_coeff changed the contact history from {} to {} \"\n                 \"values per contact between runs; change the sub-models through write_restart \"\n                 \"and read_restart (added values start at zero)\", fix_history->get_dnum(), size_history);\n"
  "pair_granular.cpp: init_style() not recognised; a pair_coeff that adds history values between runs overruns the contact history")
