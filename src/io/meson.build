core_src += files('html.c', 'outdir.c', 'results.c')
