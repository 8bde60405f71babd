#!/usr/bin/env python3
"""test_page.py - the lesson page in a real browser.

Runs `kick run` on tests/page/page.lesson (two small runs, a title that tries
to inject script) into a temporary OUT, opens OUT/page/index.html from
file:// in headless Chromium and drives it over the DevTools protocol
(--remote-debugging-pipe): the DOM after the page's script ran, real key
presses, the requests the page makes, and screenshots whose pixels are read
back here. Exits 77 (meson's "skipped") when Chromium is not installed.

Environment: KICK_BIN (the kick binary), KICK_SOURCE_ROOT (the source tree),
KICK_CHROMIUM (optional: the browser to use), KICK_PAGE_SHOTS (optional: a
folder that keeps the screenshots, for people to look at).
"""
import base64
import json
import math
import os
import re
import select
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

SKIP = 77
TITLE = ("Page <script>window.kickPwned = 1</script><img src=x "
         "onerror=\"window.kickPwned = 2\"> & \"test\" 'A'")
BAND = (0x1f, 0x4e, 0x9c)  # the header band: the theme's hip blue
SWING = (0xd0, 0x1c, 0x1c)  # the theme's swing leg red


def find_chromium():
    for name in (os.environ.get("KICK_CHROMIUM"), "chromium", "chromium-browser"):
        if name and shutil.which(name):
            return shutil.which(name)
    return None


# ---- a minimal DevTools protocol client over --remote-debugging-pipe ------

class Browser:
    """Chromium with the DevTools protocol on fds 3 (commands) and 4 (replies):
    messages are JSON, each ended by a NUL byte."""

    def __init__(self, exe):
        self.profile = tempfile.mkdtemp(prefix="kick-chromium-")
        to_r, self.to_w = os.pipe()
        self.from_r, from_w = os.pipe()

        def child():
            a, b = os.dup(to_r), os.dup(from_w)  # above 4, then into place
            os.dup2(a, 3)
            os.dup2(b, 4)

        args = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                "--no-first-run", "--disable-background-networking",
                "--disable-component-update", "--disable-sync", "--hide-scrollbars",
                "--disable-extensions", "--mute-audio", "--remote-debugging-pipe",
                "--user-data-dir=" + self.profile, "about:blank"]
        self.proc = subprocess.Popen(args, preexec_fn=child, close_fds=False,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_r)
        os.close(from_w)
        self.buf = b""
        self.next_id = 0
        self.events = []
        self.session = None
        targets = self.call("Target.getTargets", session=False)["targetInfos"]
        page = [t for t in targets if t["type"] == "page"][0]
        self.session = self.call("Target.attachToTarget",
                                 {"targetId": page["targetId"], "flatten": True},
                                 session=False)["sessionId"]
        for domain in ("Page", "Runtime", "Network"):
            self.call(domain + ".enable")

    def _read_message(self, timeout):
        while b"\0" not in self.buf:
            ready, _, _ = select.select([self.from_r], [], [], timeout)
            if not ready:
                raise TimeoutError("the browser did not answer within %g s" % timeout)
            chunk = os.read(self.from_r, 1 << 16)
            if not chunk:
                raise RuntimeError("the browser closed its DevTools pipe")
            self.buf += chunk
        msg, self.buf = self.buf.split(b"\0", 1)
        return json.loads(msg)

    def call(self, method, params=None, session=True, timeout=30):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session:
            msg["sessionId"] = self.session
        os.write(self.to_w, json.dumps(msg).encode() + b"\0")
        while True:
            reply = self._read_message(timeout)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError("%s: %s" % (method, reply["error"]))
                return reply.get("result", {})
            self.events.append(reply)

    def wait_event(self, method, timeout=30):
        end = time.time() + timeout
        while True:
            for i, e in enumerate(self.events):
                if e.get("method") == method:
                    return self.events.pop(i)
            left = end - time.time()
            if left <= 0:
                raise TimeoutError("no %s within %g s" % (method, timeout))
            self.events.append(self._read_message(left))

    def open(self, url, width=1280, height=800, mobile=False):
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": mobile})
        self.events = [e for e in self.events if e.get("method") != "Page.loadEventFired"]
        self.call("Page.navigate", {"url": url})
        self.wait_event("Page.loadEventFired")

    def js(self, expr):
        r = self.call("Runtime.evaluate", {"expression": expr, "returnByValue": True,
                                           "awaitPromise": True})
        if "exceptionDetails" in r:
            raise RuntimeError("%s: %s" % (expr, r["exceptionDetails"]))
        return r["result"].get("value")

    def until(self, expr, timeout=5.0):
        """Waits until EXPR is truthy in the page; returns its value."""
        end = time.time() + timeout
        while True:
            v = self.js(expr)
            if v or time.time() > end:
                return v
            time.sleep(0.05)

    # key presses as a keyboard makes them: keyDown (with its text), keyUp
    KEYS = {
        "ArrowLeft": ("ArrowLeft", 37, "", 0), "ArrowRight": ("ArrowRight", 39, "", 0),
        "Home": ("Home", 36, "", 0), "End": ("End", 35, "", 0),
        " ": ("Space", 32, " ", 0), "<": ("Comma", 188, "<", 8), ">": ("Period", 190, ">", 8),
        "[": ("BracketLeft", 219, "[", 0), "]": ("BracketRight", 221, "]", 0),
    }

    def key(self, key):
        if key in self.KEYS:
            code, vk, text, mods = self.KEYS[key]
        elif key.isdigit():
            code, vk, text, mods = "Digit" + key, ord(key), key, 0
        else:
            code, vk, text, mods = "Key" + key.upper(), ord(key.upper()), key, 0
        down = {"type": "keyDown" if text else "rawKeyDown", "key": key, "code": code,
                "windowsVirtualKeyCode": vk, "nativeVirtualKeyCode": vk, "modifiers": mods}
        if text:
            down["text"] = text
        self.call("Input.dispatchKeyEvent", down)
        self.call("Input.dispatchKeyEvent", {"type": "keyUp", "key": key, "code": code,
                                             "windowsVirtualKeyCode": vk, "modifiers": mods})

    def screenshot(self):
        return base64.b64decode(self.call("Page.captureScreenshot", {"format": "png"})["data"])

    def close(self):
        try:
            self.call("Browser.close", session=False, timeout=5)
        except (OSError, RuntimeError, TimeoutError):
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        shutil.rmtree(self.profile, ignore_errors=True)


