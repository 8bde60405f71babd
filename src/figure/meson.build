# figure: the pictures that combine analysis and drawing (sweep.png,
# fixpoint.png): a result of analysis/ turned into render's plain figure
# description, gait searches and all, and drawn through the renderer's table
# (render/module.h) that the command hands in. Calls nothing of render
# directly, so it builds, and the kick program links it, without the
# renderer. May include every layer below it (tests/layers).
figure_src = files('fixpoint_figure.c', 'sweep_figure.c')
