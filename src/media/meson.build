# media: pictures and videos to files: the encoder threads (encode.c) that
# write PNG frames (png.c: libpng, ISA-L's igzip when found) and feed the
# video writer (video.c: FFmpeg's libraries). A library of its own, linked
# only into the renderer (kick-render.so), so a command that draws nothing
# never loads libpng or FFmpeg. Includes nothing of kick's but media/ and
# kick_config.h (tests/layers). Built when the renderer is (its frames are
# the input): appends to media_src and media_deps.
if render_src.length() > 0
  media_src += files('encode.c', 'png.c')
  media_deps += [png_dep, thread_dep, m_dep]
  # ISA-L's igzip compresses the PNG frames five times faster than zlib (png.h)
  isal_dep = dependency('libisal', required : get_option('isal'))
  if isal_dep.found()
    have_isal = true
    media_deps += isal_dep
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
    media_src += files('video.c')
    media_deps += video_deps
  endif
endif
