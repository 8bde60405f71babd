#!/bin/sh
# musl_math.sh LIBC_A OUT.so - musl's maths functions (from Debian's musl-dev)
# as a shared library, so that the native kick can run with the maths
# library the WebAssembly build has (emscripten's libc is musl), through
# LD_PRELOAD (same_numbers.py). The functions are those kick and SUNDIALS
# call whose results are not exact by definition (sin, cos, pow, exp, ...),
# with what they need; fabs, floor and sqrt stay glibc's (exact in both).
set -eu
libc=$1 out=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
ar x "$libc" __cos.lo __sin.lo __tan.lo __rem_pio2.lo __rem_pio2_large.lo \
  __math_divzero.lo __math_invalid.lo __math_oflow.lo __math_uflow.lo __math_xflow.lo \
  sin.lo cos.lo sincos.lo tan.lo asin.lo acos.lo atan.lo atan2.lo exp.lo exp_data.lo \
  log.lo log_data.lo log10.lo pow.lo pow_data.lo hypot.lo fmod.lo remainder.lo remquo.lo \
  round.lo scalbn.lo
cd - >/dev/null
cc -shared -o "$out" "$tmp"/*.lo
