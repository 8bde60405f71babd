# model: the walker's physics (positions, energy, equations of motion, the
# drives, the heel-strike map) and its parameter types (params.h: the walker,
# the strike, the drives' settings). The lowest layer: includes only model/
# (tests/layers).
core_src += files('biped.c', 'eom.c', 'impact.c', 'drive.c', 'drive_sine.c', 'drive_pulse.c', 'drive_pushoff.c', 'drive_hip.c', 'drive_feedback.c')
