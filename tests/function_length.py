#!/usr/bin/env python3
"""function_length.py SRC: no function of the library or the CLI is longer
than LIMIT lines.

A function is measured from the first line of its definition (at column 0:
the return type and name) to its closing "}" at column 0, both included.
Prints one line per file, "ok" or "FAIL" naming the long functions, and
ends with "N passed, N failed".

ALLOWED holds files still being split (paths relative to SRC; empty now):
their long functions are listed but do not fail the check.  It must
stay empty.
"""
import os
import re
import sys

LIMIT = 150

ALLOWED = set()

NOT_FUNCTION = re.compile(r"^(typedef|struct|enum|union)\b")

passed = failed = 0


def check(ok, text):
    global passed, failed
    if ok:
        passed += 1
        print("ok   " + text)
    else:
        failed += 1
        print("FAIL " + text)


def functions(path):
    """(name, first line, length in lines) of every function defined at
    the top level of a C file."""
    lines = open(path, encoding="utf-8").read().split("\n")
    found = []
    i = 0
    while i < len(lines):
        line = lines[i]
        if not line.endswith("{") or line.startswith("#"):
            i += 1
            continue
        # the head: back over the indented continuation lines of a long
        # parameter list to the line at column 0
        head = i
        while head > 0 and lines[head][:1].isspace():
            head -= 1
        text = " ".join(l.strip() for l in lines[head:i + 1])
        if lines[head][:1].isspace() or not lines[head] or "(" not in text or "=" in text or \
                NOT_FUNCTION.match(text) or lines[head].startswith(("}", "/", "*")):
            i += 1
            continue
        end = i + 1
        while end < len(lines) and not lines[end].startswith("}"):
            end += 1
        names = re.findall(r"([A-Za-z_]\w*)\s*\(", text)
        found.append((names[0] if names else "?", head + 1, end - head + 1))
        i = end + 1
    return found


def planted(folder):
    """A source folder with one function one line too long."""
    body = "\n".join("  x += %d;" % k for k in range(LIMIT - 4))
    with open(os.path.join(folder, "planted.c"), "w", encoding="utf-8") as f:
        f.write("static const int table[] = {\n  1,\n};\n"
                "typedef struct {\n  int x;\n} pair;\n"
                "static int fits(int x) {\n%s\n  return x;\n}\n"
                "static int too_long(int x,\n                    int y) {\n%s\n  return x + y;\n}\n"
                % (body + "\n  x += 1;", body + "\n  y += 1;"))


def self_test():
    import io
    import contextlib
    import tempfile
    with tempfile.TemporaryDirectory() as folder:
        planted(folder)
        found = {name: length for name, _, length in functions(os.path.join(folder, "planted.c"))}
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            status = check_folder(folder)
    ok = (found == {"fits": LIMIT, "too_long": LIMIT + 1} and status == 1 and
          "FAIL planted.c: longer than %d lines: too_long (line 157, %d lines)" % (LIMIT, LIMIT + 1)
          in out.getvalue())
    for line in out.getvalue().splitlines():
        print("     | " + line)
    print("%s the planted function of %d lines fails the check, the one of %d passes (%s)" % (
        "ok  " if ok else "FAIL", LIMIT + 1, LIMIT, found))
    print("%d passed, %d failed" % (int(ok), int(not ok)))
    return 0 if ok else 1


def main():
    if sys.argv[1] == "--self-test":
        return self_test()
    return check_folder(sys.argv[1])


def check_folder(src):
    global passed, failed
    passed = failed = 0
    files = []
    for root, _, names in os.walk(src):
        files += [os.path.join(root, n) for n in names if n.endswith(".c")]
    for f in sorted(files):
        rel = os.path.relpath(f, src)
        measured = functions(f)
        long_ones = [x for x in measured if x[2] > LIMIT]
        listed = ", ".join("%s (line %d, %d lines)" % x for x in long_ones)
        if long_ones and rel in ALLOWED:
            check(True, "%s: allowed for now, still being split: %s" % (rel, listed))
        elif long_ones:
            check(False, "%s: longer than %d lines: %s" % (rel, LIMIT, listed))
        else:
            check(True, "%s: %d functions, none over %d lines" % (rel, len(measured), LIMIT))
    print("%d passed, %d failed" % (passed, failed))
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
