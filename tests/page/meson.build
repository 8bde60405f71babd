# The lesson page: its escaping and its writer in C (no browser needed).
test_html = executable('test_html', 'test_html.c', dependencies : [kickcore_dep, cmocka_dep])
test('html', test_html, suite : 'page', timeout : 60)
