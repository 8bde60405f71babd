#!/usr/bin/env bash
# web/deps.sh CACHE - the libraries kick's WebAssembly build links (SUNDIALS,
# FreeType, nettle), built for wasm32 with Debian's emscripten from the Debian
# source packages of the very versions the native build uses.
#
# The versions are read from the installed -dev packages (dpkg), so the web
# build always has the native build's SUNDIALS 6.4.1+dfsg1-3, FreeType
# 2.12.1+dfsg-5+deb12u4 and nettle 3.8.1-2, with Debian's patches applied.
# The sources come through apt with a private list of deb-src entries
# (CACHE/apt), so the system's apt configuration is not touched; apt checks
# them against Debian's signed index. Each library is installed into
# CACHE/<source>-<version>-<key>/, where key hashes its recipes below and
# emcc's version: a second build, or a build from a fresh clone, finds it
# there and needs neither network nor compiler. Prints the three prefixes,
# one a line.
set -euo pipefail

export NODE_PATH=/usr/share/nodejs # emcc's JS optimizer needs Debian's acorn
# emcc is a Python program: run by Debian's python3 (its dependency), not by
# whatever python3 comes first on PATH (a pyenv shim costs 0.3-0.8 s a call,
# and nettle's configure calls emcc hundreds of times).
export EMSDK_PYTHON=/usr/bin/python3
# emscripten's sysroot is prebuilt in /usr/share/emscripten/cache: EM_CACHE
# must not point elsewhere, and no emscripten "ports" are used (they download).
unset EM_CACHE

log() { echo "web/deps: $*" >&2; }


# "sundials 6.4.1+dfsg1-3": the source package and version of an installed
# binary package.
source_of() {
  dpkg-query -W -f '${source:Package} ${source:Version}\n' "$1" 2>/dev/null || {
    log "$1 is not installed: the web build takes its version from the native one"
    exit 1; }
}

# The .dsc of SOURCE=VERSION in CACHE/src, fetched once.
fetch() {
  local name=$1 version=$2 dsc
  dsc="$cache/src/${name}_${version#*:}.dsc"
  [ -f "$dsc" ] && { echo "$dsc"; return; }
  local apt="$cache/apt"
  mkdir -p "$apt/lists/partial" "$apt/cache/archives/partial" "$apt/sources.list.d" "$cache/src"
  # deb-src twins of the system's Debian entries (same URI and suite).
  local suites="" uri codename
  codename=$(. /etc/os-release && echo "$VERSION_CODENAME")
  uri=$(cat /etc/apt/sources.list /etc/apt/sources.list.d/* 2>/dev/null |
        sed -nE 's/^URIs:[[:space:]]*//p; s/^deb[[:space:]]+(\[[^]]*\][[:space:]]+)?([^[:space:]]+).*/\2/p' |
        tr ' ' '\n' | grep -E '/debian(-security)?/?$' | sort -u)
  : >"$apt/sources.list.d/kick.sources"
  for u in $uri; do
    case $u in *security*) suites="$codename-security" ;; *) suites="$codename $codename-updates" ;; esac
    printf 'Types: deb-src\nURIs: %s\nSuites: %s\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n\n' \
      "$u" "$suites" >>"$apt/sources.list.d/kick.sources"
  done
  local o=(-o Dir::Etc::SourceList=/dev/null -o "Dir::Etc::SourceParts=$apt/sources.list.d"
           -o "Dir::State::Lists=$apt/lists" -o "Dir::Cache=$apt/cache"
           -o APT::Sandbox::User=root -qq)
  if [ ! -f "$apt/updated" ] || ! apt-get "${o[@]}" source --print-uris "$name=$version" >/dev/null 2>&1; then
    log "fetching Debian's source index (once)"
    apt-get "${o[@]}" update >&2 && touch "$apt/updated"
  fi
  log "fetching $name $version"
  (cd "$cache/src" && apt-get "${o[@]}" source --download-only "$name=$version" >&2) || {
    log "cannot fetch the source package $name=$version (apt-get source): the web build needs Debian's source archive once"
    exit 1; }
  echo "$dsc"
}

# Unpacks SOURCE=VERSION with Debian's patches into a fresh work folder.
unpack() {
  local dsc work=$3
  dsc=$(fetch "$1" "$2")
  rm -rf "$work"
  dpkg-source --no-check -x "$dsc" "$work" >/dev/null
}

