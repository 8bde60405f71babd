#!/bin/sh
# check_includes.sh SOURCE_ROOT - every file under src/ includes only kick
# headers of its own folder or of the folders below it in the pipeline
# (docs/design.md, "The layers"). This is the one place the rule is
# written; each src/FOLDER/meson.build says in its first comment what the
# folder owns and may include.
#
#   model < sim < lesson < analysis < media < render < figure < io < cli
#
# model/ is the lowest: the physics and its own parameter types
# (model/params.h); sim/ integrates it, taking every setting of a run as
# struct kick_params (sim/params.h), which the parser (lesson/) fills; so
# neither includes anything of the parser, and the equations and the
# integrator read and build without it. sim/ carries the [render] settings
# but reads none of them (the frame clock is the caller's: lesson.h).
# figure/ turns analysis results into render's plain descriptions (the
# pictures that combine the two), so that neither cli/ nor render/ does.
# media/ (the PNG and video writers and their encoder threads, linked only
# into the renderer) includes nothing of kick's but media/.
# Exceptions: render draws from plain descriptions, so it may not include
# analysis/ (src/render/render.h says why), but it may include io/paths.h
# (output names, a header that includes nothing).
# Any layer may include the generated kick_config.h (what the build has).
#
# Within a folder, its files' includes form no circle: a file X.c and its
# header X.h are one part X, which uses part Y when either includes Y.h,
# and no part uses itself through others (so render.c may use the scene,
# but the scene not render.h, and plot.c, below the scene, not render.h).
# A table of kinds with one file each (model/drive_*.c, render/picture_*.c)
# keeps to it by declaring its rows in the table's header, as drive.h does.
# One circle is known and allowed until its types move:
# analysis/measures <-> analysis/sweep (the measures read struct
# kick_sweep_cell, the cell holds the measures' enum).
# Prints every include that breaks a rule and exits 1 if there was one.
root=${1:-.}
order="model sim lesson analysis media render figure io cli"
allowed_circles="analysis/measures analysis/sweep"
status=0
edges=$(mktemp) || exit 1
trap 'rm -f "$edges"' EXIT
# rank NAME: sets r to NAME's place in the order (0 lowest), -1 when not a layer
rank() { r=-1; i=0; for l in $order; do [ "$l" = "$1" ] && r=$i; i=$((i + 1)); done; }
for dir in "$root"/src/*/; do
  layer=${dir%/}; layer=${layer##*/}
  rank "$layer"; mine=$r
  if [ "$mine" -lt 0 ]; then
    echo "src/$layer/: not a layer of the pipeline ($order): add it to the order here"
    status=1
    continue
  fi
  for f in "$dir"*.c "$dir"*.h; do
    [ -e "$f" ] || continue
    hits=$(grep -n '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$f")
    [ -n "$hits" ] || continue
    while IFS= read -r hit; do
      line=${hit%%:*}
      inc=${hit#*\"}; inc=${inc%%\"*}
      case "$inc" in
        */*) to=${inc%%/*} ;;
        kick_config.h) continue ;;
        *) to=$layer ;; # a header beside the file
      esac
      [ "$layer" = render ] && [ "$inc" = io/paths.h ] && continue
      if [ "$layer" = media ] && [ "$to" != media ]; then
        echo "src/$layer/${f##*/}:$line: includes $inc: media/ is linked only into the renderer and includes nothing of kick's but media/"
        status=1
        continue
      fi
      if [ "$to" = "$layer" ]; then # a part of this folder: for the circles below
        part=${f##*/}; part=${part%.*}; used=${inc##*/}; used=${used%.h}
        [ "$part" = "$used" ] || echo "$layer/$part $layer/$used" >>"$edges"
      fi
      if [ "$layer" = render ] && [ "$to" = analysis ]; then
        echo "src/$layer/${f##*/}:$line: includes $inc: render draws from plain descriptions and includes nothing of analysis"
        status=1
        continue
      fi
      rank "$to"; theirs=$r
      if [ "$theirs" -lt 0 ] || [ "$theirs" -gt "$mine" ]; then
        echo "src/$layer/${f##*/}:$line: includes $inc: $layer may include only $(echo "$order" | cut -d' ' -f1-$((mine + 1)))"
        status=1
      fi
    done <<EOF_HITS
$hits
EOF_HITS
  done
done
# Circles among a folder's parts: a depth-first walk from each part prints
# every circle it closes, but one whose parts are all allowed.
circles=$(awk -v allowed="$allowed_circles" '
  { use[$1] = use[$1] " " $2; part[$1]; part[$2] }
  function walk(u,   n, a, i, v, j, s, ok) {
    state[u] = 1; path[++depth] = u
    n = split(use[u], a, " ")
    for (i = 1; i <= n; i++) {
      v = a[i]
      if (state[v] == 1) {
        s = v; ok = index(" " allowed " ", " " v " ") > 0
        for (j = depth; j >= 1 && path[j] != v; j--) {
          s = path[j] " -> " s; ok = ok && index(" " allowed " ", " " path[j] " ") > 0
        }
        if (!ok) print v " -> " s
      } else if (!state[v]) walk(v)
    }
    depth--; state[u] = 2
  }
  END { for (u in part) if (!state[u]) walk(u) }' "$edges")
if [ -n "$circles" ]; then
  echo "$circles" | sed 's#^#src/: a circle of includes: #; s#$# (move what both need into a header below them)#'
  status=1
fi
# The simulator reads no picture setting: no code of src/sim/*.c says
# render.X (sim/params.h defines them, for the layers above).
hits=$(grep -n 'render\.[a-z_]' "$root"/src/sim/*.c | grep -v '^[^:]*:[0-9]*:[[:space:]]*\(/\*\|\*\)')
if [ -n "$hits" ]; then
  echo "$hits" | sed "s#^$root/##; s#\$#: sim/ reads a [render] setting: the caller hands the frame clock in (kick_sim_options)#"
  status=1
fi
exit $status
