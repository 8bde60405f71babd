#!/usr/bin/env python3
"""check_docs.py SOURCE_ROOT - the documentation holds together.

- README.md is a front door: at most 200 lines, and it links every file of docs/.
- Every relative link in README.md, docs/*.md and lessons/README.md reaches a file
  that exists, and a link's #anchor a heading of that file (GitHub's slugs).
- Every repository path a document names in backticks (`src/model/drive.h`,
  `tests/analysis/`, `src/model/drive_*.c`, `model/drive.h` from src/, or a source
  file by its name, `drive_hip.c`) exists, so a file that moves takes its
  documentation with it.
- Every identifier with an underscore a document names in backticks (`kick_drives_init`,
  `drive_table`) is a word of the code.
- docs/design.md gives every CSV header the code writes (`kick_*_header`) exactly.
- Every comment in src/ and tests/ that cites a document by section
  (docs/design.md, "Output (stable)") names a heading that document has, and none
  cites a design.md that is not docs/design.md.
Prints every failure and exits 1 if there was one."""
import glob
import os
import re
import sys

root = sys.argv[1] if len(sys.argv) > 1 else "."
os.chdir(root)
failures = []


def fail(msg):
    failures.append(msg)


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def strip_code_blocks(text):
    """The text outside fenced code blocks (links and paths inside them are examples)."""
    return re.sub(r"^```.*?^```", "", text, flags=re.S | re.M)


def slug(heading):
    """GitHub's anchor for a heading: lower case, punctuation dropped, spaces to -."""
    s = heading.strip().lower()
    s = re.sub(r"[^\w\- ]", "", s)
    return s.replace(" ", "-")


def headings(path):
    return [m.group(2) for m in re.finditer(r"^(#+)\s+(.*?)\s*$", strip_code_blocks(read(path)), re.M)]


def anchors(path):
    seen, out = {}, set()
    for h in headings(path):
        s = slug(h.replace("`", ""))
        n = seen.get(s, 0)
        seen[s] = n + 1
        out.add(s if n == 0 else "%s-%d" % (s, n))
    return out


docs = sorted(glob.glob("docs/*.md"))
pages = ["README.md", "lessons/README.md"] + docs

# README: short, and the door to every document
readme = read("README.md")
lines = readme.count("\n")
if lines > 200:
    fail("README.md: %d lines, at most 200: move the detail to a file of docs/" % lines)
for d in docs:
    if not re.search(r"\]\(%s(#[^)]*)?\)" % re.escape(d), readme):
        fail("README.md: no link to %s (every file of docs/ is linked from the README)" % d)

# links
for page in pages:
    text = strip_code_blocks(read(page))
    here = os.path.dirname(page)
    for m in re.finditer(r"\]\(([^)\s]+)\)", text):
        target = m.group(1)
        if re.match(r"[a-z]+:", target):
            continue  # http:, https:, mailto:
        path, _, anchor = target.partition("#")
        full = os.path.normpath(os.path.join(here, path)) if path else page
        if not os.path.exists(full):
            fail("%s: link to %s, which does not exist" % (page, target))
            continue
        if anchor and full.endswith(".md") and anchor not in anchors(full):
            fail("%s: link to %s: %s has no heading with the anchor #%s" % (page, target, full, anchor))

# repository paths named in backticks: from the root (`src/model/drive.h`), from
# src/ (`model/drive.h`), or a source file by its name alone (`drive_hip.c`)
PATH = re.compile(r"`((?:src|tests|lessons|assets|docs|\.ci)/[^`\s]*)`")
SRC_PATH = re.compile(r"`([a-z_]+/[\w*]+\.[ch])`")
SRC_NAME = re.compile(r"`([\w*]+\.[ch])`")
sources = {os.path.basename(f) for f in glob.glob("src/**/*.[ch]", recursive=True)
           + glob.glob("tests/**/*.[ch]", recursive=True)}
