#!/usr/bin/env python3
"""test_live_page.py - the lesson page's live panel in a real browser.

Runs `kick run` on lesson 4 (posters only: the page is the same) into a
temporary OUT, opens OUT/04-actuated-gait/index.html from file:// in headless
Chromium (Debian's chromium, driven over the DevTools pipe by
tests/page/test_page.py's client) and, as a student would:

- edits pushoff.impulse in the editor (0.6 -> 0.7, typed over the old value)
  and checks that the panel reports the steps, outcome, distance and speed
  of `kick run --set pushed_off.pushoff.impulse=0.7`, and how long it took
  from the edit;
- types a typo and checks that kick check's message is shown at its line,
  and that line marked in the editor;
- presses a suggested edit's button and Reset;
- and that the page made no request but file:// ones (and data: ones, the
  wasm kick-live.js carries in itself); without JavaScript,
  and without kick-live.js beside it, the panel says why it is off and the
  poster is still shown.
Exits 77 (skipped) without Chromium. Environment: KICK_BIN, KICK_SOURCE_ROOT,
KICK_CHROMIUM (optional), KICK_LIVE_MS (optional: prints the timings).
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "page"))
from test_page import SKIP, Browser, Failed, check, find_chromium  # noqa: E402
from same_numbers import REL, WIDER, difference  # noqa: E402

LESSON = "04-actuated-gait"
# the page's numbers are the wasm build's, against the native build's: to
# same_numbers.py's tolerance for the run (the maths libraries differ)
TOL = WIDER.get((LESSON, "pushed_off"), (REL,))[0]


def close(a, b):
    return a == b or (a is not None and difference(a, b) <= TOL)
OLD, NEW = "pushoff.impulse = 0.6", "pushoff.impulse = 0.7"


class Ctx:
    def __init__(self):
        self.kick = os.environ.get("KICK_BIN", "build/kick")
        self.src = os.environ.get("KICK_SOURCE_ROOT", ".")
        self.tmp = tempfile.mkdtemp(prefix="kick-live-page-")
        self.out = os.path.join(self.tmp, "out")
        self.lesson = os.path.join(self.src, "lessons", LESSON + ".lesson")
        self.browser = None
        self.timings = {}

    def kick_run(self, *args, out=None):
        r = subprocess.run([self.kick, "run", self.lesson, *args, "--out", out or self.out],
                           capture_output=True, text=True, timeout=300)
        check(r.returncode == 0, "kick run %s: %s" % (" ".join(args), r.stderr))

    def summary(self, out, run="pushed_off"):
        kv = {}
        for line in open(os.path.join(out, LESSON, run, "summary.txt")):
            k, _, v = line.rstrip("\n").partition(" = ")
            kv[k] = v
        return kv

    def url(self, out=None):
        return "file://" + os.path.join(out or self.out, LESSON, "index.html")


def panel(b):
    return b.js("(() => { const d = document.getElementById('live').dataset;"
                " return {state: d.state, runs: Number(d.runs || 0), ms: Number(d.ms || 0),"
                " kick_ms: Number(d.computeMs || 0)}; })()")


def shown(b):
    """The summary table's key -> value, as the page shows them."""
    return b.js("Object.fromEntries([...document.querySelectorAll('#live .live-summary tr')]"
                ".filter(r => r.cells.length == 2).map(r => [r.cells[0].textContent,"
                " r.cells[1].textContent]))")


def wait_runs(b, n, timeout=30):
    check(b.until("(() => { const d = document.getElementById('live').dataset;"
                  " return Number(d.runs || 0) >= %d && d.state != 'running'; })()" % n,
                  timeout), "the panel did not report run %d within %d s: %r" % (n, timeout, panel(b)))
    return panel(b)


def type_over(b, old, new):
    """Selects OLD in the editor and types NEW over it, as a keyboard does."""
    at = b.js("(() => { const t = document.querySelector('#live .live-text'); t.focus();"
              " const i = t.value.indexOf(%s); t.setSelectionRange(i, i + %d); return i; })()"
              % (json.dumps(old), len(old)))
    check(at >= 0, "the editor has no %r" % old)
    b.call("Input.insertText", {"text": new})


