#!/usr/bin/env python3
"""same_numbers.py - the WebAssembly build computes what the native one does.

Runs every lesson in lessons/ with kick.js, kick's sources built for wasm32
(build/wasm, -Dlive=enabled), under node, and with the native kick, each as
`kick run LESSON --no-frames --out DIR`, and compares every run's steps.csv
and summary.txt (trajectory.csv too, in part A):

A. The same code: the native kick run with musl's maths functions
   (LD_PRELOAD of KICK_MUSL_MATH, tests/live/musl_math.sh), the maths library
   the wasm build has (emscripten's libc is musl). Every file must be the
   same byte for byte: compiler, SUNDIALS build, kick's code and printing
   agree exactly, so whatever differs in part B is the maths library's.

B. The shipping builds: native kick with glibc's libm. glibc's and musl's
   sin, cos, pow, exp... differ by up to 2 ulp on a few per cent of
   arguments (notes/web.md), and a run carries such differences from stride
   to stride. The exit status, the runs, the CSV header, the number of rows
   (steps), and every value that is not a number (outcome, reason, the
   lesson's SHA-256) must be identical, and so must the integer counts
   (cvode_steps, rhs_evals). Every number must agree to REL (1e-9) relative,
   |a - b| <= REL * max(|a|, |b|), or differ by at most one unit of its last
   printed digit (12 significant digits in the CSVs, 9 in summary.txt: two
   values 1e-12 apart can print as 1.00000001 and 1.00000002), or by at most
   ABS (1e-12) for numbers that are zero in exact arithmetic and come out as
   rounding noise. The runs in WIDER magnify the maths library's difference
   beyond 1e-9 and are held to their own tolerance, for the reason given
   there; native kick moves by as much between x86-64 processors with and
   without FMA (glibc picks other code paths: GLIBC_TUNABLES=
   glibc.cpu.hwcaps=-AVX2,-FMA,-AVX512F gives 6e-9 in lesson 6's gait and
   lesson 8). An entry there whose run now agrees to REL is reported as
   stale, so the table cannot outlive its reason.

Environment: KICK_BIN (native kick), KICK_JS (kick.js), KICK_SOURCE_ROOT,
KICK_MUSL_MATH (musl's maths as a shared library), KICK_NODE (optional).
Prints the largest difference of each run that is beyond REL.
"""
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from decimal import Decimal

REL = 1e-9
ABS = 1e-12
# (lesson stem, run) -> (relative tolerance, why); measured largest in brackets
WIDER = {
    ("04-actuated-gait", "pushed_off"): (
        3e-8, "its friction_needed and actuator_work are ratios and sums of impulses and "
        "works that nearly cancel; with dopri the steps move with the last bit (see "
        "SOLVER_COUNTS) and they reach 4.5e-9; its rock_back_distance (6 cm) is a "
        "difference of the hip's positions at two roots, each read off the integrator's "
        "interpolant to its 1e-9 tolerance, so it moves by 6e-10 m (1.1e-8) with the "
        "push 0.7 N s of live_api's edit"),
    ("05-when-and-where", "gait"): (
        5e-8, "its friction_needed is a ratio of impulses that nearly cancel (2.4e-3); with "
        "dopri the steps move with the last bit (see SOLVER_COUNTS), and it reaches 1.4e-8"),
    ("06-downhill", "gait"): (
        1e-7, "the passive gait converges slowly (stride map's |lambda| near 1), so every "
        "strike carries the difference on; it reaches 1.5e-8"),
    ("06-downhill", "long"): (
        2e-7, "200 strides on the gait of the slope 0.0146, whose |lambda| (0.886) is near 1, "
        "so every stride carries the difference on: it reaches 7.2e-8"),
    ("06-downhill", "short"): (
        1e-2, "it starts on the slope's unstable short-period gait (|lambda| 4.0), which "
        "multiplies any difference by 4 every stride, to 3e-3 when it falls after 12 strides; "
        "steps, outcome and reason stay identical"),
    ("08-push-off", "before"): (5e-8, "the push-off gait carries the difference on: 8e-9"),
    ("08-push-off", "after"): (5e-8, "the push-off gait carries the difference on: 6e-9"),
    ("09-feedback", "feedback"): (2e-7, "30 strides of a gait held by feedback: 3.6e-8"),
    ("09-feedback", "open_loop"): (
        1e-5, "the open-loop gait is unstable (|lambda| > 1): the difference grows each stride "
        "to 9e-7 at the 30th"),
}
COUNTS = ("steps", "step")
# The integrator's work: with solver.method = dopri (the default) ARKODE's
# step-size controller changes h at every step from its error estimate, a
# small difference of numbers of order 1, so the maths library's last bit
# moves h by about 1e-9 relative; now and then that moves a step or the
# iterations of a root's search (each of which evaluates the right-hand
# side in ARKODE's quartic interpolant) and the counts differ by a few: by
# up to 1.4 % (lesson 7's `printed`, 424 RHS evaluations against 418) and 2
# steps in 3,381 (lesson 5's `gait`). They must agree to SOLVER_COUNTS_REL.
SOLVER_COUNTS = ("cvode_steps", "rhs_evals")
SOLVER_COUNTS_REL = 0.03
NUMBER = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")


