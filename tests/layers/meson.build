# Layering: what each folder of src/ may include. The rule is written once,
# in check_includes.sh.
test('layers', find_program('check_includes.sh'), args : [meson.project_source_root()],
  suite : 'layers')
