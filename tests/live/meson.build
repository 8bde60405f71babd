# kick live: the WebAssembly build (build/wasm) against the native one.
# Part A of same_numbers.py runs the native kick with musl's maths functions
# (Debian's musl-dev), the maths library of the wasm build.
musl_libc = '/usr/lib/' + host_machine.cpu_family() + '-linux-musl/libc.a'
if not fs.exists(musl_libc)
  error('-Dlive=enabled: the live tests need musl\'s maths (' + musl_libc
        + '): apt-get install musl-dev')
endif
musl_math = custom_target('musl-math', output : 'libkick-musl-math.so',
  command : [files('musl_math.sh'), musl_libc, '@OUTPUT@'])
live_env = environment({'KICK_SOURCE_ROOT' : meson.project_source_root(),
                        'KICK_BIN' : kick.full_path(), 'KICK_JS' : kick_js,
                        'KICK_MUSL_MATH' : musl_math.full_path(),
                        'KICK_LIVE_JS' : kick_live_js})
test('live_same_numbers', import('python').find_installation(), args : [files('same_numbers.py')],
  env : live_env, suite : 'live', timeout : 600, depends : [kick, web_build, musl_math])
test('live_api', import('python').find_installation(), args : [files('live_api.py')],
  env : live_env, suite : 'live', timeout : 120, depends : [kick, web_build, musl_math])
# the live panel in Debian's headless chromium (skipped without it)
test('live_page', import('python').find_installation(), args : [files('test_live_page.py')],
  env : live_env, suite : 'live', timeout : 300, depends : [kick, web_build])
benchmark('live_speed', import('python').find_installation(), args : [files('bench_live.py')],
  env : live_env, suite : 'live', timeout : 300, depends : [kick, web_build])
