# tools: research programs, not tests: what docs/findings.md was found with,
# built as build/tools/NAME (the walkers they were run on are the lessons
# beside them).
#   search_gaits   multi-start gait search over a grid of settings
#   continue_gait  follows a run's period-one gait along one setting
search_gaits = executable('search_gaits', 'search_gaits.c', dependencies : [kickio_dep])
continue_gait = executable('continue_gait', 'continue_gait.c', dependencies : [kickio_dep])
