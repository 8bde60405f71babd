#!/usr/bin/env python3
"""bench_live.py - kick live's speed and size (issue 36): `meson test -C build
--benchmark live_speed` (not part of the test run). In Debian's headless
Chromium, on lesson 4's page opened from file://: the first results after the
page opens (the module's compilation included), then N edits of
pushoff.impulse typed into the editor, each from the edit to its tables
shown (the panel's data-ms, its 40 ms typing pause included) and kick's part
of it (data-compute-ms: parse, simulate, write); and the size of
kick-live.js, as it is and gzipped. Prints medians and ranges.
Environment: KICK_BIN, KICK_SOURCE_ROOT, KICK_LIVE_JS, BENCH_EDITS (10).
"""
import gzip
import os
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import test_live_page as t  # noqa: E402


def main():
    exe = t.find_chromium()
    if not exe:
        print("SKIP: no chromium")
        return t.SKIP
    c = t.Ctx()
    n = int(os.environ.get("BENCH_EDITS", "10"))
    bundle = open(os.environ["KICK_LIVE_JS"], "rb").read()
    print(f"kick-live.js: {len(bundle) / 1e3:.0f} kB, {len(gzip.compress(bundle, 9)) / 1e3:.0f} kB "
          "gzipped")
    try:
        c.kick_run("--set", "render.pictures=poster")
        c.browser = b = t.Browser(exe)
        b.open(c.url())
        p = t.wait_runs(b, 1)
        print(f"first results after the page opened: {p['ms']:.0f} ms")
        shown, kick = [], []
        old = t.OLD
        for i in range(n):
            new = f"pushoff.impulse = 0.6{i + 1}"
            t.type_over(b, old, new)
            old = new
            p = t.wait_runs(b, i + 2)
            t.check(p["state"] == "ok", f"edit {i}: {p}")
            shown.append(p["ms"])
            kick.append(p["kick_ms"])
        for what, v in (("edit to tables shown", shown), ("of which kick", kick)):
            print(f"{what}: median {statistics.median(v):.0f} ms, {min(v):.0f} to {max(v):.0f} ms "
                  f"over {n} edits")
    finally:
        if c.browser:
            c.browser.close()
        t.shutil.rmtree(c.tmp, ignore_errors=True)
    print(f"load average: {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    return 0


if __name__ == "__main__":
    sys.exit(main())
