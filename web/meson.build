# web/: kick live, the WebAssembly build of kick's own sources (notes/web.md).
if web_target
  # This is build/wasm itself: the top level built the core and kick.js.
  # kick-live.js, the lesson page's module: cli/live.c's entry (a lesson's
  # text in, a run's files out, in emscripten's memory file system) and the
  # JavaScript API over it (live_api.js, window.kick). One file, the wasm
  # inside it (SINGLE_FILE): a page opened from file:// may load a script
  # but not fetch() a .wasm (notes/web.md). For pages, web workers and node.
  kick_live = executable('kick-live', files('../src/cli/live.c'),
    include_directories : [inc, config_inc], dependencies : [kickcli_dep],
    name_suffix : 'js', link_depends : files('live_api.js'),
    link_args : ['-sMODULARIZE=1', '-sEXPORT_NAME=KickLive', '-sSINGLE_FILE=1',
                 '-sENVIRONMENT=web,worker,node', '-sALLOW_MEMORY_GROWTH=1',
                 '-sFILESYSTEM=1', '--no-entry', '-O3', '-sINITIAL_MEMORY=67108864',
                 '-sEXPORTED_FUNCTIONS=[_kick_live_run,_kick_live_edit,_kick_live_messages]',
                 '-sEXPORTED_RUNTIME_METHODS=[ccall,FS,UTF8ToString]',
                 '--extern-post-js', meson.current_source_dir() / 'live_api.js'])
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
kick_live_js = web_dir / 'web' / 'kick-live.js'
