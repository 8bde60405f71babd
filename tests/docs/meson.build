# The documentation holds together: the README is a front door (at most 200
# lines, a link to every file of docs/), every link and every repository path a
# document names exists, and every section a comment cites is there.
test('docs', import('python').find_installation(), args : [files('check_docs.py'),
  meson.project_source_root()], suite : 'docs')