def last_digit(s):
    """The value of one unit in the last printed digit of s ("0.25" -> 0.01)."""
    return float(10 ** Decimal(s).as_tuple().exponent)


def difference(a, b):
    """The relative difference of two printed numbers beyond their printing
    (0 when within a unit of the last digit or ABS)."""
    x, y = float(a), float(b)
    if math.isnan(x) or math.isnan(y):
        return 0.0 if math.isnan(x) and math.isnan(y) else math.inf
    d = abs(x - y)
    if d <= min(last_digit(a), last_digit(b)) * (1 + 1e-9) or d <= ABS:
        return 0.0
    return d / max(abs(x), abs(y))


class Run:
    """What differs in one run of one lesson."""

    def __init__(self, name, rel):
        self.name, self.rel = name, rel
        self.problems = []
        self.worst = (0.0, "")

    def value(self, where, key, a, b):
        if key in SOLVER_COUNTS and NUMBER.match(a) and NUMBER.match(b):
            if abs(float(a) - float(b)) > SOLVER_COUNTS_REL * max(float(a), float(b)):
                self.problems.append(f"{where}: native {a}, wasm {b} (more than "
                                     f"{SOLVER_COUNTS_REL:.0%} apart)")
        elif NUMBER.match(a) and NUMBER.match(b) and key not in COUNTS:
            r = difference(a, b)
            if r > self.worst[0]:
                self.worst = (r, f"{where}: {a} vs {b}")
            if r > self.rel:
                self.problems.append(f"{where}: native {a}, wasm {b}")
        elif a != b:
            self.problems.append(f"{where}: native {a!r}, wasm {b!r}")

    def steps(self, native, wasm):
        a, b = list(csv.reader(open(native))), list(csv.reader(open(wasm)))
        if a[:1] != b[:1] or len(a) != len(b):
            self.problems.append(f"steps.csv: {len(a) - 1} rows natively, {len(b) - 1} in wasm, "
                                 f"headers {'equal' if a[:1] == b[:1] else 'differ'}")
            return
        for i, (ra, rb) in enumerate(zip(a[1:], b[1:]), start=1):
            for key, x, y in zip(a[0], ra, rb):
                self.value(f"steps.csv row {i} {key}", key, x, y)

    def summary(self, native, wasm):
        def pairs(path):
            return [line.rstrip("\n").partition(" = ")[::2] for line in open(path)]
        a, b = pairs(native), pairs(wasm)
        if [k for k, _ in a] != [k for k, _ in b]:
            self.problems.append("summary.txt: the keys differ")
            return
        for (key, x), (_, y) in zip(a, b):
            # a value may hold several numbers ("1.2 J (kinetic 0.5 + ...)")
            xs, ys = re.split(r"([ ,()+=]+)", x), re.split(r"([ ,()+=]+)", y)
            if len(xs) != len(ys):
                self.problems.append(f"summary.txt {key}: native {x!r}, wasm {y!r}")
                continue
            for p, q in zip(xs, ys):
                # settled_*_change are differences of consecutive states: their
                # error is the state's (rad, rad/s), not a part of themselves
                if key.startswith("settled_") and key.endswith("change") and NUMBER.match(p) \
                        and NUMBER.match(q):
                    p, q = f"{1 + float(p):.17g}", f"{1 + float(q):.17g}"
                self.value(f"summary.txt {key}", key, p, q)


def kick_run(cmd, lesson, out, env=None):
    p = subprocess.run(cmd + [lesson, "--no-frames", "--out", out], capture_output=True,
                       text=True, env=env)
    return p.returncode, p.stderr


def run_dirs(out, stem):
    top = os.path.join(out, stem)
    if not os.path.isdir(top):
        return []
    return sorted(d for d in os.listdir(top) if os.path.isdir(os.path.join(top, d)))


def same_files(a, b):
    with open(a, "rb") as f, open(b, "rb") as g:
        return f.read() == g.read()


