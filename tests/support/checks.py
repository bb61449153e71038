"""What the command-line test scripts share: each check prints ok or FAIL with what it measured, and
the script exits non-zero when any failed (sys.exit(1 if failures else 0))."""

failures = []


def check(condition, text):
    print(("ok   " if condition else "FAIL ") + text)
    if not condition:
        failures.append(text)
