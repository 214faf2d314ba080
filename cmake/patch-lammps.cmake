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