for page in pages:
    text = read(page)
    for m in PATH.finditer(text):
        p = m.group(1).rstrip(".,;:")
        if re.search(r"[<>{}]|NAME|\.\.\.", p):
            continue  # a pattern such as tests/lesson/bad/<name>.lesson
        if not glob.glob(p):
            fail("%s: names `%s`, which does not exist" % (page, p))
    for m in SRC_PATH.finditer(text):
        p = m.group(1)
        if not glob.glob("src/" + p) and not glob.glob(p):
            fail("%s: names `%s`, which is not in src/" % (page, p))
    made_up = [w.lower() for m in re.finditer(r"<!--\s*hypothetical:([^>]*)-->", text)
               for w in re.split(r"[\s,]+", m.group(1)) if w]
    for m in SRC_NAME.finditer(text):
        name = m.group(1)
        if any(w in name.lower() for w in made_up):
            continue
        if not any(re.fullmatch(name.replace(".", r"\.").replace("*", r"\w*"), s) for s in sources):
            fail("%s: names `%s`, which is no file of src/ or tests/" % (page, name))

# identifiers named in backticks (`kick_drives_init`, `drive_table`, `limits[]`): every
# one with an underscore is a word of the code, so a renamed function takes its
# documentation with it. A document's examples of what a reader would add (a drive
# `[ankle]`) are declared in it as <!-- hypothetical: ankle gait --> and not looked for.
code_files = (glob.glob("src/**/*.[ch]", recursive=True) + glob.glob("tests/**/*.[ch]", recursive=True)
              + glob.glob("tests/**/*.py", recursive=True) + glob.glob("tests/**/*.sh", recursive=True)
              + glob.glob("**/meson.build", recursive=True) + glob.glob(".ci/*")
              + glob.glob("web/*"))
words = set()
for f in code_files:
    if os.path.isfile(f):
        words |= set(re.findall(r"\w+", read(f)))
IDENT = re.compile(r"`(?:struct |enum )?([A-Za-z_]\w*_\w*)(?:\[\]|\(\))?`")
for page in pages:
    text = read(page)
    made_up = [w.lower() for m in re.finditer(r"<!--\s*hypothetical:([^>]*)-->", text)
               for w in re.split(r"[\s,]+", m.group(1)) if w]
    for m in IDENT.finditer(text):
        name = m.group(1)
        if any(w in name.lower() for w in made_up):
            continue
        if name not in words:
            fail("%s: names `%s`, which is no word of the code" % (page, name))

# the stable headers: each `const char kick_NAME_header[]` of the code is in
# docs/design.md, "Output (stable)", exactly
design = read("docs/design.md")
for f in glob.glob("src/**/*.c", recursive=True):
    for m in re.finditer(r"const char (kick_\w+_header)\[\]\s*=\s*((?:\s*\"[^\"]*\")+)\s*;", read(f)):
        header = "".join(re.findall(r'"([^"]*)"', m.group(2)))
        if "`%s`" % header not in design:
            fail("docs/design.md: %s (%s) is `%s`, which the Output section does not give"
                 % (m.group(1), f, header))

# section citations in comments
CITE = re.compile(r"((?:docs/)?[\w-]+\.md)[,:]?\s*\(?\s*\"([^\"]+)\"")
BARE = re.compile(r"(?<![\w/])design\.md")
for f in sorted(glob.glob("src/**/*.[ch]", recursive=True) + glob.glob("tests/**/*.[ch]", recursive=True)
                + glob.glob("tests/**/*.sh", recursive=True) + glob.glob("tests/**/*.py", recursive=True)):
    if f.endswith("check_docs.py"):
        continue
    raw = read(f)
    if f.endswith((".c", ".h")):
        comments = re.findall(r"/\*.*?\*/|//[^\n]*", raw, re.S)
    else:
        comments = [" ".join(re.findall(r"#[^\n]*", raw))]
    # each comment joined across its lines: drop the leading " * ", "# " of each line
    text = "\n".join(re.sub(r"\n\s*(?:\*|#|//)?\s*", " ", c) for c in comments)
    for m in BARE.finditer(text):
        fail("%s: cites design.md: cite docs/design.md (the design notes live there)" % f)
    for m in CITE.finditer(text):
        doc, title = m.group(1), m.group(2)
        if not doc.startswith("docs/") or not os.path.exists(doc):
            continue
        want = title.strip().lower()
        have = [re.sub(r"^[\d.]+\s+", "", h.replace("`", "")).lower() for h in headings(doc)]
        if not any(h.startswith(want) for h in have):
            fail("%s: cites %s, \"%s\": %s has no such heading" % (f, doc, title, doc))

for msg in failures:
    print(msg)
sys.exit(1 if failures else 0)
