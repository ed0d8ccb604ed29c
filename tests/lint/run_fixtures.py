#!/usr/bin/env python3
"""Runs tools/lint on each small tree under tests/lint/fixtures/ and compares with its expect.txt.

expect.txt: the first line is `exit N`, the status the lint must end with; each line after it is
a text that some line of the lint's output must hold, or, after a `!`, a text that none may hold.
A fixture is a tree laid out as the course is (common/, chapters/, exercises/), as small as the
rule it shows allows.
"""

import subprocess
import sys
from pathlib import Path

here = Path(__file__).resolve().parent
lint = here.parent.parent / "tools" / "lint"


def check(fixture):
    """The ways `fixture`'s run differs from its expect.txt (empty when it does not)."""
    expect = (fixture / "expect.txt").read_text().splitlines()
    want_status = int(expect[0].split()[1])
    run = subprocess.run([sys.executable, str(lint), "--root", str(fixture)],
                         capture_output=True, text=True, timeout=60)
    out = run.stdout + run.stderr
    wrong = []
    if run.returncode != want_status:
        wrong.append(f"the lint ended with {run.returncode}, not {want_status}")
    for line in expect[1:]:
        if not line.strip():
            continue
        if line.startswith("!"):
            if line[1:] in out:
                wrong.append(f"the output holds {line[1:]!r}, which it must not")
        elif line not in out:
            wrong.append(f"the output lacks {line!r}")
    if wrong:
        wrong.append("the output was:\n" + out)
    return wrong


def main():
    fixtures = sorted(p.parent for p in (here / "fixtures").glob("*/expect.txt"))
    failed = 0
    for fixture in fixtures:
        wrong = check(fixture)
        print(f"{'ok  ' if not wrong else 'FAIL'} {fixture.name}")
        for w in wrong:
            print("     " + w.replace("\n", "\n     "))
        failed += bool(wrong)
    print(f"{len(fixtures) - failed} of {len(fixtures)} fixtures as expected")
    return 1 if failed or not fixtures else 0


if __name__ == "__main__":
    sys.exit(main())
