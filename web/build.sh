#!/usr/bin/env bash
# web/build.sh SOURCE_ROOT WASM_BUILD CACHE WERROR STAMP - brings kick's
# WebAssembly build up to date; the native build runs it on every ninja when
# configured with -Dlive=enabled (web/meson.build).
#   1. the wasm32 libraries from Debian's sources (web/deps.sh), once: they
#      are kept in CACHE (default ~/.cache/kick-web), outside the build
#      folder, so a new build folder or clone reuses them;
#   2. WASM_BUILD configured as a cross build with web/emscripten.ini and
#      WASM_BUILD-deps.ini (written here: where the libraries are), once;
#   3. ninja in WASM_BUILD, which does nothing when nothing changed.
set -euo pipefail

# Writes TEXT into FILE unless FILE holds it already (so its time stays).
put() {
  [ "$(cat "$1" 2>/dev/null)" = "$2" ] || printf '%s\n' "$2" >"$1"
}

# The work in a function, which bash reads whole before it runs it: a script
# edited while a build runs it cannot then run half of each version.
main() {
  local src=$1 build=$2 cache=${3:-${XDG_CACHE_HOME:-$HOME/.cache}/kick-web} werror=$4 stamp=$5
  local prefixes sundials freetype nettle version deps want
  prefixes=$("$src/web/deps.sh" "$cache")
  read -r -d '' sundials freetype nettle <<<"$prefixes" || true

  # SUNDIALS installs CMake files only, and meson's CMake lookup cannot run
  # CMake with emcc as a cross compiler: the modules kick links (meson.build's
  # list) are described for pkg-config instead, with SUNDIALS' own version.
  mkdir -p "$build-pkgconfig"
  version=$(sed -nE 's/^#define SUNDIALS_VERSION "([0-9.]+)"/\1/p' \
            "$sundials/include/sundials/sundials_config.h")
  put "$build-pkgconfig/sundials.pc" "$(printf '%s\n' "prefix=$sundials" \
    'Name: SUNDIALS' 'Description: SUNDIALS for wasm32, built by web/deps.sh' \
    "Version: $version" \
    "Libs: -L$sundials/lib -lsundials_cvode -lsundials_arkode -lsundials_kinsol -lsundials_nvecserial -lsundials_sunnonlinsolfixedpoint -lsundials_sunnonlinsolnewton -lsundials_sunlinsoldense -lsundials_sunmatrixdense -lsundials_generic" \
    "Cflags: -I$sundials/include")"

  deps="$build-deps.ini"
  want=$(printf '%s\n' '# written by web/build.sh: the wasm32 libraries it built (web/deps.sh)' \
    '[properties]' \
    "pkg_config_libdir = ['$build-pkgconfig', '$nettle/lib/pkgconfig', '$freetype/lib/pkgconfig']")
  if [ "$(cat "$deps" 2>/dev/null)" != "$want" ]; then
    put "$deps" "$want"
    rm -rf "$build" # other libraries: configure anew
  fi
  if [ ! -f "$build/build.ninja" ]; then
    meson setup "$build" "$src" --cross-file "$src/web/emscripten.ini" --cross-file "$deps" \
      -Dbuildtype=release -Dwerror="$werror" -Drender=disabled -Dvideo=disabled \
      -Disal=disabled -Dlapacke=disabled -Dtests=false -Dlive=disabled >"$build.setup.log" 2>&1 || {
      cat "$build.setup.log"; echo "web/build.sh: configuring the WebAssembly build failed"; exit 1; }
  fi
  ninja -C "$build"
  touch "$stamp"
}
main "$@"
