# sim: hybrid integration (CVODE, root functions) into a trajectory. May
# include model/, lesson/ and sim/ (tests/layers).
core_src += files('sim.c', 'integrator.c', 'small_vector.c')
