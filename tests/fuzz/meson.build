test_regressions = executable('test_fuzz_regressions',
  ['test_regressions.c', 'fuzz_lesson.c'], dependencies : [kickcore_dep, cmocka_dep])
test('fuzz_regressions', test_regressions, env : test_env, suite : 'lesson')

if get_option('fuzz')
  # clang only: CC=clang meson setup build-fuzz -Dfuzz=true -Db_sanitize=address,undefined
  executable('fuzz_lesson', 'fuzz_lesson.c', dependencies : [kickcore_dep],
    c_args : ['-fsanitize=fuzzer'], link_args : ['-fsanitize=fuzzer'])
endif

# The sweep merge's shard reader (kick_sweep_read_shard): its harness on real
# shard files and their corruptions in every build, and under libFuzzer.
test_shard_regressions = executable('test_fuzz_shard_regressions',
  ['test_shard_regressions.c', 'fuzz_shard.c'], dependencies : [kickcore_dep, cmocka_dep])
test('fuzz_shard_regressions', test_shard_regressions, env : test_env, suite : 'analysis',
     timeout : 120)
if get_option('fuzz')
  executable('fuzz_shard', 'fuzz_shard.c', dependencies : [kickcore_dep],
    c_args : ['-fsanitize=fuzzer'], link_args : ['-fsanitize=fuzzer'])
endif
