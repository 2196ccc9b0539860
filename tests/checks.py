"""checks.py: what the Python test scripts share: one line per check
("ok   ..." or "FAIL ..."), their count, and running the program under
test."""
import subprocess


class Checks:
    """Counts checks; `summary()` prints "N passed, N failed" and gives
    the exit status (1 when a check failed)."""

    def __init__(self, tether):
        self.tether = tether
        self.passed = 0
        self.failed = 0

    def check(self, ok, what):
        if ok:
            self.passed += 1
            print("ok   " + what, flush=True)
        else:
            self.failed += 1
            print("FAIL " + what, flush=True)

    def run(self, *args):
        """The program under test with `args`: (exit code, stdout, stderr)."""
        p = subprocess.run([self.tether] + list(args), capture_output=True, text=True)
        return p.returncode, p.stdout, p.stderr

    def summary(self):
        print(f"{self.passed} passed, {self.failed} failed")
        return 1 if self.failed else 0
