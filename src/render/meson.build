# render: pictures from trajectories and plain figure descriptions (OSMesa,
# FreeType). May include every layer below it but analysis/, and of io/ only
# paths.h (tests/layers; render.h says why); its frames go to files through
# media/.
# Rendering (OSMesa, FreeType, fontconfig, and libpng for media/) appends to
# render_src and render_deps only when every library is found, so the core
# builds without GL.
osmesa_dep = dependency('osmesa', required : get_option('render'))
png_dep = dependency('libpng', required : get_option('render'))
freetype_dep = dependency('freetype2', required : get_option('render'))
fontconfig_dep = dependency('fontconfig', required : get_option('render'))

if osmesa_dep.found() and png_dep.found() and freetype_dep.found() and fontconfig_dep.found()
  render_src += files(
    'canvas.c',
    'curve.c',
    'fixpoint_plot.c',
    'gl.c',
    # The GL context: one backend file per platform (gl_context.h says what
    # it implements); the browser's build takes gl_webgl.c instead.
    'gl_osmesa.c',
    'module.c',
    'picture.c',
    'picture_angles.c',
    'picture_energy.c',
    'picture_phase.c',
    'picture_poster.c',
    'picture_slide.c',
    'picture_walker.c',
    'plot.c',
    'render.c',
    'scene.c',
    'sweep_axes.c',
    'sweep_bars.c',
    'sweep_bifurcation.c',
    'sweep_heatmap.c',
    'sweep_line.c',
    'sweep_plot.c',
    'text.c',
    'theme.c',
    'walker.c',
  )
  render_deps += [osmesa_dep, freetype_dep, fontconfig_dep, thread_dep, m_dep]
endif
