# analysis: the step-to-step map, periodic gaits (KINSOL), stability, sweeps.
# A library: may include lesson/, model/, sim/ and analysis/ (tests/layers).
# kickcore is compiled with include_directories('src'), which also covers
# build/src, so the generated header below is found as
# "analysis/analysis_config.h" without touching the top meson.build.
analysis_conf = configuration_data()
analysis_conf.set10('KICK_ANALYSIS_LAPACKE', lapacke_dep.found())
configure_file(output : 'analysis_config.h', configuration : analysis_conf)

core_src += files('eigen.c', 'stride.c', 'fixpoint.c', 'measures.c', 'settle.c', 'start.c',
  'sweep.c', 'sweep_csv.c')
