test_physics = executable('test_physics', 'test_physics.c',
  dependencies : [kickcore_dep, cmocka_dep])
test('physics', test_physics, env : test_env, suite : 'core', timeout : 120)
# The same physics with solver.method = adams (tests/core/common.h; the
# default, dopri, runs in 'physics').
test('physics-adams', test_physics, env : ['KICK_TEST_METHOD=adams'], suite : 'core',
  timeout : 120)

bench_sim = executable('bench_sim', 'bench_sim.c', dependencies : [kickcore_dep],
  include_directories : config_inc)
benchmark('simulator', bench_sim, suite : 'core', timeout : 300)

# The drives against their laws; a suite of its own, since its gait searches
# are too slow for the valgrind pass (ASan still runs them).
test_drives = executable('test_drives', 'test_drives.c',
  dependencies : [kickcore_dep, cmocka_dep])
test('drives', test_drives, env : test_env, suite : 'drives', timeout : 300)
test('drives-adams', test_drives, env : ['KICK_TEST_METHOD=adams'], suite : 'drives',
  timeout : 300)

# The simulator's own vector operations against SUNDIALS' serial ones, bit for bit.
test_small_vector = executable('test_small_vector', 'test_small_vector.c',
  dependencies : [kickcore_dep, cmocka_dep])
test('small_vector', test_small_vector, env : test_env, suite : 'core', timeout : 60)

# What a run records against what happened (issue 31): the solid floor, the
# swing foot's lowest point.
test_record = executable('test_record', 'test_record.c',
  dependencies : [kickcore_dep, cmocka_dep])
test('record', test_record, env : test_env, suite : 'core', timeout : 120)
test('record-adams', test_record, env : ['KICK_TEST_METHOD=adams'], suite : 'core',
  timeout : 120)
