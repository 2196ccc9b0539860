#!/usr/bin/env python3
"""docs_check.py SOURCE_DIR (ctest docs_guide): the README is a guide and
the references beside the code are reachable from it.

- README.md has at most 300 lines;
- its "## Quick start" section's first sh block holds exactly two commands
  (the ones .ci/run extracts and runs verbatim), the second running the
  fast test tier;
- every relative link in README.md, src/README.md, src/cli/COMMANDS.md,
  tests/README.md and problems/README.md names a file that exists, and a
  link's #anchor names a heading of its target (GitHub's slugs);
- the README links to each of those references and to src/MODEL.md.

Prints one line per check and "N passed, M failed"; exit 1 on a failure."""
import os
import re
import sys

ROOT = sys.argv[1]
DOCS = ["README.md", "src/README.md", "src/cli/COMMANDS.md", "tests/README.md", "problems/README.md"]
passed = failed = 0


def check(ok, what):
    global passed, failed
    print(("ok   " if ok else "FAIL ") + what)
    passed += bool(ok)
    failed += not ok


def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation but '-' and
    '_' dropped, spaces to '-'."""
    text = heading.strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path):
    found, fence = set(), False
    for line in open(path, encoding="utf-8"):
        if line.startswith("```"):
            fence = not fence
        elif not fence and line.startswith("#"):
            found.add(slug(line.lstrip("#")))
    return found


def without_code(text):
    text = re.sub(r"```.*?```", "", text, flags=re.S)
    return re.sub(r"`[^`\n]*`", "", text)


readme = open(os.path.join(ROOT, "README.md"), encoding="utf-8").read()
lines = readme.count("\n")
check(lines <= 300, "README.md has %d lines, at most 300" % lines)
m = re.search(r"^## Quick start.*?^```sh\n(.*?)^```", readme, re.S | re.M)
commands = [c for c in (m.group(1).splitlines() if m else []) if c.strip()]
check(len(commands) == 2, "the quick start's first sh block has 2 commands (%d)" % len(commands))
check(len(commands) == 2 and "-L fast" in commands[1],
      "the quick start's second command runs the fast tier")

for doc in DOCS:
    path = os.path.join(ROOT, doc)
    if not os.path.exists(path):
        check(False, "%s exists" % doc)
        continue
    text = without_code(open(path, encoding="utf-8").read())
    for target in re.findall(r"\]\(([^)\s]+)\)", text):
        if re.match(r"[a-z]+:", target):
            continue  # a URL
        file_part, _, anchor = target.partition("#")
        resolved = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) if file_part else path
        exists = os.path.exists(resolved)
        check(exists, "%s links to %s, which exists" % (doc, target))
        if exists and anchor and resolved.endswith(".md"):
            check(anchor in anchors(resolved), "%s: #%s is a heading of %s" % (
                doc, anchor, os.path.relpath(resolved, ROOT)))

for reference in ["src/cli/COMMANDS.md", "problems/README.md", "tests/README.md", "src/README.md",
                  "src/MODEL.md"]:
    check("](%s)" % reference in readme, "README.md links to %s" % reference)

print("%d passed, %d failed" % (passed, failed))
sys.exit(1 if failed else 0)
