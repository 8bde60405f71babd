#!/usr/bin/env python3
"""test_answers.py - every lesson's answer key agrees with what kick gives.

lessons/answers/<lesson>.md answers each question of the lesson under a
heading `## Q1`, `## Q2`, ... in plain prose, with the commands that give its
numbers in ```sh blocks. Each number (or word) the text takes from kick's
outputs carries an HTML comment right after it, invisible when the Markdown
is shown, that says where it comes from:

    The strike comes at t = 0.361<!-- csv("figure3/steps.csv", "t", 1) | %.3f --> s

The comment holds a Python expression over the outputs (the helpers below;
paths are relative to OUT/<lesson>/) and, after ` | `, how to write it: a
printf format (`%.3f`, `%d`, `%.2e`), `%s` for a word, or `~` for "the text
contains it". The text it checks is the word right before the comment, or
the whole `code span` when the comment follows one. The test reads the file
from the top as a student would: it runs each command of a ```sh block (its
`build/kick` is the binary under test, with `--out` a fresh folder) when it
comes to it, and checks each comment against the outputs as they are at
that point; a command must exit 0 unless its line ends `# exits N`.

It also holds the lesson and its key to each other:
- every `Q<n>.` of the lesson's questions has its `## Q<n>` and no other;
- every answer checks at least one number, unless it says which output it
  waits for, `<!-- wanted: ... -->` (listed, not failed);
- every suggested edit of the lesson ([lesson] try) is run by a command of
  the key whose --set options are exactly its edits, and at least one
  number is checked after that command (before the next one): so each edit
  is tested to give what the key says it will.

Environment: KICK_BIN, KICK_SOURCE_ROOT; arguments: lesson stems to check
(default: every lesson with an answer key; every lesson must have one).
"""
import csv
import math
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

COMMENT = re.compile(r"<!--(.*?)-->", re.S)
# Lessons whose answer key is still to be written (issue 32): each is listed
# when the test runs; every other lesson must have one.
KEYLESS = set()
WORD = re.compile(r"[0-9A-Za-z_.%+\-]+$")


# ---- the lesson file: its questions and suggested edits ------------------

def lesson_section(path):
    """[lesson]'s keys with their continuation lines, as inih reads them:
    `key = value`, indented lines continue it, `;` and `#` lines and inline
    ` ;` comments are skipped. Returns {key: [(line, text), ...]}."""
    keys, section, key = {}, None, None
    with open(path, encoding="utf-8") as f:
        for no, raw in enumerate(f, 1):
            line = raw.rstrip("\r\n")
            body = re.sub(r"\s;.*$", "", line)
            stripped = body.strip()
            if not stripped or stripped[0] in ";#":
                continue
            if stripped.startswith("["):
                section, key = stripped.strip("[]").strip(), None
                continue
            if section != "lesson":
                continue
            if line[0].isspace() and key:
                keys[key].append((no, stripped))
            elif "=" in stripped:
                key, value = (s.strip() for s in stripped.split("=", 1))
                keys[key] = [(no, value)] if value else []
    return keys


def tries(path):
    """The suggested edits: [(line, text, sorted edits as --set takes them)]."""
    out, lines, pending = [], [], None
    for no, text in lesson_section(path).get("try", []):
        # a line that ends with `,` goes on with the same try on the next
        pending = (pending[0], pending[1] + " " + text) if pending else (no, text)
        if not text.endswith(","):
            lines.append(pending)
            pending = None
    for no, text in lines + ([pending] if pending else []):
        for one in text.split("|"):
            if one.strip():
                edits = sorted(re.sub(r"\s*=\s*", "=", e.strip(), count=1)
                               for e in one.split(","))
                out.append((no, one.strip(), edits))
    return out


def questions(path):
    text = " ".join(t for _, t in lesson_section(path).get("questions", []))
    return re.findall(r"(?:^|\s)(Q\d+)\.\s", " " + text)


# ---- what the comments may call ------------------------------------------

