# sim: hybrid integration (CVODE, root functions) into a trajectory, and its
# input, every setting of a run (params.h). May include model/ and sim/, and
# reads no [render] setting (tests/layers).
core_src += files('sim.c', 'sim_watch.c', 'integrator.c', 'small_vector.c')
