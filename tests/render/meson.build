# Render tests: pixels, files and determinism, headless through OSMesa.
if kick_render_dep.length() > 0
  render_synth = static_library('render_synth', 'synth.c',
    dependencies : [kickcore_dep])
  render_test_deps = [kickio_dep, cmocka_dep] + kick_render_dep

  test_render = executable('test_render', 'test_render.c',
    link_with : render_synth, dependencies : render_test_deps)
  test('render', test_render, env : test_env, suite : 'render', timeout : 300)

  render_demo = executable('render_demo', 'demo.c',
    link_with : render_synth, dependencies : [kickcore_dep] + kick_render_dep)
endif

if kick_render_dep.length() > 0
  bench_slide = executable('bench_slide', 'bench_slide.c',
    link_with : render_synth, dependencies : [kickcore_dep] + kick_render_dep)
  benchmark('slide', bench_slide, env : test_env, suite : 'render', timeout : 600)
endif

# sweep.png from hand-made sweep results.
if kick_render_dep.length() > 0
  test_sweep_plot = executable('test_sweep_plot', 'test_sweep_plot.c',
    dependencies : render_test_deps + [kickcli_dep])
  test('sweep_plot', test_sweep_plot, env : test_env, suite : 'render', timeout : 300)
endif

# Slide videos from the renderer against PNG frames + the ffmpeg command line.
if kick_render_dep.length() > 0 and have_video
  bench_video = executable('bench_video', 'bench_video.c',
    link_with : render_synth, dependencies : [kickcore_dep] + kick_render_dep)
  benchmark('video', bench_video, env : test_env, suite : 'render', timeout : 600)
endif

# slide.mp4, .webm and .gif decoded again with libavformat/libavcodec.
if kick_render_dep.length() > 0 and have_video
  test_video = executable('test_video', 'test_video.c',
    link_with : render_synth, dependencies : render_test_deps)
  test('video', test_video, env : test_env, suite : 'render', timeout : 300)
endif

# fixpoint.png from hand-made gaits and from kick fixpoint's description.
if kick_render_dep.length() > 0
  test_fixpoint_plot = executable('test_fixpoint_plot', 'test_fixpoint_plot.c',
    dependencies : render_test_deps + [kickcli_dep])
  test('fixpoint_plot', test_fixpoint_plot, env : test_env, suite : 'render', timeout : 300)
endif
