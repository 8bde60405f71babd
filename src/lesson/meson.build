# lesson: parsing, validating and expanding lesson files (the key table, runs,
# [sweep] sections). The lowest layer: includes only lesson/ (tests/layers).
core_src += files('closest.c', 'diag.c', 'keys.c', 'label.c', 'lesson.c', 'sweep.c', 'validate.c')