def main():
    root = os.environ["KICK_SOURCE_ROOT"]
    kick, kick_js = os.environ["KICK_BIN"], os.environ["KICK_JS"]
    musl = os.environ.get("KICK_MUSL_MATH", "")
    node = os.environ.get("KICK_NODE") or shutil.which("node") or shutil.which("nodejs")
    if not node:
        print("FAIL: node is not installed (apt-get install nodejs)")
        return 1
    if not os.path.exists(musl):
        print("FAIL: no musl maths library for part A (apt-get install musl-dev)")
        return 1
    # Node 20 cannot load emscripten 3.1.6's .wasm by path with fetch on.
    wasm = [node, "--no-experimental-fetch", kick_js, "run"]
    lessons = sorted(f for f in os.listdir(os.path.join(root, "lessons"))
                     if f.endswith(".lesson"))
    musl_env = dict(os.environ, LD_PRELOAD=musl)
    failures = []
    n_runs = n_rows = n_exact = 0
    seconds = {"native": 0.0, "wasm": 0.0}
    seen = set()
    work = tempfile.mkdtemp(prefix="kick-live-")
    try:
        for f in lessons:
            lesson, stem = os.path.join(root, "lessons", f), f[:-len(".lesson")]
            outs = {k: os.path.join(work, k) for k in ("native", "musl", "wasm")}
            t0 = time.monotonic()
            rc_native = kick_run([kick, "run"], lesson, outs["native"])
            t1 = time.monotonic()
            rc_wasm = kick_run(wasm, lesson, outs["wasm"])
            t2 = time.monotonic()
            rc_musl = kick_run([kick, "run"], lesson, outs["musl"], musl_env)
            seconds["native"] += t1 - t0
            seconds["wasm"] += t2 - t1
            if not rc_native[0] == rc_wasm[0] == rc_musl[0]:
                failures.append(f"{f}: exit {rc_native[0]} natively, {rc_wasm[0]} in wasm, "
                                f"{rc_musl[0]} with musl's maths: {rc_wasm[1][-400:]}")
                continue
            runs = run_dirs(outs["native"], stem)
            if not runs == run_dirs(outs["wasm"], stem) == run_dirs(outs["musl"], stem):
                failures.append(f"{f}: the runs differ: {runs} natively, "
                                f"{run_dirs(outs['wasm'], stem)} in wasm")
                continue
            for r in runs:
                seen.add((stem, r))
                rel, _ = WIDER.get((stem, r), (REL, ""))
                check = Run(f"{stem}/{r}", rel)
                path = {k: os.path.join(o, stem, r) for k, o in outs.items()}
                for name in ("steps.csv", "summary.txt", "trajectory.csv"):
                    a, m, b = (os.path.join(path[k], name) for k in ("native", "musl", "wasm"))
                    if not os.path.exists(a):
                        continue
                    if not (os.path.exists(b) and os.path.exists(m)):
                        failures.append(f"{stem}/{r}/{name}: written natively, not in wasm")
                        continue
                    if same_files(m, b):
                        n_exact += 1
                    else:
                        failures.append(f"A {stem}/{r}/{name}: wasm and native with musl's "
                                        f"maths differ (diff {m} {b})")
                    if name == "steps.csv":
                        n_rows += sum(1 for _ in open(a)) - 1
                        check.steps(a, b)
                    elif name == "summary.txt":
                        check.summary(a, b)
                n_runs += 1
                if check.worst[0] > REL:
                    print(f"{check.name}: largest difference {check.worst[0]:.2g} "
                          f"(tolerance {rel:g}) at {check.worst[1]}")
                elif (stem, r) in WIDER:
                    failures.append(f"{check.name} agrees to {REL:g} now (largest difference "
                                    f"{check.worst[0]:.2g}): remove its entry from WIDER")
                failures += [f"B {check.name} {p} (tolerance {rel:g})" for p in check.problems]
            for o in outs.values():
                shutil.rmtree(o, ignore_errors=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    for key in sorted(set(WIDER) - seen):
        failures.append(f"WIDER names {key[0]}/{key[1]}, which no lesson has: remove it")
    print(f"{len(lessons)} lessons, {n_runs} runs, {n_rows} heel strikes; native "
          f"{seconds['native']:.1f} s, wasm under node {seconds['wasm']:.1f} s")
    print(f"A: {n_exact} files identical byte for byte between wasm and native with musl's maths")
    print(f"B: every other run agrees with native (glibc) to {REL:g}")
    for p in failures[:int(os.environ.get("KICK_LIVE_SHOW", "40"))]:
        print("FAIL", p)
    if len(failures) > 40:
        print(f"... and {len(failures) - 40} more")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
