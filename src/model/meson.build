# model: the walker's physics (positions, energy, equations of motion, the
# drives, the heel-strike map). May include lesson/ and model/ (tests/layers).
core_src += files('biped.c', 'eom.c', 'impact.c', 'drive.c', 'drive_sine.c', 'drive_pulse.c', 'drive_pushoff.c', 'drive_hip.c', 'drive_feedback.c')
