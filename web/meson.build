# web/: kick live, the WebAssembly build of kick's own sources (notes/web.md).
if web_target
  # This is build/wasm itself: the top level built the core and kick.js.
  subdir_done()
endif

# The native build with -Dlive=enabled: build/wasm is a build of its own for
# another machine (wasm32), so meson cannot hold it as targets of this one.
# web/build.sh brings it up to date every time ninja runs: the libraries
# (web/deps.sh, cached), the cross build's setup once, then its ninja, which
# does nothing when nothing changed.
if not find_program('emcc', required : false).found()
  error('-Dlive=enabled needs emscripten: apt-get install emscripten')
endif
web_dir = meson.project_build_root() / 'wasm'
web_build = custom_target('web',
  output : 'web.stamp',
  command : [find_program('build.sh'), meson.project_source_root(), web_dir,
             get_option('web_cache'), get_option('werror') ? 'true' : 'false', '@OUTPUT@'],
  build_always_stale : true, build_by_default : true, console : true)
kick_js = web_dir / 'kick.js'
