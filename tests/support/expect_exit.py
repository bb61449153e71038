#!/usr/bin/python3
"""Runs a command and checks its exit code exactly and a regular expression on its output, so that a
CTest test that looks for words cannot pass on a crash or a wrong exit (PASS_REGULAR_EXPRESSION and
WILL_FAIL both ignore which code came back).

    expect_exit.py CODE REGEX [--stderr-line] [--timeout S] -- COMMAND [ARG ...]

CODE: the exit code the command must return (0 for a run that must succeed; for hydrofrac's failures
the README's 2 for input, 3 for an instability, 4 otherwise). REGEX: searched (Python re, DOTALL) in
stdout and stderr together. --stderr-line: stderr, warnings aside, must be exactly one line starting
'hydrofrac: error: ' and the regex must match in that line (what bad input promises).
Prints what it measured; exits 0 when every check holds, 1 otherwise."""
import re
import subprocess
import sys


def main(argv):
    if "--" not in argv:
        sys.exit("expect_exit.py: usage: CODE REGEX [--stderr-line] [--timeout S] -- COMMAND [ARG ...]")
    split = argv.index("--")
    head, command = argv[:split], argv[split + 1:]
    if len(head) < 2 or not command:
        sys.exit("expect_exit.py: usage: CODE REGEX [--stderr-line] [--timeout S] -- COMMAND [ARG ...]")
    code, pattern, flags = int(head[0]), head[1], head[2:]
    one_line = "--stderr-line" in flags
    timeout = float(flags[flags.index("--timeout") + 1]) if "--timeout" in flags else None
    done = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    print(done.stdout[-2000:])
    print(done.stderr[-2000:], file=sys.stderr)
    problems = []
    if done.returncode != code:
        what = f"killed by signal {-done.returncode}" if done.returncode < 0 else f"exit {done.returncode}"
        problems.append(f"expected exit {code}, got {what}")
    if one_line:
        lines = [l for l in done.stderr.splitlines() if l.strip() and not l.startswith("warning")]
        if len(lines) != 1 or not lines[0].startswith("hydrofrac: error: "):
            problems.append(f"stderr is not one 'hydrofrac: error:' line: {lines!r}")
        text = lines[0] if lines else ""
    else:
        text = done.stdout + done.stderr
    match = re.search(pattern, text, re.DOTALL)
    if not match:
        problems.append(f"output does not match {pattern!r}")
    shown = match.group(0) if match else ""
    print(f"measured: exit {done.returncode} (expected {code}); "
          f"{'matched ' + repr(shown[:300]) if match else 'no match for ' + repr(pattern)}")
    for p in problems:
        print(f"FAIL {p}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