# Configures, builds and installs the CMake project unpacked in WORK/src,
# static, with the project's own options ARGS.
cmake_build() {
  local prefix=$1 work=$2
  shift 2
  emcmake cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_INSTALL_LIBDIR=lib -DBUILD_SHARED_LIBS=OFF "$@" \
    >"$work/configure.log" 2>&1 || { tail -30 "$work/configure.log" >&2; return 1; }
  cmake --build "$work/build" -j "$jobs" >"$work/build.log" 2>&1 ||
    { tail -30 "$work/build.log" >&2; return 1; }
  cmake --install "$work/build" >"$work/install.log" 2>&1
}

build_sundials() {
  unpack "$3" "$4" "$2/src"
  # CMake's int64 size check returns nothing under emscripten: say it.
  cmake_build "$1" "$2" -DBUILD_STATIC_LIBS=ON \
    -DBUILD_CVODE=ON -DBUILD_ARKODE=ON -DBUILD_KINSOL=ON -DBUILD_CVODES=OFF \
    -DBUILD_IDA=OFF -DBUILD_IDAS=OFF -DBUILD_CPODES=OFF \
    -DENABLE_MPI=OFF -DENABLE_OPENMP=OFF -DENABLE_PTHREAD=OFF -DENABLE_LAPACK=OFF \
    -DENABLE_KLU=OFF -DBUILD_FORTRAN_MODULE_INTERFACE=OFF -DEXAMPLES_ENABLE_C=OFF \
    -DEXAMPLES_ENABLE_CXX=OFF -DEXAMPLES_INSTALL=OFF -DBUILD_BENCHMARKS=OFF \
    -DSUNDIALS_INDEX_SIZE=64 -DSUNDIALS_INDEX_TYPE=int64_t \
    -DHAVE_HAS_int64_t=TRUE -DHAS_int64_t=8
}

build_freetype() {
  unpack "$3" "$4" "$2/src"
  cmake_build "$1" "$2" -DFT_DISABLE_ZLIB=TRUE -DFT_DISABLE_BZIP2=TRUE -DFT_DISABLE_PNG=TRUE \
    -DFT_DISABLE_HARFBUZZ=TRUE -DFT_DISABLE_BROTLI=TRUE
}

build_nettle() {
  local prefix=$1 work=$2
  unpack "$3" "$4" "$work/src"
  # The tarball ships desdata.stamp but not the helper it stands for.
  rm -f "$work/src/desdata.stamp"
  (cd "$work/src" && emconfigure ./configure --prefix="$prefix" --libdir="$prefix/lib" \
     --host=wasm32-unknown-emscripten --disable-assembler --disable-public-key \
     --disable-shared --disable-documentation --disable-openssl --disable-gcov \
     CC_FOR_BUILD=gcc) >"$work/configure.log" 2>&1 || { tail -30 "$work/configure.log" >&2; return 1; }
  (cd "$work/src" && emmake make -j "$jobs" libnettle.a && emmake make install-static install-headers install-pkgconfig) \
    >"$work/build.log" 2>&1 || { tail -30 "$work/build.log" >&2; return 1; }
}

# One library: built once into CACHE/<source>-<version>-<key>.
library() {
  local pkg=$1 builder=$2 name version prefix key
  read -r name version <<<"$(source_of "$pkg")"
  # The key: how it is built (its recipe, the unpacking) and with what.
  key=$( { declare -f "$builder" unpack cmake_build; emcc --version | sed -n 1p; } |
        sha256sum | cut -c1-12)
  prefix="$cache/$name-${version#*:}-$key"
  if [ ! -f "$prefix/.done" ]; then
    log "building $name $version for wasm32 (once; cached in $prefix)"
    local t0=$SECONDS work="$cache/work/$name"
    rm -rf "$prefix"
    mkdir -p "$work"
    "$builder" "$prefix" "$work" "$name" "$version" || { log "building $name failed (logs in $work)"; exit 1; }
    echo "$name $version" >"$prefix/.done"
    rm -rf "$work"
    log "$name built in $((SECONDS - t0)) s"
  fi
  echo "$prefix"
}

# The work in a function, which bash reads whole before it runs it: a script
# edited while a build runs it cannot then run half of each version.
main() {
  cache=${1:?usage: web/deps.sh CACHE}
  mkdir -p "$cache"
  cache=$(cd "$cache" && pwd)
  jobs=$(nproc 2>/dev/null || echo 2)
  for tool in emcc emcmake emconfigure emmake cmake dpkg-source; do
    command -v "$tool" >/dev/null || {
      log "cannot find $tool: apt-get install emscripten cmake dpkg-dev"; exit 1; }
  done
  library libsundials-dev build_sundials
  library libfreetype-dev build_freetype
  library nettle-dev build_nettle
}
main "$@"
