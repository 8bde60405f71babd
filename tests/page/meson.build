# The lesson page: its escaping and its writer in C (no browser needed), and
# the page itself in headless Chromium after a real `kick run` (test_page.py
# skips, exit 77, where Chromium is not installed).
test_html = executable('test_html', 'test_html.c', dependencies : [kickio_dep, cmocka_dep])
test('html', test_html, suite : 'page', timeout : 60)

test_page_writer = executable('test_page_writer', 'test_page_writer.c',
  dependencies : [kickio_dep, cmocka_dep])
test('page-writer', test_page_writer, env : test_env, suite : 'page', timeout : 60)

if kick_render_dep.length() > 0
  test('page-browser', import('python').find_installation(), args : [files('test_page.py')],
    env : test_env, suite : 'page', timeout : 300, depends : kick)
endif