def test_the_page_runs_the_lesson_as_shipped(c):
    c.kick_run("--set", "render.pictures=poster")
    check(os.path.isfile(os.path.join(c.out, "kick-live.js")),
          "kick run did not put kick-live.js beside the pages")
    b = c.browser
    b.events = []
    b.open(c.url())
    p = wait_runs(b, 1)
    check(p["state"] == "ok", "the panel's state is %r" % p)
    want = c.summary(c.out)
    got = shown(b)
    for k in ("steps", "outcome", "reason", "distance", "speed", "t_end"):
        check(close(got.get(k), want[k]) if k not in ("steps", "outcome", "reason")
              else got.get(k) == want[k],
              "as shipped: %s is %r on the page, %r in summary.txt" % (k, got.get(k), want[k]))
    c.timings["first run after load"] = p["ms"]


def test_an_edit_gives_what_kick_run_set_gives(c):
    b = c.browser
    n = panel(b)["runs"]
    type_over(b, OLD, NEW)
    p = wait_runs(b, n + 1)
    check(p["state"] == "ok", "after the edit the panel's state is %r" % p)
    set_out = os.path.join(c.tmp, "set")
    c.kick_run("--run", "pushed_off", "--no-frames", "--set", "pushed_off." + NEW.replace(" ", ""),
               out=set_out)
    want, got = c.summary(set_out), shown(b)
    for k in ("steps", "outcome", "reason", "distance", "speed", "t_end"):
        same = got.get(k) == want[k] if k in ("steps", "outcome", "reason") \
            else close(got.get(k), want[k])
        check(same, "%s: %r on the page, %r from kick run --set" % (k, got.get(k), want[k]))
    check(got["distance"] != c.summary(c.out)["distance"], "the edit changed nothing")
    rows = b.js("document.querySelectorAll('#live .live-steps tbody tr').length")
    check(rows == int(want["steps"]), "the steps table has %r rows, the run %s steps"
          % (rows, want["steps"]))
    c.timings["edit to results shown (incl. the 40 ms typing pause)"] = p["ms"]
    c.timings["of which kick (parse, simulate, write)"] = p["kick_ms"]


def test_a_typo_shows_the_parsers_message_at_its_line(c):
    b = c.browser
    n = panel(b)["runs"]
    type_over(b, NEW, NEW.replace("impulse", "impluse"))
    p = wait_runs(b, n + 1)
    check(p["state"] == "errors", "after a typo the panel's state is %r" % p)
    text = b.js("document.querySelector('#live .live-text').value")
    line = 1 + text[:text.index("pushoff.impluse")].count("\n")
    path = os.path.join(c.tmp, LESSON + ".lesson")
    open(path, "w").write(text)
    r = subprocess.run([c.kick, "check", path], capture_output=True, text=True)
    want = [ln[len(path) + 1:] for ln in r.stderr.splitlines() if ln.startswith(path + ":")]
    got = b.js("[...document.querySelectorAll('#live .live-errors li')].map(li =>"
               " li.dataset.line + ': ' + li.querySelector('.message').textContent)")
    check(want and got == want, "the page says %r, kick check %r" % (got, want))
    check(want[0].startswith("%d: " % line), "kick check's message is not at line %d" % line)
    marked = b.js("[...document.querySelectorAll('#live .live-marks .line')].map((s, i) =>"
                  " s.classList.contains('err') ? i + 1 : 0).filter(Boolean)")
    check(marked == [line], "the editor marks lines %r, not %d" % (marked, line))


