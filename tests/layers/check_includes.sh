#!/bin/sh
# check_includes.sh SOURCE_ROOT - every file under src/ includes only kick
# headers of its own folder or of the folders below it (docs/design.md,
# "The layers"). This is the one place the rules are written; each
# src/FOLDER/meson.build says in its first comment what the folder owns.
#
#   model < sim < lesson < analysis < io < media < render < figure < cli
#
# model/ is the lowest: the physics and its own parameter types
# (model/params.h); sim/ integrates it, taking every setting of a run as
# struct kick_params (sim/params.h), which the parser (lesson/) fills; so
# neither includes anything of the parser, and the equations and the
# integrator read and build without it. sim/ carries the [render] settings
# but reads none of them (the frame clock is the caller's: lesson.h).
# model/ to analysis/ are the core, one library; io/ does its files.
# figure/ turns analysis results into render's plain descriptions (the
# pictures that combine the two), so that neither cli/ nor render/ does.
#
# Besides the order:
# - media/ (the PNG and video writers and their encoder threads, linked
#   only into the renderer) includes nothing of kick's but media/;
# - render/ draws from plain descriptions, so it includes nothing of
#   analysis/ (src/render/render.h says why), and of io/ only paths.h
#   (output names, a header that includes nothing: the rest of io/ includes
#   analysis/);
# - the core opens no file and includes no GL, video or image header (the
#   check after the includes);
# - render/ reaches the platform's GL only through gl_context.h: its
#   backends (render/gl_<platform>.c, OSMesa's gl_osmesa.c) alone include a
#   platform's header (GL/osmesa.h, EGL, emscripten) or call it, and only
#   gl.c and the backends include GL's own headers;
# - any layer may include the generated kick_config.h (what the build has).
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
order="model sim lesson analysis io media render figure cli"
allowed_circles="analysis/measures analysis/sweep"
status=0
edges=$(mktemp) || exit 1
trap 'rm -f "$edges"' EXIT
# rank NAME: sets r to NAME's place in the order (0 lowest), -1 when not a layer
rank() { r=-1; i=0; for l in $order; do [ "$l" = "$1" ] && r=$i; i=$((i + 1)); done; }
# broken FILE LINE INCLUDE WHY: reports one include that breaks a rule
broken() { echo "src/$layer/${1##*/}:$2: includes $3: $4"; status=1; }
for dir in "$root"/src/*/; do
  layer=${dir%/}; layer=${layer##*/}
  rank "$layer"; mine=$r
  if [ "$mine" -lt 0 ]; then
    echo "src/$layer/: not a layer ($order): add it to the order here"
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
      if [ "$layer" = media ] && [ "$to" != media ]; then
        broken "$f" "$line" "$inc" "media/ is linked only into the renderer and includes nothing of kick's but media/"
        continue
      fi
      if [ "$to" = "$layer" ]; then # a part of this folder: for the circles below
        part=${f##*/}; part=${part%.*}; used=${inc##*/}; used=${used%.h}
        [ "$part" = "$used" ] || echo "$layer/$part $layer/$used" >>"$edges"
      fi
      if [ "$layer" = render ] && [ "$to" = analysis ]; then
        broken "$f" "$line" "$inc" "render draws from plain descriptions and includes nothing of analysis"
        continue
      fi
      if [ "$layer" = render ] && [ "$to" = io ] && [ "$inc" != io/paths.h ]; then
        broken "$f" "$line" "$inc" "of io/, render includes only io/paths.h (the rest of io/ includes analysis/)"
        continue
      fi
      rank "$to"; theirs=$r
      if [ "$theirs" -lt 0 ] || [ "$theirs" -gt "$mine" ]; then
        broken "$f" "$line" "$inc" "$layer may include only $(echo "$order" | cut -d' ' -f1-$((mine + 1)))"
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
# The core (model/ to analysis/) builds for a second target, the browser:
# it opens no file and touches no file system (io/ does: a lesson comes in
# as text, results go out as structs or onto a stream the caller opened),
# and knows no OpenGL, OSMesa, FFmpeg, libpng or FreeType.
core="model sim lesson analysis"
for l in $core; do
  for f in "$root"/src/$l/*.c "$root"/src/$l/*.h; do
    [ -e "$f" ] || continue
    grep -n '^[[:space:]]*#[[:space:]]*include[[:space:]]*<' "$f" \
      | grep -E '<(sys/stat|fcntl|dirent|dlfcn|png|zlib|ft2build)\.h>|<(GL|EGL|GLES[23]?|fontconfig|freetype|isa-l|libav[a-z]*|libswscale)/' \
      | while IFS= read -r hit; do
          echo "src/$l/${f##*/}:${hit%%:*}: includes ${hit#*#include }: the core includes no file-system, GL, video or image header (io/, render/ and media/ do)"
        done | grep . && status=1
    grep -nE '(^|[^a-z_.>])(fopen|freopen|fdopen|tmpfile|open|openat|creat|stat|fstat|lstat|access|mkdir|rmdir|unlink|remove|rename|opendir|readdir|realpath|chdir|getcwd|dlopen)[[:space:]]*\(' "$f" \
      | grep -v '^[0-9]*:[[:space:]]*\(/\*\|\*\)' \
      | while IFS= read -r hit; do
          echo "src/$l/${f##*/}:${hit%%:*}: calls the file system ($(echo "${hit#*:}" | sed 's/^[[:space:]]*//' | cut -c1-60)): the core opens no file; io/ does (io/lesson_file.c reads lesson files)"
        done | grep . && status=1
  done
done
# The renderer reaches GL through one context interface (render/gl_context.h):
# a platform is one backend file, gl_<platform>.c, which alone includes the
# platform's header or calls it; GL itself only gl.c and the backends see.
for f in "$root"/src/render/*.c "$root"/src/render/*.h; do
  [ -e "$f" ] || continue
  name=${f##*/}
  case "$name" in gl_*.c) continue ;; esac
  grep -nE '^[[:space:]]*#[[:space:]]*include[[:space:]]*<(GL/osmesa|EGL/|emscripten)' "$f" \
    | while IFS= read -r hit; do
        echo "src/render/$name:${hit%%:*}: includes ${hit#*#include }: only a GL context backend (render/gl_<platform>.c, see gl_context.h) includes a platform's header"
      done | grep . && status=1
  grep -nE '(OSMesa|emscripten_webgl|eglCreate|eglMake)[A-Za-z_]*[[:space:]]*\(' "$f" \
    | grep -v '^[0-9]*:[[:space:]]*\(/\*\|\*\( \|/\|$\)\)' \
    | while IFS= read -r hit; do
        echo "src/render/$name:${hit%%:*}: calls the platform ($(echo "${hit#*:}" | sed 's/^[[:space:]]*//' | cut -c1-60)): only a GL context backend (render/gl_<platform>.c) does; gl.c asks gl_context.h"
      done | grep . && status=1
  [ "$name" = gl.c ] && continue
  grep -nE '^[[:space:]]*#[[:space:]]*include[[:space:]]*<(GL|GLES[23]?)/' "$f" \
    | while IFS= read -r hit; do
        echo "src/render/$name:${hit%%:*}: includes ${hit#*#include }: only gl.c and the context backends include GL's headers (draw through gl.h)"
      done | grep . && status=1
done
# The simulator reads no picture setting: no code of src/sim/*.c says
# render.X (sim/params.h defines them, for the layers above).
hits=$(grep -n 'render\.[a-z_]' "$root"/src/sim/*.c | grep -v '^[^:]*:[0-9]*:[[:space:]]*\(/\*\|\*\)')
if [ -n "$hits" ]; then
  echo "$hits" | sed "s#^$root/##; s#\$#: sim/ reads a [render] setting: the caller hands the frame clock in (kick_sim_options)#"
  status=1
fi
exit $status
