# render: pictures from trajectories and plain figure descriptions (OSMesa,
# FreeType). May include lesson/, model/, sim/ and render/ (not analysis/),
# and io/png.h, io/video.h and io/paths.h (tests/layers; render.h says why).
# Rendering (OSMesa, FreeType, fontconfig, libpng) appends to render_src and
# render_deps only when every library is found, so the core builds without GL.
osmesa_dep = dependency('osmesa', required : get_option('render'))
png_dep = dependency('libpng', required : get_option('render'))
freetype_dep = dependency('freetype2', required : get_option('render'))
fontconfig_dep = dependency('fontconfig', required : get_option('render'))

if osmesa_dep.found() and png_dep.found() and freetype_dep.found() and fontconfig_dep.found()
  render_src += files(
    '../io/png.c',
    'canvas.c',
    'encode.c',
    'fixpoint_plot.c',
    'gl.c',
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
    'sweep_plot.c',
    'text.c',
    'theme.c',
    'walker.c',
  )
  render_deps += [osmesa_dep, png_dep, freetype_dep, fontconfig_dep, thread_dep, m_dep]
  # ISA-L's igzip compresses the PNG frames five times faster than zlib (io/png.h)
  isal_dep = dependency('libisal', required : get_option('isal'))
  if isal_dep.found()
    have_isal = true
    render_deps += isal_dep
  endif
endif

# Video (FFmpeg's libraries) rides on the renderer: its frames are the input.
if get_option('video').enabled() and render_src.length() == 0
  error('-Dvideo=enabled needs the renderer (OSMesa, libpng, FreeType, fontconfig)')
endif
if render_src.length() > 0
  video_deps = []
  foreach lib : ['libavcodec', 'libavformat', 'libswscale', 'libavutil']
    d = dependency(lib, required : get_option('video'))
    if d.found()
      video_deps += d
    endif
  endforeach
  if video_deps.length() == 4
    have_video = true
    render_src += files('../io/video.c')
    render_deps += video_deps
  endif
endif