class Outputs:
    def __init__(self, root, stem):
        self.root, self.stem, self.stdout = root, stem, ""

    def path(self, rel):
        return os.path.join(self.root, self.stem, rel)

    def rows(self, rel):
        """The rows of a CSV file as dicts, numbers as floats."""
        with open(self.path(rel), newline="") as f:
            return [{k: number(v) for k, v in row.items()} for row in csv.DictReader(f)]

    def csv(self, rel, column, row):
        """Column COLUMN of data row ROW (1 the first, -1 the last)."""
        rows = self.rows(rel)
        r = rows[row - 1] if row > 0 else rows[row]
        if column not in r:
            raise KeyError(f"{rel} has no column {column}")
        return r[column]

    def col(self, rel, column):
        return [r[column] for r in self.rows(rel)]

    def summary(self, run, key):
        """KEY of RUN/summary.txt (a number when it reads as one)."""
        with open(self.path(os.path.join(run, "summary.txt"))) as f:
            for line in f:
                k, sep, v = line.rstrip("\n").partition(" = ")
                if sep and k == key:
                    return number(v)
        raise KeyError(f"{run}/summary.txt has no {key}")

    def fix(self, run, column):
        """COLUMN of RUN/fixpoint.csv."""
        return self.csv(os.path.join(run, "fixpoint.csv"), column, 1)

    def out(self, pattern, group=1):
        """GROUP of the first match of PATTERN in the last command's stdout."""
        m = re.search(pattern, self.stdout, re.M)
        if not m:
            raise KeyError(f"the last command printed nothing like /{pattern}/")
        return number(m.group(group))

    def namespace(self):
        ns = {name: getattr(self, name) for name in ("rows", "csv", "col", "summary", "fix",
                                                      "out")}
        ns.update(abs=abs, min=min, max=max, len=len, sum=sum, round=round, sorted=sorted, range=range, zip=zip,
                  any=any, all=all, int=int, float=float, str=str, isnan=math.isnan,
                  count=lambda xs: sum(1 for x in xs if x), mean=lambda xs: sum(xs) / len(xs),
                  sqrt=math.sqrt, cos=math.cos, sin=math.sin, tan=math.tan, atan=math.atan,
                  pi=math.pi, nan=math.nan, hypot=math.hypot, log=math.log, exp=math.exp)
        return ns


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return text


def written(value, fmt):
    if fmt == "%d":
        return "%d" % round(value)
    if fmt == "%s":
        return str(value)
    return fmt % value


def checked_text(before):
    """The word right before a comment, or the `code span` it follows."""
    if before.endswith("`"):
        start = before.rfind("`", 0, len(before) - 1)
        return before[start + 1:-1] if start >= 0 else ""
    m = WORD.search(before)
    return m.group(0) if m else ""


# ---- one answer key ------------------------------------------------------

