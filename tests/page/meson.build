# The lesson page: its escaping and its writer in C (no browser needed).
test_html = executable('test_html', 'test_html.c', dependencies : [kickcore_dep, cmocka_dep])
test('html', test_html, suite : 'page', timeout : 60)

test_page_writer = executable('test_page_writer', 'test_page_writer.c',
  dependencies : [kickcore_dep, cmocka_dep])
test('page-writer', test_page_writer, env : test_env, suite : 'page', timeout : 60)
