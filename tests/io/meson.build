# io: number formatting, SHA-256, what summary.txt reports; and how fast
# trajectory.csv is written.
test_io = executable('test_io', 'test_io.c', dependencies : [kickio_dep, cmocka_dep])
test('io', test_io, env : test_env, suite : 'core', timeout : 120)

bench_trajectory = executable('bench_trajectory', 'bench_trajectory.c',
  dependencies : [kickio_dep])
benchmark('trajectory_csv', bench_trajectory, suite : 'core', timeout : 300)