def check(stem, kick, src, out_root):
    lesson = os.path.join(src, "lessons", stem + ".lesson")
    key = os.path.join(src, "lessons", "answers", stem + ".md")
    text = open(key, encoding="utf-8").read()
    problems, wanted = [], []
    outputs = Outputs(out_root, stem)

    # the pieces in file order: commands (from ```sh blocks), headings, comments
    events = []
    for m in re.finditer(r"^```sh\n(.*?)^```", text, re.S | re.M):
        offset = m.start(1)
        for line in m.group(1).splitlines(keepends=True):
            if line.strip().startswith("build/kick "):
                events.append((offset, "command", line.strip()))
            offset += len(line)
    for m in re.finditer(r"^## (Q\d+)\b", text, re.M):
        events.append((m.start(), "question", m.group(1)))
    for m in COMMENT.finditer(text):
        events.append((m.start(), "comment", (m.group(1).strip(), text[:m.start()])))
    events.sort(key=lambda e: e[0])

    def where(pos):
        return f"{key}:{text.count(chr(10), 0, pos) + 1}"

    asked = questions(lesson)
    answered = [e[2] for e in events if e[1] == "question"]
    if asked != answered:
        problems.append(f"{key}: answers {answered}, the lesson asks {asked}")

    checks_in = {q: 0 for q in answered}
    wanted_in = {q: 0 for q in answered}
    runs = []  # [(sorted --set edits, checks after it)]
    current = None
    ns = outputs.namespace()
    for pos, kind, what in events:
        if kind == "question":
            current = what
        elif kind == "command":
            words = shlex.split(what, comments=False)
            status = 0
            if "#" in words:
                tail = words[words.index("#"):]
                words = words[:words.index("#")]
                m = re.match(r"#\s*exits?\s+(\d+)", " ".join(tail))
                status = int(m.group(1)) if m else 0
            sets = sorted(words[i + 1] for i, w in enumerate(words) if w == "--set")
            args = [kick] + words[1:] + ["--out", out_root]
            p = subprocess.run(args, cwd=src, capture_output=True, text=True)
            outputs.stdout = p.stdout
            if p.returncode != status:
                problems.append(f"{where(pos)}: `{what}` exited {p.returncode}, the key says "
                                f"{status}:\n{p.stderr.strip()[:600]}")
            runs.append([sets, 0])
        elif what[0].startswith("wanted:"):
            wanted.append(f"{stem} {current}: {what[0]}")
            if current:
                wanted_in[current] += 1
        else:
            expr, _, fmt = what[0].rpartition(" | ")
            if not expr:
                problems.append(f"{where(pos)}: `<!-- {what[0]} -->` has no ` | FORMAT`")
                continue
            fmt = fmt.strip()
            shown = checked_text(what[1])
            try:
                value = eval(expr, dict(ns, __builtins__={}))  # the repository's own text
                good = (str(value) in shown or shown in str(value)) if fmt == "~" \
                    else written(value, fmt) == shown
                got = str(value) if fmt == "~" else written(value, fmt)
            except Exception as e:  # a missing file, column or key: say which
                good, got = False, f"{type(e).__name__}: {e}"
            if not good:
                problems.append(f"{where(pos)}: the text says `{shown}`, the outputs give "
                                f"`{got}` ({expr})")
            if current:
                checks_in[current] += 1
            if runs:
                runs[-1][1] += 1

    for q in answered:
        if not checks_in[q] and not wanted_in[q]:
            problems.append(f"{key}: {q} checks no number of kick's outputs")
    for line, shown, edits in tries(lesson):
        run = [r for r in runs if r[0] == edits]
        if not run:
            problems.append(f"{lesson}:{line}: the suggested edit `{shown}` is run by no "
                            f"command of {key} (one with --set {' --set '.join(edits)})")
        elif not any(r[1] for r in run):
            problems.append(f"{key}: nothing is checked after the command that makes the "
                            f"suggested edit `{shown}`")
    n_checks = sum(checks_in.values())
    return problems, wanted, n_checks


def main():
    kick, src = os.environ.get("KICK_BIN"), os.environ.get("KICK_SOURCE_ROOT")
    if not kick or not src:
        print("KICK_BIN and KICK_SOURCE_ROOT must be set")
        return 1
    lessons = sorted(f[:-7] for f in os.listdir(os.path.join(src, "lessons"))
                     if f.endswith(".lesson"))
    stems = sys.argv[1:] or lessons
    problems, wanted = [], []
    for stem in stems:
        if not os.path.exists(os.path.join(src, "lessons", "answers", stem + ".md")):
            # while the keys are being written: listed, not failed (see KEYLESS)
            (problems if stem not in KEYLESS else wanted).append(
                f"lessons/answers/{stem}.md: no answer key for lessons/{stem}.lesson")
            continue
        out_root = tempfile.mkdtemp(prefix="kick-answers-")
        try:
            p, w, n = check(stem, kick, src, out_root)
        finally:
            shutil.rmtree(out_root, ignore_errors=True)
        print(f"{stem}: {n} numbers checked, {len(p)} problem{'s' * (len(p) != 1)}")
        problems += p
        wanted += w
    for w in wanted:
        print("waiting for an output:", w)
    for p in problems:
        print("FAIL", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
