# sim: hybrid integration (CVODE, root functions) into a trajectory. May
# include lesson/, model/ and sim/ (tests/layers).
core_src += files('sim.c', 'integrator.c')
