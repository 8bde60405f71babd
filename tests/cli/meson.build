test_cli = executable('test_cli', 'test_cli.c', dependencies : [cmocka_dep],
  include_directories : config_inc)
test('cli', test_cli, env : test_env, suite : 'cli', timeout : 300, depends : kick)

bench_memory = executable('bench_memory', 'bench_memory.c')
benchmark('memory', bench_memory, env : test_env, suite : 'cli', timeout : 600, depends : kick)

bench_run = executable('bench_run', 'bench_run.c', dependencies : [m_dep])
benchmark('whole_run', bench_run, env : test_env, suite : 'cli', timeout : 600, depends : kick)

bench_lessons = executable('bench_lessons', 'bench_lessons.c')
benchmark('lessons', bench_lessons, env : test_env, suite : 'cli', timeout : 900,
  depends : kick)

test_lessons = executable('test_lessons', 'test_lessons.c',
  dependencies : [cmocka_dep, m_dep], include_directories : [config_inc, inc,
    include_directories('../core')])
test('lessons', test_lessons, env : test_env, suite : 'cli', timeout : 600, depends : kick)

# issue 12: flags, folders, failed writes, summary.txt
test_outputs = executable('test_outputs', 'test_outputs.c', dependencies : [cmocka_dep, m_dep],
  include_directories : config_inc)
test('outputs', test_outputs, env : test_env, suite : 'cli', timeout : 300, depends : kick)

# issue 35: nothing lost, nothing half-done
test_integrity = executable('test_integrity', 'test_integrity.c', dependencies : [cmocka_dep],
  include_directories : config_inc)
test('integrity', test_integrity, env : test_env, suite : 'cli', timeout : 300, depends : kick)

# issue 31's analysis side: pages kept, gait searches that say what they found,
# eigenvalues never made up, --set for one run
test_honest = executable('test_honest', 'test_honest.c', dependencies : [cmocka_dep, m_dep],
  include_directories : config_inc)
test('honest', test_honest, env : test_env, suite : 'cli', timeout : 300, depends : kick)

# issue 32: every lesson's answer key (lessons/answers/) against kick's own
# outputs, and every suggested edit ([lesson] try) run by it
test('answers', import('python').find_installation(), args : [files('test_answers.py')],
  env : test_env, suite : 'cli', timeout : 900, depends : kick)
