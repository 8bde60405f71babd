# lesson: parsing, validating and expanding lesson files (the key table, runs,
# [sweep] sections) into struct kick_params, whose physical sections are
# model/params.h's types. May include model/ and lesson/ (tests/layers).
core_src += files('closest.c', 'diag.c', 'keys.c', 'label.c', 'lesson.c', 'sweep.c', 'validate.c')
