# tests for lesson: the key table, good lessons and file-level problems, and
# every bad lesson in bad/ (each announces its diagnostics in `; expect:` lines),
# the reader of whole numbers (lesson/integer.h), and kick live's edits of a
# lesson's text (lesson/edit.c) against the same edits as overrides.
foreach t : ['keys', 'lesson', 'bad_lessons', 'integer', 'edit']
  exe = executable('test_lesson_' + t, 'test_' + t + '.c',
    dependencies : [kickio_dep, cmocka_dep])
  test('lesson_' + t, exe, env : test_env, suite : 'lesson')
endforeach

test_ini = executable('test_lesson_ini', 'test_ini.c', dependencies : [kickcore_dep, cmocka_dep])
test('lesson_ini', test_ini, suite : 'lesson')
# kick's reader against libinih 55, whose dialect it keeps (ini.h), where
# libinih is installed (natively: .ci/debian-packages has it for this).
inih_dep = dependency('inih', required : false)
if inih_dep.found()
  test_ini_libinih = executable('test_lesson_ini_libinih', 'test_ini_libinih.c',
    dependencies : [kickcore_dep, inih_dep])
  test('lesson_ini_libinih', test_ini_libinih, suite : 'lesson', timeout : 120)
endif
