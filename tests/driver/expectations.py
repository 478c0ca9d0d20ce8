"""The driver tests' checks: expect() records and prints a failed check and goes on, so one
run names every failure; finish() reports them and exits 1 if there were any."""
import sys

failures = []


def expect(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)
    return condition


def finish(name):
    print(f"{name}:", f"{len(failures)} check(s) FAILED" if failures else "all checks passed")
    sys.exit(1 if failures else 0)
