# tests for analysis: the stride map, periodic gaits, eigenvalues, sweeps.
test_fixpoint = executable('test_fixpoint', 'test_fixpoint.c',
  include_directories : include_directories('../core'),
  dependencies : [kickcore_dep, cmocka_dep])
test('fixpoint', test_fixpoint, env : test_env, suite : 'analysis', timeout : 300)

test_sweep = executable('test_sweep', 'test_sweep.c',
  include_directories : [include_directories('../core'), config_inc],
  dependencies : [kickcli_dep, cmocka_dep])
# A suite of its own, outside the valgrind pass: it draws sweep.png through the
# renderer, whose FFmpeg libraries (libjxl's libhwy) run instructions at load
# time that valgrind cannot execute (SIGILL); ASan and UBSan still run it.
test('sweep', test_sweep, env : test_env, suite : 'sweep', timeout : 300)

bench_sweep = executable('bench_sweep', 'bench_sweep.c', dependencies : [kickio_dep])
benchmark('sweep', bench_sweep, env : test_env, suite : 'analysis', timeout : 600)
