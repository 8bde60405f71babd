# cli: the commands (one file each) and main.c, which only dispatches; on
# top, so it may include every layer (tests/layers). Built into the library
# kickcli (tests call the commands in-process) and the kick executable.
cli_src = files('check.c', 'common.c', 'fixpoint.c', 'keys.c', 'live.c', 'render_gate.c', 'run.c',
  'sweep.c')
cli_main = files('main.c')
