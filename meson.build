project('kick', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 1.0',
  default_options : ['c_std=c17', 'warning_level=2', 'buildtype=release',
                     'b_ndebug=if-release'])

cc = meson.get_compiler('c')
add_project_arguments('-D_POSIX_C_SOURCE=200809L', '-D_DEFAULT_SOURCE', language : 'c')
if get_option('fuzz')
  add_project_arguments('-fsanitize=fuzzer-no-link', language : 'c')
endif

m_dep = cc.find_library('m')
# The WebAssembly build (build/wasm, made by -Dlive=enabled through web/build.sh
# with the cross file web/emscripten.ini) compiles the same sources for
# wasm32. It has no threads: a page served without cross-origin isolation
# has no SharedArrayBuffer, so sweeps there run one shard per web worker.
web_target = host_machine.system() == 'emscripten'
thread_dep = web_target ? declare_dependency() : dependency('threads')
# Debian ships SUNDIALS with a CMake package file and no pkg-config file.
# SUNDIALS 6 only: version 7 removed the error-handler calls (CVodeSetErrHandlerFn,
# ERKStepSetErrHandlerFn) that sim/integrator.c uses for its messages.
sundials_version = ['>= 6.0', '< 7.0']
if web_target
  # web/build.sh describes its wasm32 SUNDIALS (the same modules) for
  # pkg-config: meson's CMake lookup cannot run CMake with emcc.
  sundials_dep = dependency('sundials', method : 'pkg-config', version : sundials_version)
else
  sundials_dep = dependency('SUNDIALS', method : 'cmake', version : sundials_version,
    modules : ['SUNDIALS::cvode', 'SUNDIALS::arkode', 'SUNDIALS::kinsol', 'SUNDIALS::nvecserial',
               'SUNDIALS::sunnonlinsolfixedpoint', 'SUNDIALS::sunlinsoldense',
               'SUNDIALS::sunmatrixdense'])
endif
nettle_dep = dependency('nettle') # SHA-256 of the lesson in summary.txt
lapacke_dep = dependency('lapacke', required : get_option('lapacke'))

conf = configuration_data()
conf.set_quoted('KICK_VERSION', meson.project_version())
conf.set_quoted('KICK_SOURCE_ROOT', meson.project_source_root())
conf.set10('KICK_HAVE_LAPACKE', lapacke_dep.found())
# the live panel's module, which kick run copies beside the lesson pages
# (io/page_live.c): the WebAssembly build's, made with -Dlive=enabled
conf.set_quoted('KICK_LIVE_BUNDLE', get_option('live').enabled() and host_machine.system() != 'emscripten'
                ? meson.project_build_root() / 'wasm' / 'web' / 'kick-live.js' : '')

core_src = []
inc = include_directories('src')
# kick_config.h (made below, at configure time, so it exists before anything
# compiles): the core reads KICK_HAVE_VIDEO from it for render.pictures.
config_inc = include_directories('.')

# kick.js, the command line for node (tests/live compares its outputs with
# kick's): the host's files as they are (NODERAWFS), memory that grows.
web_cli_link_args = ['-sNODERAWFS=1', '-sENVIRONMENT=node', '-sALLOW_MEMORY_GROWTH=1',
  '-sEXIT_RUNTIME=1']

# The core: model/, sim/, lesson/ and analysis/, one library that opens no
# file and knows no OpenGL or FFmpeg (tests/layers): a lesson comes in as
# text, results go out as structs.
subdir('src/model')
subdir('src/sim')
subdir('src/lesson')
subdir('src/analysis')
core_deps = [m_dep, thread_dep, sundials_dep, lapacke_dep]
kickcore = static_library('kickcore', core_src,
  include_directories : [inc, config_inc], dependencies : core_deps)
kickcore_dep = declare_dependency(link_with : kickcore,
  include_directories : [inc, config_inc], dependencies : core_deps)

# io/: every file kick reads and writes.
subdir('src/io')
kickio = static_library('kickio', io_src,
  include_directories : [inc, config_inc], dependencies : [kickcore_dep, nettle_dep])
kickio_dep = declare_dependency(link_with : kickio, dependencies : [kickcore_dep, nettle_dep])

subdir('src/cli')

# Rendering is optional at configure time so the core builds without GL.
render_src = []
render_deps = []
media_src = []
media_deps = []
have_video = false
have_isal = false
subdir('src/render')
subdir('src/media')
conf.set10('KICK_HAVE_RENDER', render_src.length() > 0)
conf.set10('KICK_HAVE_VIDEO', have_video)
conf.set10('KICK_HAVE_ISAL', have_isal)
configure_file(output : 'kick_config.h', configuration : conf)

kick_render_dep = []
if render_src.length() > 0
  kickmedia = static_library('kickmedia', media_src,
    include_directories : [inc, config_inc], dependencies : media_deps)
  kickmedia_dep = declare_dependency(link_with : kickmedia, include_directories : inc,
    dependencies : media_deps)
  kickrender = static_library('kickrender', render_src,
    include_directories : [inc, config_inc],
    dependencies : [kickmedia_dep, kickcore_dep] + render_deps)
  kick_render_dep = [declare_dependency(link_with : kickrender,
    include_directories : inc, dependencies : [kickmedia_dep] + render_deps)]
endif

# The figure layer is built whether or not the renderer is: it reaches it
# only through the table a command hands in (src/figure/meson.build).
subdir('src/figure')
kickfigure = static_library('kickfigure', figure_src,
  include_directories : [inc, config_inc], dependencies : [kickcore_dep])
kickfigure_dep = declare_dependency(link_with : kickfigure, dependencies : [kickcore_dep])

kickcli = static_library('kickcli', cli_src,
  include_directories : [inc, config_inc],
  dependencies : [kickfigure_dep, kickio_dep] + kick_render_dep)
kickcli_dep = declare_dependency(link_with : kickcli, include_directories : inc,
  dependencies : [kickfigure_dep, kickio_dep] + kick_render_dep)

# The program itself does not link the renderer: it loads kick-render.so,
# built beside it, when a command first draws (src/cli/render_gate.h), so
# `kick run --no-frames`, `kick check` and `kick keys` start without loading
# OSMesa, LLVM and FFmpeg (0.2 s of a 0.5 s run of 2000 strikes). Its cli
# files are compiled once more for that, with KICK_RENDER_DLOPEN; the kickcli
# library above, which the tests link, has the renderer linked in.
if render_src.length() > 0
  kick_render_module = shared_module('kick-render', link_whole : kickrender,
    link_with : [kickmedia, kickcore], dependencies : media_deps + render_deps,
    name_prefix : '')
  kick = executable('kick', cli_main + cli_src,
    include_directories : [inc, config_inc],
    dependencies : [kickfigure_dep, kickio_dep, cc.find_library('dl')],
    c_args : ['-DKICK_RENDER_DLOPEN=1'], link_depends : kick_render_module)
else
  kick = executable('kick', cli_main,
    include_directories : [inc, config_inc], dependencies : [kickcli_dep],
    link_args : web_target ? web_cli_link_args : [])
endif

# kick live: the WebAssembly build, made beside this one (web/meson.build).
if web_target or get_option('live').enabled()
  subdir('web')
endif

if get_option('tests')
  subdir('tests')
endif

# Research tools behind docs/findings.md (not tests, not installed).
if not web_target
  subdir('tools')
endif

# Static analysis over src/: `ninja -C build lint` (cppcheck, then clang-tidy
# with the checks in .clang-tidy); clean means no output and exit 0.
lint = find_program('.ci/lint')
run_target('lint', command : [lint, meson.project_source_root(), meson.project_build_root()])
