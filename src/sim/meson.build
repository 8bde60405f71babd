core_src += files('sim.c', 'integrator.c')
