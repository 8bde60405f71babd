core_src += files('biped.c', 'eom.c', 'impact.c', 'drive.c', 'drive_sine.c', 'drive_pulse.c', 'drive_pushoff.c', 'drive_hip.c', 'drive_feedback.c')
