# io: every output path (paths.c), atomic output folders, the CSV and summary
# writers, the PNG writer. May include lesson/ up to render/ and io/
# (tests/layers); io/png.h, io/video.h and io/paths.h are also used by render.
core_src += files('digest.c', 'fastfmt.c', 'outdir.c', 'paths.c', 'results.c', 'sweep_files.c')
