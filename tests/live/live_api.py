#!/usr/bin/env python3
"""live_api.py - kick live's JavaScript API (web/live_api.js over cli/live.c,
in build/wasm/web/kick-live.js) reports what the command line does.

Under node, through `kick.run(lessonText, runName)` and `kick.results(...)`,
on lesson 4 as shipped and edited in its text (pushoff.impulse 0.6 -> 0.7, as
a student types it in the page's editor):

- the run's summary.txt and steps.csv are byte for byte native kick's
  (`kick run FILE --no-frames`, FILE the same text) with musl's maths (the
  wasm build's, as in same_numbers.py part A), and within same_numbers.py's
  tolerances of the shipping native build's (REL, or the run's WIDER entry,
  whose reason holds for the edited run too: the same gait, pushed 0.1 N s
  harder);
- the edit gives what `kick run LESSON --set pushed_off.pushoff.impulse=0.7`
  does: steps, outcome and reason, and t_end, distance, speed to the same
  tolerance;
- kick.run's object has every summary.txt key under its name, numbers as
  numbers (steps, distance, speed, t_end...), text as text (outcome, reason);
- a typo gives {errors: [{line, message}]} with `kick check`'s message word
  for word at the typo's line; a run the lesson lacks, kick run's message.

Environment: KICK_BIN, KICK_LIVE_JS, KICK_SOURCE_ROOT, KICK_MUSL_MATH.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from same_numbers import REL, WIDER, Run, difference  # noqa: E402

LESSON = "04-actuated-gait"
EDIT_FROM, EDIT_TO = "pushoff.impulse = 0.6", "pushoff.impulse = 0.7"


def main():
    root, kick = os.environ["KICK_SOURCE_ROOT"], os.environ["KICK_BIN"]
    live_js, musl = os.environ["KICK_LIVE_JS"], os.environ["KICK_MUSL_MATH"]
    node = shutil.which("node") or shutil.which("nodejs")
    failures = []
    work = tempfile.mkdtemp(prefix="kick-live-api-")
    try:
        shipped = open(os.path.join(root, "lessons", LESSON + ".lesson")).read()
        if shipped.count(EDIT_FROM) != 1:
            print(f"FAIL: lesson 4 no longer has one line `{EDIT_FROM}`: update this test")
            return 1
        texts = {"shipped": shipped, "edited": shipped.replace(EDIT_FROM, EDIT_TO)}
        typo_line = 1 + shipped[:shipped.index(EDIT_FROM)].count("\n")
        texts["typo"] = shipped.replace(EDIT_FROM, "pushoff.impluse = 0.7")
        texts["bad_value"] = shipped.replace(EDIT_FROM, "pushoff.impulse = 0.7.")
        files = {}
        for k, t in texts.items():
            d = os.path.join(work, k)
            os.makedirs(d)
            files[k] = os.path.join(d, LESSON + ".lesson")
            open(files[k], "w").write(t)
        runs = ("paper_figure5", "pushed_off")
        jobs = [{"text": texts[k], "run": r, "name": files[k]}
                for k in ("shipped", "edited") for r in runs]
        jobs += [{"text": texts[k], "run": "pushed_off", "name": files[k]}
                 for k in ("typo", "bad_value")]
        jobs.append({"text": texts["shipped"], "run": "nope", "name": files["shipped"]})
        jobs.append({"text": texts["typo"], "run": None, "name": files["typo"]})
        jobs_file = os.path.join(work, "jobs.json")
        json.dump(jobs, open(jobs_file, "w"))
        p = subprocess.run([node, "--no-experimental-fetch",
                            os.path.join(root, "tests/live/live_api.js"), live_js, jobs_file],
                           capture_output=True, text=True)
        if p.returncode != 0:
            print(f"FAIL: node: {p.stderr[-2000:]}")
            return 1
        results = json.loads(p.stdout)

        def native(args, env=None):
            return subprocess.run([kick] + args, capture_output=True, text=True, env=env)

        musl_env = dict(os.environ, LD_PRELOAD=musl)
        for job, res in zip(jobs[:4], results[:4]):
            k = "edited" if job["text"] is texts["edited"] else "shipped"
            name = f"{k}/{job['run']}"
            if res.get("errors"):
                failures.append(f"{name}: errors {res['errors']}")
                continue
            out = {m: os.path.join(work, f"out-{m}-{k}") for m in ("musl", "glibc")}
            for m, env in (("musl", musl_env), ("glibc", None)):
                q = native(["run", files[k], "--run", job["run"], "--no-frames", "--out", out[m]],
                           env)
                if q.returncode != 0:
                    failures.append(f"{name}: native kick ({m}) failed: {q.stderr}")
            at = {m: os.path.join(out[m], LESSON, job["run"]) for m in out}
            wasm_dir = os.path.join(work, f"wasm-{k}-{job['run']}")
            os.makedirs(wasm_dir)
            open(os.path.join(wasm_dir, "summary.txt"), "w").write(res["summaryText"])
            open(os.path.join(wasm_dir, "steps.csv"), "w").write(res["stepsText"])
            for f in ("summary.txt", "steps.csv"):
                if open(os.path.join(at["musl"], f)).read() != open(os.path.join(wasm_dir, f)).read():
                    failures.append(f"{name}/{f}: kick.results' differs from native kick's with "
                                    f"musl's maths (diff {at['musl']}/{f} {wasm_dir}/{f})")
            check = Run(name, WIDER.get((LESSON, job["run"]), (REL,))[0])
            check.summary(os.path.join(at["glibc"], "summary.txt"),
                          os.path.join(wasm_dir, "summary.txt"))
            check.steps(os.path.join(at["glibc"], "steps.csv"), os.path.join(wasm_dir, "steps.csv"))
            failures += [f"{name}: {x}" for x in check.problems]
            # the object: every key, numbers as numbers
            s, lines = res["summary"], [ln.partition(" = ") for ln in res["summaryText"].splitlines()]
            if list(s) != [key for key, _, _ in lines]:
                failures.append(f"{name}: kick.run's keys are not summary.txt's")
            for key, _, v in lines:
                got = s.get(key)
                if key in ("steps", "cvode_steps", "rhs_evals"):
                    ok = got == int(v)
                elif key in ("outcome", "reason", "run", "end", "lesson_sha256"):
                    ok = got == v
                elif key in ("t_end", "distance", "speed", "energy_start", "energy_end"):
                    ok = isinstance(got, (int, float)) and got == float(v)
                else:
                    continue
                if not ok:
                    failures.append(f"{name}: kick.run's {key} is {got!r}, summary.txt says {v!r}")
            print(f"{name}: {s['steps']} steps, {s['distance']} m, {s['speed']} m/s "
                  f"({res['ms']:.0f} ms in node)")

        # the edit against kick run --set of it
        q = native(["run", os.path.join(root, "lessons", LESSON + ".lesson"), "--run",
                    "pushed_off", "--no-frames", "--out", os.path.join(work, "set"),
                    "--set", "pushed_off." + EDIT_TO.replace(" ", "")])
        if q.returncode != 0:
            failures.append(f"kick run --set: {q.stderr}")
        else:
            want = dict(ln.rstrip("\n").partition(" = ")[::2] for ln in
                        open(os.path.join(work, "set", LESSON, "pushed_off", "summary.txt")))
            got = dict(ln.partition(" = ")[::2] for ln in results[3]["summaryText"].splitlines())
            rel = WIDER.get((LESSON, "pushed_off"), (REL,))[0]
            for key in ("steps", "outcome", "reason", "t_end", "distance", "speed"):
                same = got.get(key) == want[key] or (
                    key not in ("steps", "outcome", "reason")
                    and difference(got.get(key, "nan"), want[key]) <= rel)
                if not same:
                    failures.append(f"edited: {key} {got.get(key)!r} in the page's run, "
                                    f"{want[key]!r} with kick run --set")
            if float(got["distance"]) == float(results[1]["summary"]["distance"]):
                failures.append("edited: the edit did not change the distance")

        # the parser's messages, word for word, at their lines
        for k, res in (("typo", results[4]), ("bad_value", results[5]), ("typo", results[7])):
            q = native(["check", files[k]])
            want = [ln for ln in q.stderr.splitlines() if ln.startswith(files[k] + ":")]
            errs = (res.get("check") or res).get("errors") or []
            if [e["text"] for e in errs] != want or not want:
                failures.append(f"{k}: the page says {errs}, kick check says {want}")
            elif errs[0]["line"] != typo_line or \
                    want[0] != f"{files[k]}:{typo_line}: {errs[0]['message']}":
                failures.append(f"{k}: not at line {typo_line}: {errs[0]}")
            else:
                print(f"{k}: line {errs[0]['line']}: {errs[0]['message']}")
        q = native(["run", files["shipped"], "--run", "nope", "--no-frames", "--out", work + "/x"])
        errs = results[6].get("errors") or [{}]
        if q.stderr.strip() != errs[0].get("text") or errs[0].get("line") != 0:
            failures.append(f"no such run: the page says {errs}, kick run says {q.stderr!r}")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
