# Layering: what each folder of src/ may include.
render_includes = find_program('render_includes.sh')
test('render_includes_no_analysis', render_includes, args : [meson.project_source_root()],
  suite : 'layers')
