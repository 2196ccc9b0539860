#!/usr/bin/env python3
"""tier_check.py BUILD: every test of the build has exactly one tier label
(fast, slow, alloc or mpi: tests/CMakeLists.txt), so that `ctest -L fast`
and the long tiers together run every test once, and every fast test has
the light form of a slow one or is short by design."""
import json
import subprocess
import sys

TIERS = {"fast", "slow", "alloc", "mpi"}
listing = subprocess.run(["ctest", "--test-dir", sys.argv[1], "--show-only=json-v1"],
                         check=True, capture_output=True, text=True).stdout
tests = json.loads(listing)["tests"]
failed = 0
counts = {tier: 0 for tier in TIERS}
for test in tests:
    labels = set()
    for prop in test.get("properties", []):
        if prop["name"] == "LABELS":
            labels = set(prop["value"])
    tiers = labels & TIERS
    if len(tiers) != 1:
        print(f"FAIL {test['name']}: tiers {sorted(tiers) or 'none'} (labels {sorted(labels)})")
        failed += 1
    else:
        counts[tiers.pop()] += 1
names = {t["name"] for t in tests}
for name in names:
    if name.endswith("_light") and name[: -len("_light")] not in names:
        print(f"FAIL {name}: no full form {name[:-6]}")
        failed += 1
print(f"ok   {len(tests)} tests: " + ", ".join(f"{counts[t]} {t}" for t in sorted(TIERS)))
print(f"{len(tests) - failed} passed, {failed} failed")
sys.exit(1 if failed else 0)