# ---- PNG pixels -----------------------------------------------------------

def png_decode(data):
    """8-bit RGB or RGBA, non-interlaced (what Chromium writes) -> (w, h, rows
    of (r, g, b) tuples)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and ctype in (2, 6) and interlace == 0, "unexpected PNG format"
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else b if pb <= pc else c
                line[i] = (line[i] + pred) & 255
        rows.append([tuple(line[x * bpp:x * bpp + 3]) for x in range(w)])
        prev = line
    return w, h, rows


# ---- the tests ------------------------------------------------------------

class Failed(Exception):
    pass


def check(cond, what):
    if not cond:
        raise Failed(what)


class Ctx:
    def __init__(self):
        self.kick = os.environ.get("KICK_BIN", "build/kick")
        self.src = os.environ.get("KICK_SOURCE_ROOT", ".")
        self.tmp = tempfile.mkdtemp(prefix="kick-page-")
        self.out = os.path.join(self.tmp, "out")
        self.lesson = os.path.join(self.src, "tests", "page", "page.lesson")
        self.shots = os.environ.get("KICK_PAGE_SHOTS")
        self.browser = None

    def run_kick(self, *args):
        r = subprocess.run([self.kick, "run", *args, "--out", self.out], cwd=self.tmp,
                           capture_output=True, text=True, timeout=300)
        return r.returncode, r.stdout, r.stderr

    def page_url(self, rel="page/index.html"):
        return "file://" + os.path.join(self.out, rel)

    def strikes(self, run):
        with open(os.path.join(self.out, "page", run, "steps.csv")) as f:
            next(f)
            return [float(line.split(",")[1]) for line in f if line.strip()]

    def summary(self, run, out=None):
        kv = {}
        with open(os.path.join(out or self.out, "page", run, "summary.txt")) as f:
            for line in f:
                if " = " in line:
                    k, v = line.rstrip("\n").split(" = ", 1)
                    kv[k] = v
        return kv

    def slide_frames(self):
        return len([n for n in os.listdir(os.path.join(self.out, "page", "slide"))
                    if n.startswith("frame_") and n.endswith(".png")])

    def save_shot(self, name, png):
        if self.shots:
            os.makedirs(self.shots, exist_ok=True)
            with open(os.path.join(self.shots, name), "wb") as f:
                f.write(png)


def test_run_writes_the_lesson_page_and_the_index(c):
    rc, out, err = c.run_kick(c.lesson)
    check(rc == 0, "kick run exited %d: %s" % (rc, err))
    for rel in ("index.html", "page/index.html"):
        check(os.path.isfile(os.path.join(c.out, rel)), rel + " was not written")
    for d in (c.out, os.path.join(c.out, "page")):
        left = [n for n in os.listdir(d) if ".tmp" in n]
        check(not left, "temporary files left in %s: %s" % (d, left))


def test_title_goal_and_notes_are_text_not_markup(c):
    b = c.browser
    b.open(c.page_url())
    check(b.js("document.querySelector('h1').textContent") == TITLE,
          "the h1 is not the lesson's title as text: %r" % b.js("document.querySelector('h1').innerHTML"))
    check(b.js("document.title") == TITLE, "the document title is not the lesson's title")
    check(b.js("typeof window.kickPwned") == "undefined",
          "a script from the lesson file ran: kickPwned = %r" % b.js("window.kickPwned"))
    # its data, its player, and the live panel: kick-live.js and its script
    check(b.js("document.querySelectorAll('script').length") == 4
          and b.js("[...document.querySelectorAll('script[src]')].map(s => s.getAttribute('src'))")
          == ["../kick-live.js"],
          "the page has other scripts than its data, its player and its live panel")
    check(b.js("document.querySelectorAll('img[src=\"x\"], b, textarea:not(.live-text)').length")
          == 0, "markup from the lesson file became elements")
    # the live panel's editor holds the lesson file's text, whatever markup it has
    check(b.js("[...document.querySelectorAll('textarea.live-text')].map(t => t.value)")
          == [open(c.lesson).read()], "the live panel's editor does not hold the lesson file")
    goal = b.js("document.querySelector('.goal').textContent")
    check("<b>Not bold</b>" in goal, "the goal's markup is not shown as text: %r" % goal)
    check(b.js("document.querySelector('.goal code').textContent") == "walks",
          "`walks` in the goal is not code")
    notes = b.js("document.querySelector('.notes').textContent")
    check("<!-- not a comment --> </script><script>window.kickPwned = 4</script>" in notes,
          "the notes are not shown as written: %r" % notes)
    qs = b.js("[...document.querySelectorAll('.questions li')].map(e => e.textContent)")
    check(len(qs) == 2, "expected the two questions as a list, got %r" % qs)
    check(qs[0] == "Q1. How many heel strikes does walks make before its budget ends?",
          "the first question's wrapped lines are not one item: %r" % qs[0])
    check("</textarea><script>window.kickPwned = 3</script>" in qs[1], "question 2: %r" % qs[1])


def test_suggested_edits_are_listed_with_their_commands(c):
    b = c.browser
    b.open(c.page_url())
    edits = b.js("[...document.querySelectorAll('.tries li')].map(l => ["
                 "l.querySelector('code.edit').textContent, l.querySelector('code.command').textContent])")
    check(edits == [["walks.run.steps = 3",
                     "build/kick run %s --set walks.run.steps=3" % c.lesson],
                    ["render.pictures = slide poster, falls.run.dphi1 = -0.06",
                     "build/kick run %s --set 'render.pictures=slide poster' --set "
                     "falls.run.dphi1=-0.06" % c.lesson]],
          "the page's suggested edits: %r" % edits)


def test_answers_are_behind_a_switch_and_are_text(c):
    b = c.browser
    b.open(c.page_url(), 1920, 1080, False)
    check(b.js("document.querySelector('.answers summary').innerText") == "Show answers",
          "no `Show answers` switch")
    check(b.js("document.querySelector('.answers details').open") is False,
          "the answers are open before the switch is used")
    closed = b.js("document.querySelector('.answers details').getBoundingClientRect().height")
    check(b.js("document.querySelector('.answer-key').checkVisibility()") is False and closed < 80,
          "the closed answers are shown (%r px)" % closed)
    # the switch, clicked as a reader would
    x, y = b.js("(() => { const e = document.querySelector('.answers summary');"
                " e.scrollIntoView({block: 'start'}); const r = e.getBoundingClientRect();"
                " return [r.left + r.width / 2, r.top + r.height / 2]; })()")
    for kind in ("mousePressed", "mouseReleased"):
        b.call("Input.dispatchMouseEvent", {"type": kind, "x": x, "y": y, "button": "left",
                                            "clickCount": 1})
    check(b.until("document.querySelector('.answers details').open"), "the switch did not open them")
    check(b.js("document.querySelector('.answers summary').innerText") == "Hide answers",
          "the open switch does not say `Hide answers`")
    opened = b.js("document.querySelector('.answers details').getBoundingClientRect().height")
    check(b.js("document.querySelector('.answer-key').checkVisibility()") is True
          and opened > closed + 200, "the open answers are not shown (%r px)" % opened)
    heads = b.js("[...document.querySelectorAll('.answer-key h4')].map(h => h.textContent)")
    check(heads == ["Q1", "Q2"], "the answers' headings: %r" % heads)
    q1 = b.js("document.querySelector('.answer-key h4 + p').textContent")
    check(q1.startswith("walks makes 4 heel strikes, all of its budget.") and "kickPwned" in q1
          and "<img" in q1, "Q1's answer as shown: %r" % q1)
    key = b.js("document.querySelector('.answer-key').innerHTML")
    check("<!--" not in key and "summary(" not in key and "a comment in a cell" not in key,
          "the key's notes on its numbers are on the page")
    cells = b.js("[...document.querySelectorAll('.answer-key td')].map(t => t.textContent)")
    check(cells == ["walks", "walking", "falls", "fell"], "the table's cells: %r" % cells)
    check(b.js("document.querySelector('.answer-key pre code').textContent").startswith(
        "build/kick run tests/page/page.lesson </script>"), "the code block is not shown as written")
    check(b.js("document.querySelectorAll('.answer-key a, .answer-key img, .answer-key script')"
               ".length") == 0, "markup in the key became elements")
    check(b.js("typeof window.kickPwned") == "undefined", "a script from the key ran")
    c.save_shot("answers.png", b.screenshot())


def test_scrubber_has_one_mark_per_strike_and_fall(c):
    b = c.browser
    b.open(c.page_url())
    check(b.until("document.getElementById('player').dataset.mode") == "frames",
          "the player did not start on the PNG frames")
    walks, falls = c.strikes("walks"), c.strikes("falls")
    check(len(walks) == 4 and len(falls) == 0, "the test lesson changed: strikes %r %r" % (walks, falls))
    n_strike = b.js("document.querySelectorAll('#player .marks .mark.strike').length")
    n_fall = b.js("document.querySelectorAll('#player .marks .mark.fall').length")
    check(n_strike == len(walks) + len(falls), "%d strike marks for %d strikes" % (n_strike, len(walks)))
    fell = [r for r in ("walks", "falls") if c.summary(r)["outcome"] == "fell"]
    check(fell == ["falls"] and n_fall == 1, "%d fall marks, runs that fell: %r" % (n_fall, fell))
    n = c.slide_frames()
    check(b.js("Number(document.getElementById('player').dataset.frames)") == n,
          "the player does not have the %d frames of slide/" % n)
    # where each mark sits: frame t * fps * slowdown of n - 1 along the track
    lefts = b.js("[...document.querySelectorAll('#player .mark.strike')].map(e => parseFloat(e.style.left))")
    dt = 1 / (30 * 0.25)
    for t, left in zip(walks, lefts):
        want = 100 * (t / dt) / (n - 1)
        check(abs(left - want) < 1e-3, "strike at t = %g s drawn at %g %%, not %g %%" % (t, left, want))
    t_end = float(c.summary("falls")["t_end"])
    left = b.js("parseFloat(document.querySelector('#player .mark.fall').style.left)")
    check(abs(left - 100 * (t_end / dt) / (n - 1)) < 1e-3, "the fall is drawn at %g %%" % left)
    # and the marks are where the track is: inside the scrubber's box
    box = b.js("(() => { const s = document.querySelector('.scrubber').getBoundingClientRect();"
               " return [...document.querySelectorAll('.mark')].every(m => {"
               " const r = m.getBoundingClientRect(), x = r.left + r.width / 2;"
               " return x >= s.left && x <= s.right && r.top < s.bottom && r.bottom > s.top; }); })()")
    check(box, "a mark lies outside the scrubber")


def test_each_run_has_its_summary_as_a_table(c):
    b = c.browser
    b.open(c.page_url())
    for run in ("walks", "falls"):
        kv = c.summary(run)
        got = b.js("Object.fromEntries([...document.querySelectorAll('#run-%s table.summary tr')]"
                   ".map(r => [r.dataset.key, r.querySelector('td').textContent]))" % run)
        check(got.get("steps") == kv["steps"], "%s: steps %r, summary.txt %r" % (run, got.get("steps"), kv["steps"]))
        check(got.get("outcome") == kv["outcome"], "%s: outcome %r" % (run, got.get("outcome")))
        # the lesson is written with g = l = 1: lengths in leg lengths, time in sqrt(l/g),
        # in the reason's sentence too (its numbers are the same)
        want = re.sub(r"(\d) s\b", "\\1 \u221a(l/g)", kv["reason"])
        check(got.get("reason") == want, "%s: reason %r, not %r" % (run, got.get("reason"), want))
        want = "%.4g l" % float(kv["distance"])
        check(got.get("distance") == want, "%s: distance %r, not %r" % (run, got.get("distance"), want))
        want = "%.4g \u221a(l/g)" % float(kv["t_end"])
        check(got.get("t_end") == want, "%s: t_end %r, not %r" % (run, got.get("t_end"), want))
        for f in ("steps.csv", "trajectory.csv", "summary.txt", "poster.png", "energy.png"):
            check(b.js("!!document.querySelector('#run-%s a[href=\"%s/%s\"]')" % (run, run, f)),
                  "%s: no link to %s" % (run, f))


def test_the_player_reads_time_in_the_lessons_units(c):
    b = c.browser
    b.open(c.page_url())
    text = b.js("document.querySelector('#player .readout').textContent")
    check(text.startswith("t = 0.000 \u221a(l/g)"), "the player's readout %r is not in sqrt(l/g)" % text)


def test_scaled_units_of_a_walker_in_si_divide_the_page_s_numbers(c):
    # g = 4 m/s^2 and l = 1 m, labelled in scaled units: one sqrt(l/g) is 0.5 s,
    # so frame 4 (3 frames of 1/7.5 s at 30 fps, slowdown 0.25: 0.4 s) reads 0.8
    out = os.path.join(c.tmp, "out-scaled")
    r = subprocess.run([c.kick, "run", c.lesson, "--run", "walks", "--set", "model.gravity=4",
                        "--set", "render.units=scaled", "--out", out],
                       cwd=c.tmp, capture_output=True, text=True, timeout=300)
    check(r.returncode == 0, "kick run: exit %d: %s" % (r.returncode, r.stderr))
    b = c.browser
    b.open("file://" + os.path.join(out, "page", "index.html"))
    for _ in range(3):
        b.key("ArrowRight")
    text = b.js("document.querySelector('#player .readout').textContent")
    check(text.startswith("t = 0.800 \u221a(l/g)"), "the player's readout %r, not t = 0.800 sqrt(l/g)" % text)
    kv = c.summary("walks", out)
    got = b.js("document.querySelector('#run-walks table.summary tr[data-key=\"t_end\"] td').textContent")
    want = "%.4g \u221a(l/g)" % (float(kv["t_end"]) / 0.5)
    check(got == want, "t_end %r, not %r (summary.txt: %s s)" % (got, want, kv["t_end"]))


def test_every_link_is_relative_and_resolves(c):
    b = c.browser
    for rel in ("page/index.html", "index.html"):
        b.open(c.page_url(rel))
        refs = b.js("[...document.querySelectorAll('[href], [src]')].map(e => e.getAttribute('href') || e.getAttribute('src'))")
        check(refs, rel + ": no links at all")
        base = os.path.dirname(os.path.join(c.out, rel))
        for ref in refs:
            check(":" not in ref and not ref.startswith("/"), "%s: a link that is not relative: %s" % (rel, ref))
            path = os.path.normpath(os.path.join(base, ref))
            check(path.startswith(c.out + os.sep), "%s: a link out of OUT: %s" % (rel, ref))
            if ref == "../kick-live.js" and not os.path.isfile(path):
                # the one script a kick built without -Dlive=enabled does not write: the
                # page then says why its live panel is off
                off = b.js("(document.querySelector('.live-off') || {}).textContent || ''")
                check("kick-live.js" in off and "-Dlive=enabled" in off,
                      "%s: no kick-live.js and the page does not say why: %r" % (rel, off))
                continue
            check(os.path.isfile(path), "%s: a link to nothing: %s" % (rel, ref))
        alts = b.js("[...document.querySelectorAll('img')].map(i => i.getAttribute('alt') || '')")
        check(alts and all(len(a) > 10 for a in alts), "%s: an image without alt text: %r" % (rel, alts))


def test_the_page_loads_nothing_from_the_network(c):
    b = c.browser
    b.events = []
    b.open(c.page_url())
    b.key("End")  # load a few frames too
    time.sleep(0.5)
    b.js("1")
    urls = [e["params"]["request"]["url"] for e in b.events
            if e.get("method") == "Network.requestWillBeSent"]
    check(urls, "no request was seen at all (the check itself is broken)")
    # data: is the page's own memory: the live panel's kick-live.js carries
    # its wasm so, and emscripten reads it back with fetch()
    bad = [u[:80] for u in urls if not u.startswith(("file://", "data:"))]
    check(not bad, "requests that are neither file:// nor data: %r" % bad)


def state(b):
    return b.js("(() => { const p = document.getElementById('player').dataset;"
                " return {frame: Number(p.frame), playing: p.playing, rate: Number(p.rate),"
                " src: document.querySelector('#player .screen img').getAttribute('src')}; })()")


def test_keys_step_seek_play_and_change_speed(c):
    b = c.browser
    b.open(c.page_url())
    n = c.slide_frames()
    s = state(b)
    check(s["frame"] == 0 and s["src"] == "slide/frame_00001.png", "start: %r" % s)
    for _ in range(3):
        b.key("ArrowRight")
    check(state(b)["frame"] == 3, "→ three times: %r" % state(b))
    check(b.until("document.querySelector('#player .screen img').getAttribute('src')"
                  " === 'slide/frame_00004.png'"), "frame 4 is not shown: %r" % state(b))
    b.key("ArrowLeft")
    check(state(b)["frame"] == 2, "←: %r" % state(b))
    b.key("End")
    check(state(b)["frame"] == n - 1, "End: %r" % state(b))
    b.key("Home")
    check(state(b)["frame"] == 0, "Home: %r" % state(b))
    b.key("l")
    check(state(b)["frame"] == 30, "l (one second at 30 fps): %r" % state(b))
    b.key("j")
    check(state(b)["frame"] == 0, "j: %r" % state(b))
    # ] and [ go from mark to mark: the fall at 0.539 s comes first, frame ceil(t / dt)
    marks = sorted([math.ceil(t * 30 * 0.25 - 1e-9) for t in c.strikes("walks")]
                   + [math.ceil(float(c.summary("falls")["t_end"]) * 30 * 0.25 - 1e-9)])
    b.key("]")
    check(state(b)["frame"] == marks[0], "]: %r, marks at %r" % (state(b), marks))
    b.key("]")
    check(state(b)["frame"] == marks[1], "] again: %r, marks at %r" % (state(b), marks))
    b.key("[")
    check(state(b)["frame"] == marks[0], "[: %r" % state(b))
    b.key("5")
    check(state(b)["frame"] == round(0.5 * (n - 1)), "5 (half way): %r" % state(b))
    b.key(">")
    check(state(b)["rate"] == 1.25, "> from 1x: %r" % state(b))
    for _ in range(3):
        b.key("<")
    check(state(b)["rate"] == 0.5, "< three times: %r" % state(b))
    for _ in range(9):
        b.key("<")
    check(state(b)["rate"] == 0.25, "the slowest speed is 0.25x: %r" % state(b))
    for _ in range(12):
        b.key(">")
    check(state(b)["rate"] == 4, "the fastest speed is 4x: %r" % state(b))
    check(b.js("document.querySelector('#player .speed').value") == "4", "the speed menu shows another speed")
    check(b.js("window.scrollY") == 0, "a key scrolled the page")


def test_space_plays_at_the_chosen_speed_and_k_pauses(c):
    b = c.browser
    b.open(c.page_url())
    rates = {}
    for rate, key_presses in ((1, []), (0.5, ["<", "<"])):
        b.key("Home")
        for k in key_presses:
            b.key(k)
        check(state(b)["rate"] == rate, "speed %r" % state(b))
        b.key(" ")
        t0 = time.time()
        check(state(b)["playing"] == "1", "space did not start playing")
        time.sleep(1.5)
        f = state(b)["frame"]
        rates[rate] = f / (time.time() - t0)
        b.key("k")
        s = state(b)
        check(s["playing"] == "0", "k did not pause: %r" % s)
        time.sleep(0.3)
        check(state(b)["frame"] == s["frame"], "the frame moves while paused")
    # 30 frames a second of playback at 1x. The page's clock starts a moment
    # before ours (10 % over), and a busy machine delays its animation frames
    # (40 % under); a player that ignored the speed would be off by 2x.
    check(18 < rates[1] <= 33, "played %.1f frames/s at 1x, not 30" % rates[1])
    check(9 < rates[0.5] <= 16.5, "played %.1f frames/s at 0.5x, not 15" % rates[0.5])
    b.key("End")
    b.key(" ")
    check(state(b)["frame"] < 3 and state(b)["playing"] == "1", "play at the end does not start over")
    b.key("k")


def test_a_click_on_a_button_leaves_space_to_play(c):
    b = c.browser
    b.open(c.page_url())
    x, y = b.js("(() => { const e = document.querySelector('#player .fwd');"
                " e.scrollIntoView({block: 'center'}); const r = e.getBoundingClientRect();"
                " return [r.left + r.width / 2, r.top + r.height / 2]; })()")
    for kind in ("mousePressed", "mouseReleased"):
        b.call("Input.dispatchMouseEvent", {"type": kind, "x": x, "y": y, "button": "left",
                                            "clickCount": 1})
    check(state(b)["frame"] == 1, "a click on the forward button: %r" % state(b))
    b.key(" ")
    s = state(b)
    check(s["playing"] == "1" and s["frame"] <= 2, "space after the click did not play: %r" % s)
    b.key("k")


def test_the_menu_shows_one_run_with_its_own_marks(c):
    b = c.browser
    b.open(c.page_url())
    labels = b.js("[...document.querySelectorAll('#player .source option')].map(o => o.textContent)")
    check(labels == ["All runs side by side", "Run walks: slide", "Run falls: slide"],
          "the menu offers %r" % labels)
    b.js("(() => { const s = document.querySelector('#player .source'); s.value = '1';"
         " s.dispatchEvent(new Event('change')); })()")
    check(state(b)["src"] == "walks/slide/frame_00001.png", "after the choice: %r" % state(b))
    marks = b.js("[...document.querySelectorAll('#player .mark')].map(m => m.className + ' ' + m.dataset.run)")
    check(marks == ["mark strike walks"] * 4, "walks' own marks: %r" % marks)
    n = len(os.listdir(os.path.join(c.out, "page", "walks", "slide")))
    check(b.js("Number(document.getElementById('player').dataset.frames)") == n,
          "walks' slide has %d frames" % n)
    b.key("End")
    check(state(b)["src"] == "walks/slide/frame_%05d.png" % n or
          b.until("document.querySelector('#player .screen img').getAttribute('src') === "
                  "'walks/slide/frame_%05d.png'" % n), "End on walks: %r" % state(b))


SCREEN = "document.querySelector('#player .screen img, #player .screen video')"


def band_and_screen(c, b, name, width, height, mobile, ready=SCREEN + ".complete"):
    b.open(c.page_url(), width, height, mobile)
    b.until(ready)
    png = b.screenshot()
    c.save_shot(name, png)
    w, h, px = png_decode(png)
    check((w, h) == (width, height), "screenshot %dx%d" % (w, h))
    for x, y in ((4, 4), (width // 2, 6), (width - 5, 4)):
        check(px[y][x] == BAND, "the header band at (%d, %d) is %r, not the theme's %r" % (x, y, px[y][x], BAND))
    r = b.js("(() => { const r = " + SCREEN + ".getBoundingClientRect();"
             " return [r.left, r.top, r.right, r.bottom]; })()")
    x0, y0, x1, y1 = (int(round(v)) for v in r)
    y1 = min(y1, height)
    check(x1 - x0 > width // 2 and y1 - y0 > 50, "the frame is not on screen: %r" % r)
    cols, dark, red, total = set(), 0, 0, 0
    for y in range(y0 + 2, y1 - 2, 2):
        for x in range(x0 + 2, x1 - 2, 2):
            p = px[y][x]
            total += 1
            cols.add(p)
            dark += sum(p) < 300
            # a walker leg in its own colour (theme leg_a green, leg_b purple)
            red += (p[1] > p[0] + 50 and p[1] > p[2] + 30) or (p[0] > p[1] + 40 and p[2] > p[1] + 50)
    check(len(cols) > 40, "the frame area has %d colours: blank?" % len(cols))
    check(dark > total // 500, "the frame area has %d dark pixels of %d: no walker or text" % (dark, total))
    check(red > 3, "no green or purple walker leg in the frame area (%d such pixels)" % red)
    return px


def test_projector_screenshot_shows_band_frame_and_controls(c):
    b = c.browser
    band_and_screen(c, b, "projector.png", 1920, 1080, False)
    check(b.js("parseFloat(getComputedStyle(document.body).fontSize)") >= 24,
          "body text under 24 px on a 1920 px projector")
    bottom = b.js("document.querySelector('#player .scrubber').getBoundingClientRect().bottom")
    top = b.js("document.querySelector('#player .screen').getBoundingClientRect().top")
    check(bottom - top <= 1080, "the frame and its scrubber do not fit on one screen")
    # The whole player, frame to the keys' legend, on one screen once scrolled
    # to: at 1920 x 1080, and in a browser window on such a screen (its
    # toolbars take some 120 px).
    for height in (1080, 960):
        b.open(c.page_url(), 1920, height, False)
        b.until(SCREEN + ".complete")
        r = b.js("(() => { const p = document.querySelector('#player');"
                 " p.scrollIntoView({block: 'start'});"
                 " const s = p.querySelector('.screen').getBoundingClientRect(),"
                 " k = p.querySelector('.controls').getBoundingClientRect(),"
                 " play = p.querySelector('.play').getBoundingClientRect();"
                 " return [s.top, s.bottom, k.bottom, play.bottom, innerHeight]; })()")
        s_top, s_bottom, k_bottom, play_bottom, inner = r
        check(s_top >= 0 and k_bottom <= inner + 0.5,
              "1920 x %d: the player runs from %.0f to %.0f px, not within the %d px screen"
              % (height, s_top, k_bottom, inner))
        check(s_bottom - s_top >= 0.6 * inner,
              "1920 x %d: the frame is only %.0f px high" % (height, s_bottom - s_top))


def test_phone_layout_fits_its_width(c):
    b = c.browser
    band_and_screen(c, b, "phone.png", 390, 844, True)
    check(b.js("document.documentElement.scrollWidth") <= 390, "the page is wider than the phone")
    check(b.js("parseFloat(getComputedStyle(document.body).fontSize)") >= 16, "body text under 16 px")
    check(b.js("document.querySelector('#player .play').getBoundingClientRect().height") >= 40,
          "the play button is too small to touch")


def test_running_one_run_keeps_the_others_on_the_page(c):
    rc, _, err = c.run_kick(c.lesson, "--run", "walks")
    check(rc == 0, "kick run --run walks: %d %s" % (rc, err))
    b = c.browser
    b.open(c.page_url())
    runs = b.js("[...document.querySelectorAll('article.run')].map(a => a.id)")
    check(runs == ["run-walks", "run-falls"], "runs on the page: %r" % runs)
    # the side-by-side showed walks as it was: gone, and the player offers the runs' own
    check(not os.path.exists(os.path.join(c.out, "page", "slide")), "OUT/page/slide/ is still there")
    labels = b.js("JSON.parse(document.getElementById('kick-data').textContent)"
                  ".sources.map(s => s.label)")
    check(labels and "All runs side by side" not in labels, "the player's sources: %r" % labels)


def test_fixpoint_afterwards_puts_its_gait_on_the_page(c):
    r = subprocess.run([c.kick, "fixpoint", c.lesson, "--run", "walks", "--out", c.out],
                       cwd=c.tmp, capture_output=True, text=True, timeout=300)
    check(r.returncode == 0, "kick fixpoint: %d %s" % (r.returncode, r.stderr))
    with open(os.path.join(c.out, "page", "walks", "fixpoint.csv")) as f:
        row = dict(zip(*[line.strip().split(",") for line in f][:2]))
    b = c.browser
    b.open(c.page_url())
    got = b.js("Object.fromEntries([...document.querySelectorAll('#run-walks table.fixpoint tr')]"
               ".map(r => [r.dataset.key, r.querySelector('td').getAttribute('title') ||"
               " r.querySelector('td').textContent]))")
    check(got.get("alpha") == row["alpha"] and got.get("stable") == row["stable"],
          "the page's gait %r, fixpoint.csv %r" % (got, row))
    check(b.js("!!document.querySelector('#run-walks a[href=\"walks/fixpoint.csv\"]')"),
          "no link to fixpoint.csv")


def test_index_lists_every_lesson_run_one_by_one(c):
    second = os.path.join(c.tmp, "second.lesson")
    with open(os.path.join(c.lesson)) as f:
        text = f.read()
    text = text.replace(TITLE, "Second lesson").split("[run falls]")[0]
    text = re.sub(r"^try = .*\n", "", text, flags=re.M)  # its edits need the run falls
    with open(second, "w") as f:
        f.write(text)
    rc, _, err = c.run_kick(second)
    check(rc == 0, "kick run second.lesson: %d %s" % (rc, err))
    b = c.browser
    b.open(c.page_url("index.html"))
    items = b.js("[...document.querySelectorAll('li.lesson')].map(l => [l.querySelector('a').getAttribute('href'),"
                 " l.querySelector('h2').textContent, l.querySelector('img').getAttribute('src')])")
    check(items == [["page/index.html", TITLE, "page/walks/poster.png"],
                    ["second/index.html", "Second lesson", "second/walks/poster.png"]],
          "the index lists %r" % items)
    check(b.until("[...document.images].every(i => i.complete && i.naturalWidth > 0)"),
          "a poster on the index did not load")
    check(b.js("typeof window.kickPwned") == "undefined", "the title's script ran on the index")


def video_state(b):
    return b.js("(() => { const p = document.getElementById('player').dataset,"
                " v = document.querySelector('#player video');"
                " return {frame: Number(p.frame), playing: p.playing, mode: p.mode,"
                " t: v && v.currentTime, rate: v && v.playbackRate, paused: v && v.paused,"
                " seeking: v && v.seeking, ready: v && v.readyState, duration: v && v.duration}; })()")


def test_the_video_plays_with_the_same_controls_when_kick_made_one(c):
    rc, _, err = c.run_kick(c.lesson, "--set", "render.pictures=slide poster mp4")
    if rc == 2 and "video" in err:
        print("note: this kick was built without video; the video player was not tried")
        return
    check(rc == 0, "kick run with mp4: %d %s" % (rc, err))
    check(os.path.isfile(os.path.join(c.out, "page", "slide.mp4")), "no OUT/page/slide.mp4")
    b = c.browser
    b.open(c.page_url())
    check(b.until("document.getElementById('player').dataset.mode === 'video' &&"
                  " document.querySelector('#player video').readyState >= 2", 10),
          "the video is not playable here: %r" % video_state(b))
    s = video_state(b)
    n = c.slide_frames()
    check(s["frame"] == 0 and abs(s["duration"] * 30 - n) <= 1,
          "the video lasts %r s for %d frames at 30 fps" % (s["duration"], n))
    check(b.js("document.querySelectorAll('#player .mark.strike').length") == 4
          and b.js("document.querySelectorAll('#player .mark.fall').length") == 1,
          "the video's scrubber lacks its marks")
    for _ in range(3):
        b.key("ArrowRight")
    # frame 3 is shown from 3/30 s to 4/30 s: the player seeks to its middle
    check(b.until("(() => { const v = document.querySelector('#player video');"
                  " return !v.seeking && Math.abs(v.currentTime - 3.5 / 30) < 0.25 / 30; })()"),
          "→ three times: %r" % video_state(b))
    b.key(">")
    check(video_state(b)["rate"] == 1.25, "> did not speed the video up: %r" % video_state(b))
    b.key(" ")
    t0 = time.time()
    check(b.until("!document.querySelector('#player video').paused"), "space did not play the video")
    time.sleep(1.2)
    s = video_state(b)
    speed = (s["t"] - 3.5 / 30) / (time.time() - t0)
    check(s["playing"] == "1" and 0.7 < speed < 1.4,
          "the video advanced %.2f s a second at 1.25x: %r" % (speed, s))
    # While it plays the counter follows the video on the page's animation frames, so it
    # may trail the video's clock by the frames a busy machine delays them (never leads it);
    # paused, it shows exactly the frame of the video's time.
    lag = s["t"] * 30 - s["frame"]
    check(-1 < lag <= 9, "the frame counter is not the video's: %r" % s)
    b.key("k")
    check(b.until("document.querySelector('#player video').paused"), "k did not pause the video")
    s = video_state(b)
    check(s["frame"] == int(s["t"] * 30), "paused, the frame counter is not the video's: %r" % s)
    band_and_screen(c, b, "video.png", 1280, 720, False,
                    "document.querySelector('#player video').readyState >= 2")
    b.key("End")
    check(video_state(b)["frame"] == n - 1, "End: %r" % video_state(b))


def test_a_video_that_does_not_play_falls_back_to_the_frames(c):
    # real videos first (the page offers what OUT holds), then spoiled in place
    rc, _, err = c.run_kick(c.lesson, "--set", "render.pictures=slide poster mp4 webm")
    if rc == 2 and "video" in err:
        print("note: this kick was built without video; the fallback was not tried")
        return
    check(rc == 0, "kick run with mp4 and webm: %d %s" % (rc, err))
    for name in ("slide.mp4", "slide.webm"):
        with open(os.path.join(c.out, "page", name), "wb") as f:
            f.write(b"not a video")
    b = c.browser
    b.open(c.page_url())
    srcs = b.js("[...document.querySelectorAll('#player video source')].map(s => s.getAttribute('src'))")
    mode = b.until("document.getElementById('player').dataset.mode === 'frames' && 'frames'", 10)
    check(mode == "frames", "the player did not fall back to the frames (video sources %r)" % srcs)
    check(b.js("!!document.querySelector('a[href=\"./slide.mp4\"]')"), "no link to the lesson's slide.mp4")
    for name in ("slide.mp4", "slide.webm"):
        os.unlink(os.path.join(c.out, "page", name))


def test_a_page_that_cannot_be_written_fails_the_run_and_says_why(c):
    page = os.path.join(c.out, "page", "index.html")
    os.unlink(page)
    os.mkdir(page)
    os.mkdir(os.path.join(page, "keep"))  # a folder that is not empty: rename cannot replace it
    rc, _, err = c.run_kick(c.lesson, "--run", "falls")
    check(rc == 1, "exit %d, not 1" % rc)
    check("page/index.html: cannot put the page in place" in err, "stderr: %r" % err)
    left = [n for n in os.listdir(os.path.join(c.out, "page")) if ".tmp" in n]
    check(not left, "temporary files left: %r" % left)
    shutil.rmtree(page)


def main():
    exe = find_chromium()
    if not exe:
        print("SKIP: headless Chromium is not installed, so the lesson page was not tried in a "
              "browser (Debian: apt-get install chromium; or set KICK_CHROMIUM)")
        return SKIP
    c = Ctx()
    tests = [v for k, v in globals().items() if k.startswith("test_")]
    failed = 0
    try:
        for t in tests:
            if t is not tests[0] and c.browser is None:
                c.browser = Browser(exe)
            try:
                t(c)
                print("ok   %s" % t.__name__)
            except (Failed, RuntimeError, TimeoutError, OSError) as e:
                failed += 1
                print("FAIL %s: %s" % (t.__name__, e))
    finally:
        if c.browser:
            c.browser.close()
        shutil.rmtree(c.tmp, ignore_errors=True)
    print("%d of %d passed" % (len(tests) - failed, len(tests)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