def test_reset_and_a_suggested_edit(c):
    b = c.browser
    n = panel(b)["runs"]
    b.js("document.querySelector('#live .live-reset').click()")
    p = wait_runs(b, n + 1)
    check(p["state"] == "ok", "after Reset the panel's state is %r" % p)
    shipped = open(c.lesson).read()
    check(b.js("document.querySelector('#live .live-text').value") == shipped,
          "Reset did not bring back the lesson as shipped")
    label = "pushed_off.pushoff.impulse = 0.5"
    clicked = b.js("(() => { const t = [...document.querySelectorAll('#live .live-try')]"
                   ".find(x => x.textContent == %s); if (t) t.click(); return !!t; })()"
                   % json.dumps(label))
    check(clicked, "no button for the suggested edit %r" % label)
    p = wait_runs(b, n + 2)
    text = b.js("document.querySelector('#live .live-text').value")
    check(text == shipped.replace(OLD, "pushoff.impulse = 0.5"),
          "the suggested edit did not edit that line only")
    set_out = os.path.join(c.tmp, "set-try")
    c.kick_run("--run", "pushed_off", "--no-frames", "--set", "pushed_off.pushoff.impulse=0.5",
               out=set_out)
    want, got = c.summary(set_out), shown(b)
    check(close(got.get("distance"), want["distance"]) and got.get("steps") == want["steps"],
          "the suggested edit: %r on the page, %r from kick run --set" % (got, want))


def test_nothing_but_file_urls_was_requested(c):
    urls = [e["params"]["request"]["url"] for e in c.browser.events
            if e.get("method") == "Network.requestWillBeSent"]
    check(urls, "no request was seen at all (the check itself is broken)")
    # data: is the page's own memory (kick-live.js carries its wasm so)
    bad = [u[:80] for u in urls if not u.startswith(("file://", "data:"))]
    check(not bad, "requests that are neither file:// nor data: %r" % bad)


def test_without_javascript_the_panel_says_why_and_the_poster_stays(c):
    b = c.browser
    b.call("Emulation.setScriptExecutionDisabled", {"value": True})
    try:
        b.open(c.url())
        # DevTools still evaluates with the page's scripts off
        html = b.js("document.documentElement.outerHTML")
        state = b.js("document.getElementById('live').dataset.state")
    finally:
        b.call("Emulation.setScriptExecutionDisabled", {"value": False})
    check('class="live-off">The live panel is off: it needs JavaScript' in html,
          "without JavaScript the page does not say why the panel is off")
    check('class="live-panel" hidden' in html, "without JavaScript the panel is not hidden")
    check('poster.png' in html, "without JavaScript the poster is gone")
    check(state == "off", "without JavaScript the panel's state is %r" % state)


def test_without_kick_live_js_the_panel_says_why(c):
    copy = os.path.join(c.tmp, "copy")
    shutil.copytree(c.out, copy)
    os.unlink(os.path.join(copy, "kick-live.js"))
    b = c.browser
    b.open(c.url(copy))
    msg = b.until("(() => { const o = document.querySelector('#live .live-off');"
                  " return !o.hidden && o.textContent; })()")
    check(msg and "kick-live.js" in msg and "-Dlive=enabled" in msg,
          "without kick-live.js the panel says %r" % msg)
    check(b.js("document.querySelector('#live .live-panel').hidden"), "the panel is shown")


def main():
    exe = find_chromium()
    if not exe:
        print("SKIP: headless Chromium is not installed (apt-get install chromium)")
        return SKIP
    c = Ctx()
    tests = [v for k, v in globals().items() if k.startswith("test_")]
    failed = 0
    try:
        c.browser = Browser(exe)
        for t in tests:
            try:
                t(c)
                print("ok   %s" % t.__name__)
            except (Failed, RuntimeError, TimeoutError, OSError, ValueError) as e:
                failed += 1
                print("FAIL %s: %s" % (t.__name__, e))
    finally:
        if c.browser:
            c.browser.close()
        shutil.rmtree(c.tmp, ignore_errors=True)
    for k, v in c.timings.items():
        print("%s: %.1f ms" % (k, v))
    print("%d of %d passed" % (len(tests) - failed, len(tests)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
