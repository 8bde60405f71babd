#!/bin/sh
# render_includes.sh SRC: render/ draws from plain descriptions and may
# include lesson params, sim/trajectory.h and io/png, never analysis/ or
# cli/ (src/render/render.h says why). Fails naming each include found.
src=${1:?usage: render_includes.sh SOURCE_ROOT}
found=$(grep -nE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"(analysis|cli)/' \
  "$src"/src/render/*.c "$src"/src/render/*.h)
if [ -n "$found" ]; then
  echo "render/ must not include analysis/ or cli/ headers:"
  echo "$found"
  exit 1
fi
ls "$src"/src/render/*.c >/dev/null || exit 1
echo "render/ includes nothing from analysis/ or cli/"
