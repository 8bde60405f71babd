fs = import('fs')
cmocka_dep = dependency('cmocka')
test_env = environment()
test_env.set('KICK_SOURCE_ROOT', meson.project_source_root())
test_env.set('KICK_BIN', kick.full_path())
subdir('core')
subdir('lesson')
subdir('render')
subdir('cli')
subdir('io')
subdir('fuzz')
subdir('layers')
if fs.exists('analysis/meson.build')
  subdir('analysis')
endif

# Each layer of src/ includes only the layers below it (the rule is written
# once, in layers/check_includes.sh).
test('layers', find_program('layers/check_includes.sh'), args : [meson.project_source_root()],
  suite : 'core')
