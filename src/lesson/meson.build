# lesson: parsing, validating and expanding lesson files (the key table, runs,
# [sweep] sections) into struct kick_params (sim/params.h), whose physical
# sections are model/params.h's types; the frame clock of those settings.
# May include model/, sim/ and lesson/ (tests/layers).
core_src += files('build.c', 'closest.c', 'diag.c', 'edit.c', 'frames.c', 'ini.c', 'integer.c',
  'keys.c', 'label.c', 'parse.c', 'sweep.c', 'validate.c')
