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
