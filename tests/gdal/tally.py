"""The pass/fail tally the GDAL check scripts share."""

import sys

COUNT = {"passed": 0, "failed": 0}


def check(name, ok, detail="", verbose=False):
    """Counts one check; prints failures (and, when `verbose`, passes)."""
    if ok:
        COUNT["passed"] += 1
        if verbose:
            print(f"ok   {name}")
    else:
        COUNT["failed"] += 1
        print(f"FAIL {name}: {detail}")


def finish():
    """Prints the tally and exits non-zero when a check failed."""
    print(f"{COUNT['passed']} passed, {COUNT['failed']} failed")
    sys.exit(1 if COUNT["failed"] else 0)
