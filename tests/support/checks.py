"""The verdict lines of the Python test scripts: `ok: ...` for each check that holds, `FAIL: ...`
and exit status 1 at the first that does not (ctest shows the output of a failed test)."""

import sys


def fail(msg):
    print("FAIL: " + msg, flush=True)
    sys.exit(1)


def check(cond, msg):
    if not cond:
        fail(msg)
    print("ok: " + msg, flush=True)


class Checks:
    """Checks that all run, for a script that reports every fault at once: each call prints
    `ok    NAME` or `FAIL  NAME: DETAIL`; verdict() prints how many hold, names the failed ones and
    returns the exit status (0 when all hold, else 1)."""

    def __init__(self):
        self.results = []

    def __call__(self, name, ok, detail=""):
        self.results.append((name, bool(ok)))
        print(("ok    " + name) if ok else (f"FAIL  {name}" + (f": {detail}" if detail != "" else "")), flush=True)

    def verdict(self):
        failed = [n for n, ok in self.results if not ok]
        print(f"{len(self.results) - len(failed)} of {len(self.results)} checks pass")
        for n in failed:
            print("FAILED: " + n)
        return 1 if failed else 0
